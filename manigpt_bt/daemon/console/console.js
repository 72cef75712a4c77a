/*
 * The manigpt-bt web console: chat, the running behaviour tree, the wrist camera and the arm.
 *
 * Plain JavaScript, no build step and nothing fetched from elsewhere. Everything goes through
 * the daemon's JSON API (docs/daemon.md, docs/console.md):
 *
 *   chat    GET /v1/history once, then the event stream GET /v1/events (read with fetch, so a
 *           bearer token can go with it); POST /v1/utterances to talk; GET /v1/turns/{id}
 *           for a turn someone else started
 *   tree    GET /v1/status twice a second (the events do not carry node statuses)
 *   camera  GET /v1/detections once a second; GET /v1/camera.png when the frame changed
 *   robot   GET /v1/robot twice a second; POST /v1/stop
 *   node    GET /v1/blackboard?key=... once a second, for the selected node's keys
 *
 * Text from the daemon (utterances, replies, labels) is only ever set as textContent, never as
 * HTML. Every failure ends up as one line in the page, never as a stack trace.
 */
"use strict";

const MAX_UTTERANCE_BYTES = 4096;  // the daemon's limit (ApiLimits.max_utterance_bytes)
const STATUS_PERIOD_MS = 500;
const ROBOT_PERIOD_MS = 500;
const DETECTIONS_PERIOD_MS = 1000;
const VALUES_PERIOD_MS = 1000;     // blackboard values of the selected node
const LIVE_PERIOD_MS = 2500;       // the daemon captures at most every 2 s anyway
const EVENTS_RETRY_MS = 2000;
const HISTORY_PAGE = 100;          // turns per history request
const TOKEN_KEY = "manigpt-bt.token";

const $ = (id) => document.getElementById(id);

/* ------------------------------------------------------------------ small DOM helpers */

function el(tag, attrs, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs || {})) {
    if (value === undefined || value === null || value === false) continue;
    if (key === "class") node.className = value;
    else if (key === "text") node.textContent = value;
    else if (key.startsWith("data-")) node.setAttribute(key, value);
    else if (key.startsWith("on")) node.addEventListener(key.slice(2), value);
    else node.setAttribute(key, value === true ? "" : value);
  }
  for (const child of children) {
    if (child === null || child === undefined) continue;
    node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return node;
}

function showMessage(node, text) {
  node.textContent = text || "";
  node.hidden = !text;
}

function clockTime(seconds) {
  if (!seconds) return "";
  return new Date(seconds * 1000).toLocaleTimeString([], {hour: "2-digit", minute: "2-digit", second: "2-digit"});
}

function utf8Bytes(text) {
  return new TextEncoder().encode(text).length;
}

/* ------------------------------------------------------------------ the API */

class ApiError extends Error {
  constructor(status, message) {
    super(message);
    this.status = status;
  }
}

const api = {
  token: sessionStorage.getItem(TOKEN_KEY) || "",
  onUnauthorized: null,
  onReachable: null,

  headers(extra) {
    const headers = Object.assign({}, extra || {});
    if (this.token) headers["Authorization"] = "Bearer " + this.token;
    return headers;
  },

  /* One request; resolves to the parsed JSON (or the Response for `raw`), rejects with ApiError. */
  async request(method, path, {body, raw, headers, signal} = {}) {
    const init = {method, headers: this.headers(headers), cache: "no-store", signal};
    if (body !== undefined) {
      init.body = JSON.stringify(body);
      init.headers["Content-Type"] = "application/json";
    }
    let response;
    try {
      response = await fetch(path, init);
    } catch (err) {
      if (err && err.name === "AbortError") throw err;
      throw new ApiError(0, "the daemon does not answer (is it running?)");
    }
    if (this.onReachable) this.onReachable(true);
    if (response.status === 401) {
      if (this.onUnauthorized) this.onUnauthorized();
      throw new ApiError(401, "this daemon needs a token");
    }
    if (raw && (response.ok || response.status === 304)) return response;
    let data = null;
    const type = response.headers.get("Content-Type") || "";
    if (type.includes("json")) {
      try {
        data = await response.json();
      } catch (err) {
        data = null;
      }
    }
    if (!response.ok) {
      const message = data && typeof data.error === "string" ? data.error : `HTTP ${response.status}`;
      throw new ApiError(response.status, message);
    }
    return data;
  },
};

/* A loop that runs `fn` every `periodMs` (waiting for the previous run) until the page closes.
 * `.now()` runs it at once, or right after the run in flight: never two at a time. */
