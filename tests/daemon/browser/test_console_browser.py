"""The web console in a real browser (headless Chromium) against a real daemon on 127.0.0.1.

The sim daemon runs the pybullet arm, the sim detector, IK and planning and the project's trees,
with the model doubled (``console_daemon_main.ConsolePolicyDouble``): from the page a person
talks to the robot, sees the reply, the tree's statuses change, the camera image with its boxes,
answers an offer with the yes/no buttons, and presses stop while the arm moves. A second daemon
(the FakeApplication double, with a token and a tight rate limit) checks the token prompt, the
bearer header on every request and the event stream, and that bad input reads as a message.

Skipped, with the reason, where Chromium or Playwright's package is not installed
(``scripts/install-browser-test-deps.sh``).
"""

from __future__ import annotations

import os
import re
import time

import numpy as np
import pytest
from console_browser import SimDaemon, get_json, launch, missing, wait_until

from manigpt_bt.daemon import console_routes

REASON = missing()
pytestmark = pytest.mark.skipif(REASON is not None, reason=REASON or "")

TOKEN = "browser-test-token-0123456789abcdef"
GRASP_STEPS = ("locate_target", "choose_grasp", "move_to_pregrasp", "approach", "close_gripper", "lift",
               "move_to_handover")


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        context = launch(playwright, tmp_path_factory.mktemp("chromium-profile"))
        context.set_default_timeout(20_000)
        try:
            yield context
        finally:
            context.close()


@pytest.fixture(scope="module")
def sim(tmp_path_factory):
    daemon = SimDaemon(tmp_path_factory.mktemp("console-sim") / "state")
    try:
        daemon.detections = daemon.wait_for_first_look()
        yield daemon
    finally:
        daemon.stop()


def wait_js(page, expression: str, arg=None, timeout_ms: float = 20_000):
    """Poll ``expression`` (a JS function of ``arg``) until it is truthy; its value.

    Not ``page.wait_for_function``: that compiles its predicate with eval, which the console's
    Content-Security-Policy forbids, and the tests keep that policy on.
    """
    deadline = time.monotonic() + timeout_ms / 1000
    while True:
        value = page.evaluate(expression, arg)
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"not true within {timeout_ms / 1000:.0f} s: {expression}")
        time.sleep(0.05)


class Console:
    """One tab on the console; records what the page threw or logged as an error."""

    def __init__(self, context, url: str, wait_connected: bool = True):
        self.page = context.new_page()
        self.problems: list[str] = []
        self.page.on("pageerror", lambda exc: self.problems.append(f"page error: {exc}"))
        self.page.on("console", lambda msg: self.problems.append(f"console {msg.type}: {msg.text}")
                     if msg.type == "error" and "401" not in msg.text and "Failed to load resource" not in msg.text
                     else None)
        self.page.goto(url)
        if wait_connected:
            wait_js(self.page, "() => document.getElementById('connection').dataset.state === 'up'")

    def send(self, text: str) -> None:
        self.page.fill("#chat-input", text)
        self.page.press("#chat-input", "Enter")

    def robot_reply(self, contains: str, timeout_ms: float = 30_000):
        locator = self.page.locator(".bubble.robot:not(.working)", has_text=contains).last
        locator.wait_for(timeout=timeout_ms)
        return locator

    def chips(self, reply) -> list[str]:
        return reply.locator(".meta .chip").all_inner_texts()

    def no_trace_shown(self) -> None:
        text = self.page.inner_text("body")
        for marker in ("Traceback", 'File "', "\n    at "):
            assert marker not in text, f"{marker!r} shown in the page"
        assert not self.problems, self.problems

    def close(self) -> None:
        self.page.close()


@pytest.fixture
def console(browser, sim):
    tab = Console(browser, sim.url)
    yield tab
    tab.close()


def tree_node(page, name: str):
    """The first drawn node called exactly ``name``."""
    return page.locator("#tree-view .node").filter(has=page.locator(".name", has_text=re.compile(f"^{re.escape(name)}$"))).first


