"""Turns between the API and the tree: stored before they are acknowledged, queued in order,
closed when the tree's reply comes back.

The order the API acknowledged utterances in is the order the tree hears them: the store
insert and the inbox put happen under one lock, so turn ids and queue order agree even when
several clients post at once.
"""

from __future__ import annotations

import collections
import logging
import queue
import threading
import time
from typing import Any

from manigpt_bt.actions import Action, parse_action
from manigpt_bt.daemon.events import EventHub
from manigpt_bt.daemon.logs import log_event
from manigpt_bt.daemon.store import CANCELLED, INTERRUPTED, StorageError, TurnRecord, TurnStore
from manigpt_bt.dialogue import Turn
from manigpt_bt.errors import DaemonError, DataError
from manigpt_bt.runtime.services import Inbox

log = logging.getLogger("manigpt_bt.daemon.conversation")


#: How long (s) a failed utterance write keeps /healthz at 503 unless a later write succeeds.
ACCEPT_ERROR_TTL_S = 60.0


class QueueFull(DaemonError):
    """More turns are waiting than the daemon accepts; the client should retry later."""


class NotAccepting(DaemonError):
    """The daemon is stopping and takes no new turns."""


class Stopped(DaemonError):
    """The arm was stopped (the latch is set): no turn is taken until an explicit resume."""


def split_action(action: Any, objects: Any) -> tuple[str | None, tuple[str, ...]]:
    """Name and labels from a reply event, whose ``action`` may be a name, a syntax string or an Action."""
    if action is None:
        return None, tuple(objects or ())
    if isinstance(action, Action):
        return action.name, tuple(action.objects)
    text = str(action)
    if "(" in text:
        try:
            parsed = parse_action(text)
        except DataError:
            return text, tuple(objects or ())
        return parsed.name, tuple(parsed.objects) or tuple(objects or ())
    return text, tuple(str(o) for o in (objects or ()))


#: What the robot says when the person stops it in the middle of a turn.
STOPPED_REPLY = "I stopped, as you asked."
STOPPED_OUTCOME = "stopped by the person"


#: What the robot says about turns it will never run (restart, stop before they began).
INTERRUPTED_REPLY = ("I was stopped or restarted before I finished this, so I did not do it. "
                     "Please ask again if you still need it.")
CANCELLED_REPLY = "You stopped me before I began this, so I did not do it. Ask again after resuming."


class DaemonInbox(Inbox):
    """The runtime's inbox, remembering which turn the tree took last (the one in flight), with a gate.

    The tree drops a turn it is halted in without replying; knowing which turn that was lets
    the daemon close it ("stopped by the person") instead of leaving it pending forever.

    The gate is the latching stop's hold on the queue: while it is closed ``get_nowait`` hands
    nothing out, and :meth:`close_gate` empties the queue in the same critical section, so no
    turn queued before a stop can start after it (the tick thread takes under the same lock).
    """

    def __init__(self) -> None:
        super().__init__()
        self._items: collections.deque[tuple[Any, str]] = collections.deque()
        self._gate_lock = threading.Lock()
        self._open = True
        self.taken: Any = None
        self.on_taken: Any = None  # called with the turn id on the tick thread

    def put(self, text: str, turn_id: Any = None) -> None:
        with self._gate_lock:
            self._items.append((turn_id, text))

    def get_nowait(self) -> tuple[Any, str] | None:
        with self._gate_lock:
            if not self._open or not self._items:
                return None
            item = self._items.popleft()
            self.taken = item[0]
        if self.on_taken is not None:
            self.on_taken(item[0])
        return item

    def __len__(self) -> int:
        with self._gate_lock:
            return len(self._items)

    def close_gate(self) -> list[tuple[Any, str]]:
        """Hold every turn from now on; return (and forget) the queued ones, oldest first."""
        with self._gate_lock:
            self._open = False
            dropped = list(self._items)
            self._items.clear()
            return dropped

    def open_gate(self) -> None:
        with self._gate_lock:
            self._open = True

    @property
    def gate_open(self) -> bool:
        with self._gate_lock:
            return self._open