function every(periodMs, fn) {
  let timer = null;
  let busy = false;
  let again = false;
  const run = async () => {
    clearTimeout(timer);
    timer = null;
    if (busy) {
      again = true;
      return;
    }
    busy = true;
    try {
      if (!document.hidden) await fn();  // a tab in the background does not poll the robot
    } catch (err) {
      reportError(err);
    } finally {
      busy = false;
    }
    if (again) {
      again = false;
      run();
    } else {
      timer = setTimeout(run, periodMs);
    }
  };
  document.addEventListener("visibilitychange", () => {
    if (!document.hidden) run();
  });
  run();
  return {now: run};
}

/* ------------------------------------------------------------------ connection, banner, errors */

const connection = {
  set(state, text) {
    const node = $("connection");
    node.dataset.state = state;
    node.textContent = text;
  },
};

function reportError(err) {
  // Unexpected errors in the console itself: one line, no stack.
  if (err && err.name === "AbortError") return;
  if (err instanceof ApiError) {
    if (err.status === 0) connection.set("down", "daemon unreachable — retrying");
    return;  // each panel shows its own API errors
  }
  const message = err && err.message ? err.message : String(err);
  showMessage($("banner"), "The console hit a problem: " + message);
}

window.addEventListener("error", (event) => {
  event.preventDefault();
  reportError(event.error || new Error(event.message));
});
window.addEventListener("unhandledrejection", (event) => {
  event.preventDefault();
  reportError(event.reason);
});

/* ------------------------------------------------------------------ token dialog */

const tokenDialog = {
  waiting: null,

  /* Ask for the token; resolves once one was accepted by the daemon. */
  ask(message) {
    const dialog = $("token-dialog");
    showMessage($("token-error"), message || "");
    if (!dialog.open) dialog.showModal();
    $("token-input").focus();
    if (!this.waiting) {
      this.waiting = new Promise((resolve) => { this.resolve = resolve; });
    }
    return this.waiting;
  },

  init() {
    const dialog = $("token-dialog");
    dialog.addEventListener("cancel", (event) => event.preventDefault());  // nothing works without it
    $("token-form").addEventListener("submit", async (event) => {
      event.preventDefault();
      const token = $("token-input").value.trim();
      if (!token) {
        showMessage($("token-error"), "Paste the token first.");
        return;
      }
      api.token = token;
      try {
        await api.request("GET", "/v1/status");
      } catch (err) {
        api.token = "";
        showMessage($("token-error"), err.status === 401 ? "The daemon did not accept that token."
          : "Could not check the token: " + err.message);
        return;
      }
      sessionStorage.setItem(TOKEN_KEY, token);
      $("token-input").value = "";
      dialog.close();
      const resolve = this.resolve;
      this.waiting = null;
      if (resolve) resolve();
    });
  },
};

api.onUnauthorized = () => {
  if (api.token) {
    sessionStorage.removeItem(TOKEN_KEY);
    api.token = "";
    tokenDialog.ask("The daemon no longer accepts the saved token.");
  } else {
    tokenDialog.ask();
  }
  connection.set("auth", "token needed");
};

/* ------------------------------------------------------------------ chat */