def node_statuses(page) -> dict[str, str]:
    """Node name → status of every node the page draws now (the first of a repeated name)."""
    return page.evaluate("""() => {
        const out = {};
        for (const row of document.querySelectorAll('#tree-view .node')) {
            const name = row.querySelector('.name').textContent;
            if (!(name in out)) out[name] = row.dataset.status;
        }
        return out;
    }""")


def record_status_changes(page) -> None:
    """From now on, every status the page paints on a node is kept in window.__seen (name → [statuses])."""
    page.evaluate("""() => {
        window.__seen = {};
        const note = (row) => {
            const name = row.querySelector('.name').textContent;
            const list = window.__seen[name] = window.__seen[name] || [];
            if (list[list.length - 1] !== row.dataset.status) list.push(row.dataset.status);
        };
        new MutationObserver((records) => {
            for (const r of records) if (r.target.classList && r.target.classList.contains('node')) note(r.target);
        }).observe(document.getElementById('tree-view'),
                   {subtree: true, attributes: true, attributeFilter: ['data-status']});
    }""")


# -- the sim daemon -----------------------------------------------------------------------
def test_the_page_draws_the_tree_the_camera_with_boxes_and_the_robot(console, sim):
    page = console.page
    wait_js(page, "() => document.querySelectorAll('#tree-view .node').length > 30")
    statuses = node_statuses(page)
    assert statuses["Turn"] == "RUNNING" and statuses["Wait for the person"] == "RUNNING"
    assert set(statuses.values()) <= {"RUNNING", "SUCCESS", "FAILURE", "INVALID"}
    colour = page.eval_on_selector("#tree-view .node.status-RUNNING", "n => getComputedStyle(n).borderLeftColor")
    assert colour == "rgb(240, 162, 0)"  # running is amber

    # The camera: the perceived frame, its boxes in the drawn image, a chip per detection.
    wait_js(page, "() => document.getElementById('camera-image').naturalWidth > 0")
    assert page.eval_on_selector("#camera-image", "img => img.dataset.source") == "perceived"
    labels = [d["label"] for d in sim.detections]
    wait_js(page, "(n) => document.querySelectorAll('#detections li').length === n", len(labels))
    assert sorted(page.locator("#detections li").all_inner_texts()) == sorted(labels)
    first = sim.detections[0]
    x0, y0, _, y1 = first["bbox_px"]
    edge = page.evaluate("""([x, y]) => {
        const img = document.getElementById('camera-image');
        const canvas = document.createElement('canvas');
        canvas.width = img.naturalWidth; canvas.height = img.naturalHeight;
        const ctx = canvas.getContext('2d');
        ctx.drawImage(img, 0, 0);
        return Array.from(ctx.getImageData(x, y, 1, 1).data.slice(0, 3));
    }""", [max(0, x0) + 1, (y0 + y1) // 2])
    palette_rgb = [list(reversed(bgr)) for bgr in console_routes._PALETTE]
    assert edge in palette_rgb, f"no box edge at ({x0}, {(y0 + y1) // 2}): {edge}"
    assert "object" in page.inner_text("#camera-caption")

    # The robot: seven joints, the gripper, what it is doing.
    wait_js(page, "() => document.querySelectorAll('#joints-body tr').length === 7")
    rows = page.locator("#joints-body tr").all_inner_texts()
    assert rows[0].startswith("joint_1") and "rad" in rows[0]
    assert "mm open" in page.inner_text("#robot-gripper")
    wait_js(page, "() => document.getElementById('robot-skill').textContent.includes('Wait for the person')")

    # Clicking a node shows its parameters, blackboard keys and feedback.
    tree_node(page, "Look at the table at start").click()
    details = page.locator("#node-details")
    details.locator("table.params", has_text="observe").wait_for()
    assert "perceive" in details.inner_text()
    keys = details.locator("table.keys").inner_text()
    assert "/scene/objects" in keys and "write" in keys
    assert f"saw {len(labels)}" in details.locator(".details-feedback").inner_text()
    # ... and what is in those keys now, refreshed while the node stays selected.
    value = details.locator("td.value[data-key='/scene/objects']")
    wait_js(page, "(label) => document.querySelector(\"td.value[data-key='/scene/objects']\").textContent"
                  ".includes(label)", labels[0])
    assert '"bbox_px"' in value.inner_text() and "mask" not in value.inner_text()
    page.screenshot(path=str(sim.state_dir.parent / "console.png"))
    console.no_trace_shown()


def test_an_utterance_gets_its_reply_and_the_tree_follows(console, sim):
    page = console.page
    wait_js(page, "() => document.querySelectorAll('#tree-view .node').length > 30")
    record_status_changes(page)
    console.send("hello, what can you see on the table?")
    human = page.locator(".bubble.human", has_text="what can you see on the table?").last
    human.wait_for()
    reply = console.robot_reply("I can see")
    assert console.chips(reply) == ["respond()", "0.60", "done"]
    for label in (d["label"] for d in sim.detections):
        assert label in reply.inner_text()
    # The tree went through the turn: the decision ran and the tree waits for the person again.
    tree_node(page, "decide").locator(".feedback", has_text="respond()").wait_for()
    wait_js(page, """() => [...document.querySelectorAll('#tree-view .node')]
        .some(n => n.querySelector('.name').textContent === 'Wait for the person' && n.dataset.status === 'RUNNING')""")
    seen = page.evaluate("window.__seen")
    assert len(seen) >= 3, seen  # nodes were repainted as the turn ran
    assert any(s != "INVALID" for name, statuses in seen.items() if name != "Turn" for s in statuses), seen
    # The turn is in the daemon's history as the page shows it.
    last = get_json(sim.url, "/v1/history?limit=1")["turns"][-1]
    assert last["text"] == "hello, what can you see on the table?" and last["response"] == reply.locator(".text").inner_text()
    console.no_trace_shown()


def test_an_offer_is_answered_with_the_buttons(console, sim):
    page = console.page
    console.send("I am so thirsty")
    offer = console.robot_reply("Would you like the")
    chips = console.chips(offer)
    assert chips[0].startswith("confirm(") and chips[1] == "0.55"
    buttons = page.locator(".offer-buttons")
    buttons.wait_for()
    assert buttons.locator("button").all_inner_texts() == ["Yes", "No"]
    buttons.locator("button.no").click()
    page.locator(".bubble.human", has_text="no, thanks").wait_for()
    answer = console.robot_reply("All right, I will leave it.")
    assert console.chips(answer)[0] == "respond()"
    assert page.locator(".offer-buttons").count() == 0  # answered: no buttons left
    console.no_trace_shown()


def test_stop_halts_the_arm_in_the_middle_of_a_grasp(console, sim):
    page = console.page
    labels = [d["label"] for d in sim.detections]
    label = next((x for x in ("apple", "orange", "mug") if x in labels), labels[0])  # easy to grasp
    wait_js(page, "() => document.querySelectorAll('#tree-view .node').length > 30")
    console.send(f"could you please hand me the {label}?")
    # The grasp subtree runs and the arm moves: the page shows both.
    wait_js(page, """(steps) => [...document.querySelectorAll('#tree-view .node.status-RUNNING .name')]
        .some(n => steps.includes(n.textContent))""", list(GRASP_STEPS), timeout_ms=45_000)
    wait_js(page, "() => document.getElementById('robot-moving').textContent === 'moving'", timeout_ms=45_000)
    assert page.inner_text("#robot-action") == f"grasp({label})"
    assert any(step in page.inner_text("#robot-skill") for step in GRASP_STEPS)
    # "follow the running node": the deepest running node is scrolled into the tree's view.
    assert page.is_checked("#tree-follow")
    wait_js(page, """() => {
        const view = document.getElementById('tree-view').getBoundingClientRect();
        const rows = [...document.querySelectorAll('#tree-view .node.status-RUNNING')];
        const row = rows[rows.length - 1].getBoundingClientRect();
        return row.top >= view.top && row.bottom <= view.bottom;
    }""", timeout_ms=3_000)

    page.click("#stop-button")
    result = page.locator("#stop-result")
    result.filter(has_text="Stopped").wait_for(timeout=5_000)
    assert result.get_attribute("data-ok") == "yes"
    stopped = console.robot_reply("I stopped, as you asked.", timeout_ms=10_000)
    assert console.chips(stopped)[2] == "stopped by the person"
    page.locator(".note.stop").first.wait_for()
    # The arm holds where it is, at once, and the page says so.
    joints = np.array([j["position_rad"] for j in get_json(sim.url, "/v1/robot")["joints"]])
    time.sleep(0.5)
    later = np.array([j["position_rad"] for j in get_json(sim.url, "/v1/robot")["joints"]])
    assert np.max(np.abs(later - joints)) < 0.01, later - joints
    wait_js(page, "() => document.getElementById('robot-moving').textContent === 'still'", timeout_ms=5_000)
    wait_js(page, "() => document.getElementById('robot-skill').textContent.includes('Wait for the person')")
    # The stop latches: the page says so until Resume is pressed; then requests are taken again.
    page.locator("#latched").wait_for(state="visible", timeout=5_000)
    page.click("#resume-button")
    page.locator(".note", has_text="Resumed").first.wait_for(timeout=10_000)
    page.locator("#latched").wait_for(state="hidden", timeout=5_000)
    console.no_trace_shown()


def test_bad_input_reads_as_a_message_and_html_stays_text(console, sim):
    page = console.page
    console.send("   ")
    assert page.inner_text("#chat-error") == "Type something first."

    page.fill("#chat-input", "a" * 5000)
    assert page.inner_text("#chat-bytes") == "5000 / 4096 bytes"
    assert "over" in page.get_attribute("#chat-bytes", "class")
    page.click("#chat-send")
    page.locator("#chat-error", has_text="the limit is 4096").wait_for()
    assert page.inner_text("#chat-error") == "Not sent: the utterance is 5000 bytes; the limit is 4096"
    assert page.input_value("#chat-input") == "a" * 5000  # kept, to be shortened

    page.fill("#chat-input", "é" * 4500)  # 9000 bytes of UTF-8: over the body limit too
    page.click("#chat-send")
    page.locator("#chat-error", has_text="the limit is 8192").wait_for()

    probe = '<img src=x onerror="window.__injected = 1"><b>bold?</b>'
    console.send(probe)
    page.locator(".bubble.human .text", has_text="<b>bold?</b>").wait_for()
    assert page.evaluate("window.__injected") is None
    assert page.locator(".chat-log b").count() == 0 and page.locator(".chat-log img").count() == 0
    console.robot_reply("I can see")
    assert page.is_hidden("#chat-error")
    console.no_trace_shown()


# -- a daemon with a token ----------------------------------------------------------------
@pytest.fixture
def fake_daemon(tmp_path):
    """``fake_daemon(token=None, burst=1000)``: the FakeApplication daemon in this process."""
    from doubles import FakeApplication

    from manigpt_bt.daemon.config import ApiLimits, DaemonConfig, ListenAddress
    from manigpt_bt.daemon.conversation import DaemonInbox
    from manigpt_bt.daemon.server import Daemon
    from manigpt_bt.runtime.services import Services

    started = []

    def start(token: str | None = None, burst: int = 1000):
        token_file = None
        if token:
            token_file = tmp_path / "token"
            token_file.write_text(token)
            os.chmod(token_file, 0o600)
        services = Services(executor=None, inbox=DaemonInbox())
        app = FakeApplication(services, tmp_path / "tree.yaml")
        daemon = Daemon(DaemonConfig(listen=ListenAddress("127.0.0.1", 0), state_dir=tmp_path / f"state{len(started)}",
                                     tree_path=tmp_path / "tree.yaml", token_file=token_file, rate_hz=100.0,
                                     limits=ApiLimits(utterances_per_s=burst / 40, utterance_burst=burst)),
                        app, services, backend_name="fake")
        daemon.start()
        started.append(daemon)
        return daemon

    yield start
    for daemon in started:
        daemon.shutdown()


@pytest.fixture
def token_daemon(fake_daemon):
    """With a token, and two utterances per burst."""
    return fake_daemon(token=TOKEN, burst=2)


def test_the_page_asks_for_the_token_and_sends_it_everywhere(browser, token_daemon):
    tab = Console(browser, token_daemon.url, wait_connected=False)
    page = tab.page
    try:
        page.locator("#token-dialog[open]").wait_for()
        page.fill("#token-input", "not-the-token-0123456789")
        page.click("#token-submit")
        page.locator("#token-error", has_text="did not accept").wait_for()
        assert page.locator("#token-dialog[open]").count() == 1
        page.fill("#token-input", TOKEN)
        page.click("#token-submit")
        wait_js(page, "() => !document.getElementById('token-dialog').open")
        wait_js(page, "() => document.getElementById('connection').dataset.state === 'up'")
        page.locator("#tree-view .node", has_text="fake_root").wait_for()

        # Replies come over the event stream, which needs the token too.
        tab.send("could you pass me the apple?")
        reply = tab.robot_reply("Here is the apple.")
        assert tab.chips(reply) == ["grasp(apple)", "0.90", "done"]
        tab.send("thanks")
        tab.robot_reply("Happy to chat.")
        # The third in a burst of two: the rate limit, said plainly.
        tab.send("one more")
        page.locator("#chat-error", has_text="Slow down").wait_for()
        assert "too many utterances; wait" in page.inner_text("#chat-error")
        # The camera panel explains itself: this daemon has no detector to show frames from.
        page.locator("#camera-placeholder", has_text="live view").wait_for()
        tab.no_trace_shown()

        token_daemon.shutdown()  # the daemon goes away: the page says so and keeps trying
        wait_js(page, "() => document.getElementById('connection').dataset.state === 'down'", timeout_ms=10_000)
        assert "unreachable" in page.inner_text("#connection") or "lost" in page.inner_text("#connection")
        tab.no_trace_shown()
    finally:
        tab.close()


def test_the_wrong_saved_token_is_asked_for_again(browser, token_daemon):
    tab = Console(browser, token_daemon.url, wait_connected=False)
    page = tab.page
    try:
        page.locator("#token-dialog[open]").wait_for()
        page.keyboard.press("Escape")  # the dialog cannot be dismissed: nothing works without it
        assert page.locator("#token-dialog[open]").count() == 1
        page.evaluate("sessionStorage.setItem('manigpt-bt.token', 'stale-token-0123456789')")
        page.reload()
        page.locator("#token-dialog[open]").wait_for()
        assert page.evaluate("sessionStorage.getItem('manigpt-bt.token')") is None
        wait_until(lambda: page.locator("#token-dialog[open]").count() == 1, 5)
        tab.no_trace_shown()
    finally:
        tab.close()


def test_earlier_turns_are_a_click_away(browser, fake_daemon):
    from manigpt_bt.daemon.client import ApiClient

    daemon = fake_daemon()
    client = ApiClient(daemon.url, timeout_s=10)
    ids = [client.say(f"turn number {i}") for i in range(1, 106)]
    client.wait_for_turn(ids[-1], timeout_s=20)
    tab = Console(browser, daemon.url)
    page = tab.page
    try:
        wait_js(page, "() => document.querySelectorAll('#chat-log .turn').length === 100")
        assert "turn number 6" in page.locator("#chat-log .turn").first.inner_text()
        page.click(".earlier-button")
        wait_js(page, "() => document.querySelectorAll('#chat-log .turn').length === 105")
        turns = page.locator("#chat-log .turn .bubble.human .text").all_inner_texts()
        assert turns == [f"turn number {i}" for i in range(1, 106)]  # in order, each once
        assert page.locator(".earlier-button").count() == 0
        tab.no_trace_shown()
    finally:
        tab.close()


def test_on_a_narrow_screen_stop_stays_in_view(browser, fake_daemon):
    daemon = fake_daemon()
    tab = Console(browser, daemon.url)
    page = tab.page
    try:
        page.set_viewport_size({"width": 700, "height": 800})
        for scroll_y in (0, 10_000):
            page.evaluate("(y) => window.scrollTo(0, y)", scroll_y)
            box = page.locator("#stop-button").bounding_box()
            assert box is not None and 0 <= box["y"] and box["y"] + box["height"] <= 800, (scroll_y, box)
            assert box["height"] < 80
        page.click("#stop-button")
        page.locator("#stop-result", has_text="Stopped").wait_for()
        assert daemon.app.halts == 1
        tab.no_trace_shown()
    finally:
        tab.close()