class Conversation:
    """The daemon's side of the dialogue: accept, queue, record, resume.

    The tree's events arrive on the tick thread; they are recorded (an fsync'd commit) and
    published by a recorder thread of their own, so a slow disk never stretches a tick.
    """

    def __init__(self, store: TurnStore, inbox: Any, hub: EventHub, max_pending: int = 1000):
        self.store = store
        self.inbox = inbox
        self.hub = hub
        if isinstance(inbox, DaemonInbox):
            inbox.on_taken = self._on_taken
        self.max_pending = max_pending
        self._lock = threading.Lock()
        self._pending = 0
        self._accepting = True
        self._events: queue.Queue = queue.Queue()
        self._recorder: threading.Thread | None = None
        self._recorder_stopping = threading.Event()
        self._latched = False
        # Why the store failed last, per writer (None while it works): /healthz reports it.
        self._accept_error: str | None = None
        self._accept_error_at = 0.0
        self._record_error: str | None = None

    # -- start-up -------------------------------------------------------------------------
    def resume(self, app: Any, resume_turns: int, now: float | None = None) -> dict:
        """Give the tree its history back and close the turns a previous run left open.

        A turn that was running or queued when the process stopped or died is marked
        ``interrupted`` and never run: a restart must not move the arm by itself (a grasp cut
        short by a crash would otherwise start again with nobody asking).
        """
        interrupted = self.interrupt_pending(now=now)
        history = self.store.dialogue(limit=resume_turns) if resume_turns else []
        if history:
            app.restore_history(history)
        with self._lock:
            self._pending = self.store.count_pending()
        summary = {"history_turns": len(history), "interrupted": interrupted}
        log_event(log, logging.INFO, "resume", "conversation resumed", **summary)
        return summary

    def interrupt_pending(self, now: float | None = None) -> list[int]:
        """Close every turn still pending as ``interrupted`` (start-up, shutdown); their ids."""
        closed = self.store.close_pending(outcome=INTERRUPTED, response=INTERRUPTED_REPLY, finished_at=now)
        for turn_id in closed:
            self.hub.publish("reply", {"turn_id": turn_id, "status": INTERRUPTED, "action": None, "objects": [],
                                       "confidence": None, "response": INTERRUPTED_REPLY, "outcome": INTERRUPTED})
        with self._lock:
            self._pending = max(0, self._pending - len(closed))
        return closed

    # -- the API's side -------------------------------------------------------------------
    def accept(self, text: str, client: str = "") -> TurnRecord:
        """Store ``text`` durably, queue it for the tree, and return its record (202 after this)."""
        with self._lock:
            if not self._accepting:
                raise NotAccepting("the daemon is stopping and takes no new utterances")
            if self._latched:
                # Queued now, it would run the moment someone resumes: a stale command moving the arm.
                raise Stopped("the robot is stopped; nothing is taken until someone resumes it "
                              "(POST /v1/resume, the console's Resume button, or manigpt-bt resume)")
            if self._pending >= self.max_pending:
                raise QueueFull(f"{self._pending} utterances are already waiting; try again later")
            try:
                record = self.store.add_turn(text, client=client, queued=True)
            except StorageError as exc:
                self._accept_error = str(exc)
                self._accept_error_at = time.monotonic()
                raise
            self._accept_error = None
            self.inbox.put(record.text, record.id)
            self._pending += 1
        self.hub.publish("turn", {"turn_id": record.id, "status": record.status})
        log_event(log, logging.INFO, "turn_accepted", "utterance accepted", turn_id=record.id,
                  chars=len(text), client=client)
        return record

    # -- the latching stop ----------------------------------------------------------------
    def latch(self) -> list[int]:
        """Hold the queue (nothing more reaches the tree) and drop what was waiting; their ids.

        Called first by a stop, before the arm and the tree are halted: between the two a tick
        could otherwise take the next queued turn and start moving again.
        """
        with self._lock:
            self._latched = True
            dropped = self.inbox.close_gate() if isinstance(self.inbox, DaemonInbox) else []
        return [turn_id for turn_id, _ in dropped if isinstance(turn_id, int)]

    def unlatch(self) -> None:
        with self._lock:
            self._latched = False
            if isinstance(self.inbox, DaemonInbox):
                self.inbox.open_gate()

    @property
    def latched(self) -> bool:
        with self._lock:
            return self._latched

    def cancel_dropped(self, turn_ids: list[int]) -> list[int]:
        """Close queued turns a stop dropped (``cancelled by the stop``); the ids closed."""
        closed = []
        for turn_id in turn_ids:
            try:
                if not self.store.finish_turn(turn_id, action=None, action_name=None, outcome=CANCELLED,
                                              response=CANCELLED_REPLY):
                    continue
            except StorageError as exc:  # left pending in the file: a restart marks it interrupted
                log_event(log, logging.ERROR, "cancel_failed", "could not record a dropped turn",
                          turn_id=turn_id, error=str(exc))
                continue
            closed.append(turn_id)
            self.hub.publish("reply", {"turn_id": turn_id, "status": "done", "action": None, "objects": [],
                                       "confidence": None, "response": CANCELLED_REPLY, "outcome": CANCELLED})
        with self._lock:
            self._pending = max(0, self._pending - len(closed))
        return closed

    def stop_accepting(self) -> None:
        with self._lock:
            self._accepting = False

    @property
    def pending_count(self) -> int:
        with self._lock:
            return self._pending

    def last_taken(self) -> int | None:
        """The turn the tree took from the inbox last (answered or not), if the inbox can tell."""
        turn_id = getattr(self.inbox, "taken", None)
        return turn_id if isinstance(turn_id, int) else None

    def close_stopped(self, turn_id: int, app: Any, action: str | None) -> bool:
        """Close a turn the person halted; put it in the tree's history so the model knows.

        False when the turn had been answered meanwhile (the halt came after the reply).
        """
        name, objects = split_action(action, ())
        action_text = f"{name}({', '.join(objects)})" if name else "respond()"
        if not self.store.finish_turn(turn_id, action=action_text, action_name=name or "respond", objects=objects,
                                      response=STOPPED_REPLY, outcome=STOPPED_OUTCOME):
            return False
        with self._lock:
            self._pending = max(0, self._pending - 1)
        record = self.store.get(turn_id)
        try:
            app.restore_history([*app.history, Turn(record.text, action_text, STOPPED_REPLY, STOPPED_OUTCOME)])
        except Exception:  # the turn is recorded either way; the model just will not see it
            log.error("could not add the stopped turn to the tree's history", exc_info=True)
        self.hub.publish("reply", {"turn_id": turn_id, "status": "done", "action": name or "respond",
                                   "objects": list(objects), "confidence": None, "response": STOPPED_REPLY,
                                   "outcome": STOPPED_OUTCOME})
        log_event(log, logging.WARNING, "turn_stopped", "turn stopped by the person", turn_id=turn_id,
                  action=action_text)
        return True

    # -- the tree's side ------------------------------------------------------------------
    def _on_taken(self, turn_id: Any) -> None:
        self.hub.publish("turn", {"turn_id": turn_id, "status": "started"})

    def on_event(self, event: dict) -> None:
        """Outbox listener (tick thread): hand the event to the recorder, or handle it here if none runs."""
        if self._recorder is None:
            self._handle(event)
        else:
            self._events.put(event)

    @property
    def storage_error(self) -> str | None:
        """Why the store fails now (None while it works): /healthz reports it.

        A failed utterance write counts until the next one succeeds, or for a minute: nobody may
        post again, and the health check must not stay red for ever after space returned.
        """
        if self._record_error:
            return self._record_error
        if self._accept_error and time.monotonic() - self._accept_error_at < ACCEPT_ERROR_TTL_S:
            return self._accept_error
        return None

    def start_recorder(self) -> None:
        self._recorder_stopping.clear()
        self._recorder = threading.Thread(target=self._record_loop, name="recorder", daemon=True)
        self._recorder.start()

    def flush(self, timeout_s: float = 1.0) -> bool:
        """Wait until every event so far is recorded; False after ``timeout_s``."""
        deadline = time.monotonic() + timeout_s
        while self._events.unfinished_tasks:
            if time.monotonic() > deadline:
                return False
            time.sleep(0.002)
        return True

    def stop_recorder(self, timeout_s: float = 1.0) -> bool:
        """Record what is queued, then end the recorder; True when it ended in time."""
        if self._recorder is None:
            return True
        self._recorder_stopping.set()  # a write waiting for disk space gives up
        self._events.put(None)
        self._recorder.join(timeout_s)
        ended = not self._recorder.is_alive()
        self._recorder = None
        return ended

    def _record_loop(self) -> None:
        while True:
            event = self._events.get()
            try:
                if event is None:
                    return
                self._handle_until_stored(event)
            except Exception:  # one bad event must not stop the recording of the next
                log.error("recording an event failed", exc_info=True, extra={"fields": {"event": "record_failed"}})
            finally:
                self._events.task_done()

    def _handle_until_stored(self, event: dict) -> None:
        """Record ``event``; while the store fails (a full disk), try again every half second.

        A reply that could not be written must not leave its turn pending for ever: it is kept
        (and the events after it wait behind it, in order) until space returns or the daemon stops.
        """
        delay = 0.1
        while True:
            try:
                self._handle(event)
            except StorageError as exc:
                if self._record_error is None:
                    log_event(log, logging.ERROR, "storage_error", "the store failed; retrying", error=str(exc))
                self._record_error = str(exc)
                if self._recorder_stopping.wait(delay):
                    return
                delay = min(0.5, delay * 2)
                continue
            if self._record_error is not None:
                log_event(log, logging.INFO, "storage_recovered", "the store works again")
                self._record_error = None
            return

    def _handle(self, event: dict) -> None:
        kind = event.get("type", "event")
        if kind == "reply":
            self._record_reply(event)
            return
        self.hub.publish(str(kind), {k: v for k, v in event.items() if k != "type"})

    def _record_reply(self, event: dict) -> None:
        turn_id = event.get("turn_id")
        name, objects = split_action(event.get("action"), event.get("objects"))
        action_text = f"{name}({', '.join(objects)})" if name else None
        confidence = event.get("confidence")
        confidence = float(confidence) if isinstance(confidence, int | float) else None
        outcome = str(event.get("outcome") or "done")
        response = str(event.get("response") or "")
        stored = False
        if isinstance(turn_id, int):
            stored = self.store.finish_turn(turn_id, action=action_text, action_name=name, objects=objects,
                                            confidence=confidence, response=response, outcome=outcome)
            if stored:
                with self._lock:
                    self._pending = max(0, self._pending - 1)
        data = {"turn_id": turn_id, "status": "done", "action": name, "objects": list(objects),
                "confidence": confidence, "response": response, "outcome": outcome}
        self.hub.publish("reply", data)
        level = logging.WARNING if name == "refuse" else logging.INFO
        log_event(log, level, "refusal" if name == "refuse" else "turn_done", "turn answered",
                  turn_id=turn_id, action=action_text, confidence=confidence, outcome=outcome, stored=stored)