const chat = {
  turns: new Map(),      // turn_id -> {id, text, status, replies: [...], node}
  answeredOffer: null,   // turn id of the offer the person already answered with a button

  /* The finished turns: the newest HISTORY_PAGE, or the page before turn `before`. */
  async load(before) {
    const query = before ? `&before=${before}` : "";
    const data = await api.request("GET", `/v1/history?limit=${HISTORY_PAGE}${query}`);
    const turns = data.turns || [];
    for (const turn of turns) {
      this.upsert(turn.turn_id, {text: turn.text, status: turn.status, at: turn.received_at});
      if (closed(turn.status)) this.addReply(turn.turn_id, turn);
    }
    const oldest = turns.length ? turns[0].turn_id : null;
    this.showEarlierButton(turns.length === HISTORY_PAGE && oldest > 1 ? oldest : null);
    if (!before) this.scroll();
  },

  showEarlierButton(before) {
    for (const old of document.querySelectorAll(".earlier")) old.remove();
    if (!before) return;
    const button = el("button", {type: "button", class: "earlier-button", text: "show earlier turns"});
    button.addEventListener("click", async () => {
      button.disabled = true;
      try {
        await this.load(before);
      } catch (err) {
        button.disabled = false;
        showMessage($("chat-error"), "Could not load earlier turns: " + err.message);
      }
    });
    $("chat-log").prepend(el("li", {class: "earlier"}, button));
  },

  upsert(id, fields) {
    let turn = this.turns.get(id);
    if (!turn) {
      turn = {id, text: null, status: "pending", replies: [], at: null};
      this.turns.set(id, turn);
      turn.node = el("li", {class: "turn", "data-turn": String(id)});
      this.insertInOrder(turn);
    }
    Object.assign(turn, Object.fromEntries(Object.entries(fields).filter(([, v]) => v !== undefined && v !== null)));
    this.render(turn);
    return turn;
  },

  insertInOrder(turn) {
    const log = $("chat-log");
    const later = [...log.querySelectorAll(".turn")].find((li) => Number(li.dataset.turn) > turn.id);
    log.insertBefore(turn.node, later || null);
  },

  addReply(id, reply) {
    const turn = this.turns.get(id) || this.upsert(id, {});
    const key = `${reply.response}|${reply.action}|${reply.outcome}`;
    if (!turn.replies.some((r) => r.key === key)) {
      turn.replies.push({key, response: reply.response, action: reply.action, objects: reply.objects || [],
                         confidence: reply.confidence, outcome: reply.outcome, at: reply.finished_at || reply.ts});
    }
    turn.status = reply.status === "interrupted" ? "interrupted" : "done";
    this.render(turn);
  },

  render(turn) {
    const node = turn.node;
    node.replaceChildren();
    node.dataset.status = turn.status;
    node.append(el("div", {class: "bubble human"},
      el("span", {class: "who", text: `you · #${turn.id}` + (turn.at ? " · " + clockTime(turn.at) : "")}),
      el("p", {class: "text", text: turn.text === null ? "…" : turn.text})));
    for (const reply of turn.replies) node.append(this.replyNode(reply));
    if (!closed(turn.status)) {
      node.append(el("div", {class: "bubble robot working"},
        el("span", {class: "who", text: "robot"}),
        el("p", {class: "text subtle", text: turn.status === "started" ? "working on it…" : "waiting for its turn…"})));
    }
    this.renderOffer();  // redrawing a turn drops its buttons; the newest offer gets them back
  },

  replyNode(reply) {
    const action = reply.action ? `${reply.action}(${(reply.objects || []).join(", ")})` : "—";
    const outcome = reply.outcome || "done";
    const confidence = typeof reply.confidence === "number" ? reply.confidence.toFixed(2) : "—";
    return el("div", {class: "bubble robot", "data-action": reply.action || ""},
      el("span", {class: "who", text: "robot" + (reply.at ? " · " + clockTime(reply.at) : "")}),
      el("p", {class: "text", text: reply.response || "(no words)"}),
      el("div", {class: "meta"},
        el("span", {class: `chip action action-${reply.action || "none"}`, title: "action", text: action}),
        el("span", {class: "chip confidence", title: "confidence", text: confidence}),
        el("span", {class: `chip outcome ${outcome === "done" ? "ok" : "bad"}`, title: "outcome", text: outcome})));
  },

  /* Yes/no buttons under the newest reply when it is an offer nobody has answered yet. */
  renderOffer() {
    for (const old of document.querySelectorAll(".offer-buttons")) old.remove();
    const turns = [...this.turns.values()].sort((a, b) => a.id - b.id);
    const last = turns[turns.length - 1];
    if (!last || last.status !== "done" || last.id === this.answeredOffer) return;
    const reply = last.replies[last.replies.length - 1];
    if (!reply || reply.action !== "confirm") return;
    const thing = (reply.objects || []).join(", ") || "it";
    const answer = async (text, button) => {
      for (const b of box.querySelectorAll("button")) b.disabled = true;
      button.classList.add("chosen");
      if (await this.send(text)) this.answeredOffer = last.id;
      else for (const b of box.querySelectorAll("button")) b.disabled = false;
    };
    const box = el("div", {class: "offer-buttons", role: "group", "aria-label": `answer the offer of the ${thing}`},
      el("span", {class: "subtle", text: `Do you want the ${thing}?`}));
    const yes = el("button", {type: "button", class: "yes", text: "Yes"});
    const no = el("button", {type: "button", class: "no", text: "No"});
    yes.addEventListener("click", () => answer("yes, please", yes));
    no.addEventListener("click", () => answer("no, thanks", no));
    box.append(yes, no);
    last.node.append(box);
    this.scroll();
  },

  /* Post an utterance; true when the daemon took it. Errors are shown under the text box. */
  async send(text) {
    showMessage($("chat-error"), "");
    if (!text.trim()) {
      showMessage($("chat-error"), "Type something first.");
      return false;
    }
    try {
      const data = await api.request("POST", "/v1/utterances", {body: {text}});
      const turn = this.upsert(data.turn_id, {text: text.trim(), at: Date.now() / 1000});
      if (turn.status !== "done" && turn.status !== "started") turn.status = data.status;
      this.scroll();
      return true;
    } catch (err) {
      const prefix = err.status === 429 ? "Slow down: " : err.status >= 500 ? "The robot cannot take it now: " : "Not sent: ";
      showMessage($("chat-error"), err.status === 401 ? "Not sent: this daemon needs a token." : prefix + err.message);
      return false;
    }
  },

  async fetchTurn(id) {
    try {
      const turn = await api.request("GET", `/v1/turns/${id}`);
      this.upsert(id, {text: turn.text, at: turn.received_at});
      if (closed(turn.status)) this.addReply(id, turn);
    } catch (err) {
      // Shown as "…": a turn we cannot read is still a turn.
    }
  },

  note(text, kind) {
    $("chat-log").append(el("li", {class: `note ${kind || ""}`, text: `${clockTime(Date.now() / 1000)} · ${text}`}));
    this.scroll();
  },

  scroll() {
    const log = $("chat-log");
    log.scrollTop = log.scrollHeight;
  },

  initForm() {
    const input = $("chat-input");
    const updateBytes = () => {
      const size = utf8Bytes(input.value.trim());
      const counter = $("chat-bytes");
      counter.textContent = `${size} / ${MAX_UTTERANCE_BYTES} bytes`;
      counter.classList.toggle("over", size > MAX_UTTERANCE_BYTES);
    };
    input.addEventListener("input", updateBytes);
    input.addEventListener("keydown", (event) => {
      if (event.key === "Enter" && !event.shiftKey && !event.isComposing) {
        event.preventDefault();
        $("chat-form").requestSubmit();
      }
    });
    $("chat-form").addEventListener("submit", async (event) => {
      event.preventDefault();
      const button = $("chat-send");
      button.disabled = true;
      try {
        if (await this.send(input.value)) {
          input.value = "";
          updateBytes();
        }
      } finally {
        button.disabled = false;
        input.focus();
      }
    });
  },
};

/* ------------------------------------------------------------------ the event stream */

const events = {
  lastId: null,
  controller: null,
  dropped: false,

  async run() {
    for (;;) {
      try {
        await this.readOnce();
      } catch (err) {
        if (err instanceof ApiError && err.status === 401) await tokenDialog.ask();
      }
      connection.set("down", "event stream lost — reconnecting");
      await new Promise((resolve) => setTimeout(resolve, EVENTS_RETRY_MS));
    }
  },

  async readOnce() {
    const headers = {Accept: "text/event-stream"};
    if (this.lastId !== null) headers["Last-Event-ID"] = String(this.lastId);
    this.controller = new AbortController();
    const response = await api.request("GET", "/v1/events", {raw: true, headers, signal: this.controller.signal});
    connection.set("up", "connected");
    if (this.dropped) {
      // What happened while the stream was down (a daemon restart, say) is in the history.
      chat.load().catch(reportError);
    }
    this.dropped = true;  // from here on, an end of the stream is a drop
    const reader = response.body.getReader();
    const decoder = new TextDecoder();
    let buffer = "";
    for (;;) {
      const {value, done} = await reader.read();
      if (done) return;
      buffer += decoder.decode(value, {stream: true}).replace(/\r\n?/g, "\n");
      let end;
      while ((end = buffer.indexOf("\n\n")) >= 0) {
        const frame = buffer.slice(0, end);
        buffer = buffer.slice(end + 2);
        this.dispatch(frame);
      }
    }
  },

  dispatch(frame) {
    let type = "message";
    let id = null;
    const data = [];
    for (const line of frame.split("\n")) {
      if (!line || line.startsWith(":")) continue;
      const colon = line.indexOf(":");
      const field = colon < 0 ? line : line.slice(0, colon);
      const value = colon < 0 ? "" : line.slice(colon + 1).replace(/^ /, "");
      if (field === "event") type = value;
      else if (field === "data") data.push(value);
      else if (field === "id") id = value;
    }
    if (id !== null && /^\d+$/.test(id)) this.lastId = Number(id);
    if (!data.length) return;
    let payload;
    try {
      payload = JSON.parse(data.join("\n"));
    } catch (err) {
      return;  // not ours to show
    }
    this.handle(type, payload);
  },

  handle(type, event) {
    if (type === "turn") {
      const known = chat.turns.has(event.turn_id);
      const turn = chat.upsert(event.turn_id, {});
      if (!closed(turn.status)) {
        turn.status = event.status === "started" ? "started" : turn.status;
        chat.render(turn);
      }
      if (!known || turn.text === null) chat.fetchTurn(event.turn_id);
      polls.status.now();
    } else if (type === "reply") {
      const known = chat.turns.has(event.turn_id);
      chat.addReply(event.turn_id, event);
      if (!known || chat.turns.get(event.turn_id).text === null) chat.fetchTurn(event.turn_id);
      chat.scroll();
      polls.status.now();
    } else if (type === "stop") {
      chat.note(event.ok ? "Stopped: the arm holds where it is, and takes nothing until someone resumes it."
                         : `The stop failed: ${event.error}`, event.ok ? "stop" : "bad");
      polls.status.now();
      polls.robot.now();
    } else if (type === "resume") {
      chat.note("Resumed: the robot takes requests again.");
      polls.status.now();
    } else if (type === "status") {
      if (event.event === "reloaded") chat.note("The tree was reloaded.");
      else if (event.event === "refusal") chat.note(`Turn #${event.turn_id} was refused and logged.`, "bad");
    } else if (type === "daemon" && event.state === "stopping") {
      showMessage($("banner"), "The daemon is shutting down.");
    }
  },
};

/* ------------------------------------------------------------------ the tree */

const STATUS_WORDS = {RUNNING: "running", SUCCESS: "success", FAILURE: "failure", INVALID: "not run"};
const KIND_MARKS = {Sequence: "→", Selector: "?", Parallel: "⇉"};

const tree = {
  selected: null,     // node id
  collapsed: new Set(),
  signature: "",      // the structure last drawn: ids in order
  nodes: new Map(),   // id -> snapshot node
  rows: new Map(),    // id -> DOM row

  update(snapshot) {
    const root = snapshot.tree;
    const view = $("tree-view");
    $("tree-path").textContent = snapshot.tree_path || "";
    if (!root || typeof root !== "object") {
      view.replaceChildren(el("p", {class: "error", text: snapshot.error || "the daemon sent no tree"}));
      this.signature = "";
      return;
    }
    const ids = [];
    const walk = (node, path) => {
      node._key = node.id || path;
      ids.push(node._key);
      (node.children || []).forEach((child, i) => walk(child, `${path}.${i}`));
    };
    walk(root, "0");
    const signature = ids.join(",");
    this.nodes.clear();
    const index = (node) => {
      this.nodes.set(node._key, node);
      (node.children || []).forEach(index);
    };
    index(root);
    if (signature !== this.signature) {
      this.signature = signature;
      this.rows.clear();
      view.replaceChildren(el("ul", {class: "tree-root", role: "group"}, this.build(root)));
    }
    for (const [key, node] of this.nodes) this.paint(this.rows.get(key), node);
    if (this.selected && this.nodes.has(this.selected)) this.showDetails(this.nodes.get(this.selected));
    this.follow();
  },

  /* Keep the deepest running node in view, when "follow" is ticked (untick it to scroll freely). */
  follow() {
    if (!$("tree-follow").checked) return;
    const view = $("tree-view");
    const running = [...view.querySelectorAll(".node.status-RUNNING")].filter((row) => row.offsetParent);
    const row = running[running.length - 1];  // document order: the last running row is the deepest
    if (!row) return;
    const r = row.getBoundingClientRect();
    const v = view.getBoundingClientRect();
    const margin = Math.min(40, view.clientHeight / 4);
    if (r.top < v.top + margin || r.bottom > v.bottom - margin) {
      view.scrollTop += r.top - v.top - view.clientHeight / 2;  // only the tree scrolls, not the page
    }
  },

  build(node) {
    const children = node.children || [];
    const row = el("div", {class: "node", role: "treeitem", tabindex: "0", "data-node": node._key,
                           "aria-selected": node._key === this.selected ? "true" : "false"});
    const toggle = el("button", {type: "button", class: "toggle", "aria-label": "fold or unfold",
                                 text: children.length ? (this.collapsed.has(node._key) ? "▸" : "▾") : ""});
    if (!children.length) toggle.disabled = true;
    const mark = KIND_MARKS[node.type] || (children.length ? "◇" : "•");
    row.append(toggle, el("span", {class: "mark", text: mark}), el("span", {class: "name", text: node.name}),
               el("span", {class: "type", text: node.type || ""}), el("span", {class: "feedback"}));
    const item = el("li", {class: "tree-item"}, row);
    if (children.length) {
      const list = el("ul", {role: "group"}, ...children.map((child) => this.build(child)));
      list.hidden = this.collapsed.has(node._key);
      item.append(list);
      toggle.addEventListener("click", (event) => {
        event.stopPropagation();
        list.hidden = !list.hidden;
        if (list.hidden) this.collapsed.add(node._key); else this.collapsed.delete(node._key);
        toggle.textContent = list.hidden ? "▸" : "▾";
      });
    }
    const select = () => {
      this.selected = node._key;
      if (polls.values) polls.values.now();
      for (const other of document.querySelectorAll("#tree-view .node[aria-selected=true]")) {
        other.setAttribute("aria-selected", "false");
      }
      row.setAttribute("aria-selected", "true");
      this.showDetails(this.nodes.get(node._key) || node);
    };
    row.addEventListener("click", select);
    row.addEventListener("keydown", (event) => {
      if (event.key === "Enter" || event.key === " ") {
        event.preventDefault();
        select();
      }
    });
    this.rows.set(node._key, row);
    return item;
  },

  paint(row, node) {
    if (!row) return;
    const status = node.status || "INVALID";
    if (row.dataset.status !== status) {
      row.dataset.status = status;
      row.className = `node status-${status}`;
      row.title = STATUS_WORDS[status] || status;
    }
    const feedback = row.querySelector(".feedback");
    const text = node.feedback || "";
    if (feedback.textContent !== text) feedback.textContent = text;
  },

  showDetails(node) {
    const box = $("node-details");
    const drawn = JSON.stringify([node._key, node.name, node.status, node.feedback, node.params, node.keys]);
    if (box.dataset.drawn === drawn) return;  // unchanged: keep the reader's text selection
    box.dataset.drawn = drawn;
    const status = node.status || "INVALID";
    const parts = [
      el("h3", {}, el("span", {class: `dot status-${status}`}), node.name),
      el("dl", {class: "facts"},
        el("dt", {text: "type"}), el("dd", {text: node.type || "—"}),
        el("dt", {text: "status"}), el("dd", {class: "details-status", text: STATUS_WORDS[status] || status}),
        el("dt", {text: "feedback"}), el("dd", {class: "details-feedback", text: node.feedback || "—"})),
    ];
    const params = node.params && typeof node.params === "object" ? Object.entries(node.params) : [];
    parts.push(el("h4", {text: "parameters"}));
    parts.push(params.length
      ? el("table", {class: "kv params"}, ...params.map(([k, v]) =>
          el("tr", {}, el("th", {scope: "row", text: k}), el("td", {text: JSON.stringify(v)}))))
      : el("p", {class: "subtle", text: node.params ? "none" : "— (a composite or decorator has none)"}));
    const keys = Array.isArray(node.keys) ? node.keys : [];
    parts.push(el("h4", {text: "blackboard keys"}));
    parts.push(keys.length
      ? el("table", {class: "kv keys"},
          el("tr", {}, el("th", {scope: "col", text: "key"}), el("th", {scope: "col", text: "access"}),
             el("th", {scope: "col", text: "value now"})),
          ...keys.map((k) => el("tr", {},
            el("th", {scope: "row", text: k.key}), el("td", {text: `${k.access} (port ${k.port})`}),
            el("td", {class: "value", "data-key": k.key, text: this.values.get(k.key) ?? "…"}))))
      : el("p", {class: "subtle", text: "none"}));
    box.replaceChildren(...parts);
  },

  values: new Map(),  // blackboard key -> its value as last shown

  /* The current values of the selected node's blackboard keys, into its details. */
  async refreshValues() {
    const node = this.selected && this.nodes.get(this.selected);
    const keys = node && Array.isArray(node.keys) ? [...new Set(node.keys.map((k) => k.key))] : [];
    if (!keys.length) return;
    const query = keys.map((k) => "key=" + encodeURIComponent(k)).join("&");
    let data;
    try {
      data = await api.request("GET", "/v1/blackboard?" + query);
    } catch (err) {
      for (const cell of document.querySelectorAll("#node-details td.value")) cell.textContent = "(" + err.message + ")";
      return;
    }
    for (const entry of data.values || []) {
      const value = entry.value;
      const text = !entry.set ? "(not set)"
        : typeof value === "string" && value !== "" ? value : JSON.stringify(value);  // "" shows as ""
      this.values.set(entry.key, text);
      for (const cell of document.querySelectorAll("#node-details td.value")) {
        if (cell.dataset.key === entry.key && cell.textContent !== text) {
          cell.textContent = text;
          cell.title = text;
        }
      }
    }
  },
};

/* ------------------------------------------------------------------ daemon figures (header) */

/* A turn that will get no more replies: answered, or interrupted by a stop or a restart (never re-run). */
function closed(status) {
  return status === "done" || status === "interrupted";
}

function showDaemonInfo(daemon) {
  if (!daemon) return;
  // The stop latch: shown until someone resumes, whoever stopped the robot (console, CLI, signal).
  $("latched").hidden = !daemon.stopped;
  const tick = daemon.tick || {};
  const parts = [
    daemon.backend ? `backend ${daemon.backend}` : null,
    `${tick.ticks ?? "?"} ticks at ${daemon.rate_hz} Hz`,
    `${daemon.pending_turns} pending`,
    tick.errors ? `${tick.errors} tick errors` : null,
  ].filter(Boolean);
  $("daemon-info").textContent = parts.join(" · ");
}

/* ------------------------------------------------------------------ camera */

const camera = {
  seq: null,
  url: null,
  liveTimer: null,

  async poll() {
    if ($("camera-live").checked) return;
    let data;
    try {
      data = await api.request("GET", "/v1/detections");
    } catch (err) {
      showMessage($("camera-error"), "Detections: " + err.message);
      return;
    }
    showMessage($("camera-error"), "");
    this.showDetections(data.detections || []);
    const frame = data.frame;
    if (!frame) {
      $("camera-placeholder").textContent = data.perceived_frames === false
        ? "This daemon keeps no camera frames (it has no detector service); tick “live view” for fresh captures."
        : "The robot has not looked at the table yet.";
      $("camera-caption").textContent = "";
      return;
    }
    if (frame.seq !== this.seq) {
      await this.load("/v1/camera.png");
      this.seq = frame.seq;
    }
    $("camera-caption").textContent =
      `looked at ${clockTime(frame.captured_at)} · ${frame.objects} object${frame.objects === 1 ? "" : "s"}`;
  },

  async load(path) {
    let response;
    try {
      response = await api.request("GET", path, {raw: true});
    } catch (err) {
      showMessage($("camera-error"), "Camera: " + err.message);
      return false;
    }
    const blob = await response.blob();
    const url = URL.createObjectURL(blob);
    const img = $("camera-image");
    await new Promise((resolve) => {
      img.onload = resolve;
      img.onerror = resolve;
      img.src = url;
    });
    if (this.url) URL.revokeObjectURL(this.url);
    this.url = url;
    img.dataset.seq = response.headers.get("X-Frame-Seq") || "";
    img.dataset.source = response.headers.get("X-Frame-Source") || "";
    img.hidden = false;
    $("camera-placeholder").hidden = true;
    return true;
  },

  showDetections(detections) {
    const list = $("detections");
    const items = detections.map((d) => {
      const where = Array.isArray(d.position_m) ? ` at (${d.position_m.map((v) => v.toFixed(2)).join(", ")}) m` : "";
      const score = typeof d.score === "number" ? ` ${d.score.toFixed(2)}` : "";
      return el("li", {class: "chip", title: `${d.label}${score}${where}`, text: d.label});
    });
    const before = [...list.children].map((li) => li.title).join("|");
    if (before !== items.map((li) => li.title).join("|")) list.replaceChildren(...items);
  },

  async liveTick() {
    if (!$("camera-live").checked) return;
    if (await this.load("/v1/camera.png?live=1")) {
      showMessage($("camera-error"), "");
      $("camera-caption").textContent = `live view, ${new Date().toLocaleTimeString()}`;
      this.seq = null;  // back to the perceived frame when live view is switched off
    }
  },

  init() {
    $("camera-live").addEventListener("change", () => {
      clearInterval(this.liveTimer);
      if ($("camera-live").checked) {
        this.liveTick();
        this.liveTimer = setInterval(() => this.liveTick().catch(reportError), LIVE_PERIOD_MS);
      } else {
        polls.detections.now();
      }
    });
  },
};

/* ------------------------------------------------------------------ robot */

const robot = {
  async poll() {
    let data;
    try {
      data = await api.request("GET", "/v1/robot");
    } catch (err) {
      showMessage($("robot-error"), "Robot: " + err.message);
      return;
    }
    showMessage($("robot-error"), (data.errors || []).join("; "));
    const skill = data.skill;
    $("robot-skill").textContent = skill ? `${skill.name} (${skill.type})${skill.feedback ? " — " + skill.feedback : ""}`
      : "idle";
    $("robot-action").textContent = data.action || "—";
    const g = data.gripper;
    $("robot-gripper").textContent = g
      ? `${(g.width_m * 1000).toFixed(1)} mm open${g.max_width_m ? ` of ${(g.max_width_m * 1000).toFixed(0)}` : ""}`
        + (g.holding ? ` · holding the ${g.holding}` : g.grasped ? " · holding something" : " · empty")
      : "—";
    $("robot-moving").textContent = data.moving === null || data.moving === undefined ? "—"
      : data.moving ? "moving" : "still";
    $("robot-moving").dataset.moving = data.moving ? "yes" : "no";
    this.showJoints(data.joints || []);
  },

  showJoints(joints) {
    const body = $("joints-body");
    if (body.children.length !== joints.length) {
      body.replaceChildren(...joints.map(() => el("tr", {},
        el("th", {scope: "row"}), el("td", {class: "num"}),
        el("td", {}, el("div", {class: "bar"}, el("div", {class: "fill"}))))));
    }
    joints.forEach((joint, i) => {
      const row = body.children[i];
      const degrees = (joint.position_rad * 180 / Math.PI).toFixed(1);
      row.children[0].textContent = joint.name;
      row.children[1].textContent = `${degrees}° (${joint.position_rad.toFixed(3)} rad)`;
      const bar = row.children[2].firstChild;
      const fill = bar.firstChild;
      if (joint.lower_rad !== null && joint.upper_rad !== null && joint.upper_rad > joint.lower_rad) {
        const frac = (joint.position_rad - joint.lower_rad) / (joint.upper_rad - joint.lower_rad);
        fill.style.width = `${Math.max(0, Math.min(1, frac)) * 100}%`;
        bar.title = `${joint.lower_rad.toFixed(2)} … ${joint.upper_rad.toFixed(2)} rad`;
        bar.classList.remove("unlimited");
      } else {
        fill.style.width = "100%";
        bar.title = "continuous joint (no limits)";
        bar.classList.add("unlimited");
      }
    });
  },

  async stop() {
    const button = $("stop-button");
    const result = $("stop-result");
    button.disabled = true;
    showMessage(result, "stopping…");
    try {
      const data = await api.request("POST", "/v1/stop");
      result.dataset.ok = data.stopped ? "yes" : "no";
      showMessage(result, data.stopped
        ? `Stopped at ${new Date().toLocaleTimeString()}: the arm holds where it is` +
          (data.turn_id ? ` (turn #${data.turn_id} closed).` : ".")
        : `The stop failed: ${data.error}`);
    } catch (err) {
      result.dataset.ok = "no";
      showMessage(result, "The stop did not reach the robot: " + err.message);
    } finally {
      button.disabled = false;
      polls.robot.now();
      polls.status.now();
    }
  },

  /* Release the stop latch: an explicit act, never automatic. */
  async resume() {
    const button = $("resume-button");
    button.disabled = true;
    try {
      await api.request("POST", "/v1/resume", {body: {}});
      showMessage($("stop-result"), `Resumed at ${new Date().toLocaleTimeString()}.`);
    } catch (err) {
      showMessage($("stop-result"), "The resume did not reach the robot: " + err.message);
    } finally {
      button.disabled = false;
      polls.status.now();
    }
  },
};

/* ------------------------------------------------------------------ start */

const polls = {};

async function pollStatus() {
  let snapshot;
  try {
    snapshot = await api.request("GET", "/v1/status");
  } catch (err) {
    if (err.status === 0) connection.set("down", "daemon unreachable — retrying");
    return;
  }
  if (["down", "auth"].includes($("connection").dataset.state)) connection.set("up", "connected");
  showDaemonInfo(snapshot.daemon);
  tree.update(snapshot);
}

async function start() {
  tokenDialog.init();
  chat.initForm();
  camera.init();
  $("stop-button").addEventListener("click", () => robot.stop());
  $("resume-button").addEventListener("click", () => robot.resume());
  // Ask for a token first if this daemon needs one: every other call would fail without it.
  for (;;) {
    try {
      await api.request("GET", "/v1/status");
      break;
    } catch (err) {
      if (err.status === 401) {
        await tokenDialog.ask();
        break;
      }
      connection.set("down", "daemon unreachable — retrying");
      await new Promise((resolve) => setTimeout(resolve, EVENTS_RETRY_MS));
    }
  }
  connection.set("up", "connected");
  polls.status = every(STATUS_PERIOD_MS, pollStatus);
  polls.robot = every(ROBOT_PERIOD_MS, () => robot.poll());
  polls.detections = every(DETECTIONS_PERIOD_MS, () => camera.poll());
  polls.values = every(VALUES_PERIOD_MS, () => tree.refreshValues());
  // The stream first, then the history: a reply between the two is then seen, not lost
  // (replies that are in both are shown once).
  events.run();
  try {
    await chat.load();
  } catch (err) {
    showMessage($("chat-error"), "Could not load the conversation: " + err.message);
  }
}

document.addEventListener("DOMContentLoaded", () => {
  start().catch(reportError);
});
