"""Turns between the API and the tree: stored before they are acknowledged, queued in order,
closed when the tree's reply comes back.

The order the API acknowledged utterances in is the order the tree hears them: the store
insert and the inbox put happen under one lock, so turn ids and queue order agree even when
several clients post at once.
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from typing import Any

from manigpt_bt.actions import Action, parse_action
from manigpt_bt.daemon.events import EventHub
from manigpt_bt.daemon.logs import log_event
from manigpt_bt.daemon.store import EXPIRED, TurnRecord, TurnStore
from manigpt_bt.dialogue import Turn
from manigpt_bt.errors import DaemonError, DataError
from manigpt_bt.runtime.services import Inbox

log = logging.getLogger("manigpt_bt.daemon.conversation")


class QueueFull(DaemonError):
    """More turns are waiting than the daemon accepts; the client should retry later."""


class NotAccepting(DaemonError):
    """The daemon is stopping and takes no new turns."""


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


class DaemonInbox(Inbox):
    """The runtime's inbox, remembering which turn the tree took last (the one in flight).

    The tree drops a turn it is halted in without replying; knowing which turn that was lets
    the daemon close it ("stopped by the person") instead of leaving it pending forever.
    """

    def __init__(self) -> None:
        super().__init__()
        self.taken: Any = None
        self.on_taken: Any = None  # called with the turn id on the tick thread

    def get_nowait(self) -> tuple[Any, str] | None:
        item = super().get_nowait()
        if item is not None:
            self.taken = item[0]
            if self.on_taken is not None:
                self.on_taken(item[0])
        return item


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

    # -- start-up -------------------------------------------------------------------------
    def resume(self, app: Any, resume_turns: int, requeue_max_age_s: float, now: float | None = None) -> dict:
        """Give the tree its history back and re-queue the turns a previous run acknowledged.

        A pending turn older than ``requeue_max_age_s`` is closed as expired instead of run:
        an arm that starts fetching a knife someone asked for an hour ago is a hazard.
        """
        now = time.time() if now is None else now
        history = self.store.dialogue(limit=resume_turns) if resume_turns else []
        if history:
            app.restore_history(history)
        requeued, expired = [], []
        for record in self.store.pending():
            if now - record.received_at > requeue_max_age_s:
                self.store.finish_turn(
                    record.id, action=None, action_name=None, outcome=EXPIRED,
                    response="I was restarted long after you asked this, so I did not act on it. "
                             "Please ask again if you still need it.")
                expired.append(record.id)
                continue
            self._queue(record)
            requeued.append(record.id)
        with self._lock:
            self._pending = self.store.count_pending()
        summary = {"history_turns": len(history), "requeued": requeued, "expired": expired}
        log_event(log, logging.INFO, "resume", "conversation resumed", **summary)
        return summary

    # -- the API's side -------------------------------------------------------------------
    def accept(self, text: str, client: str = "") -> TurnRecord:
        """Store ``text`` durably, queue it for the tree, and return its record (202 after this)."""
        with self._lock:
            if not self._accepting:
                raise NotAccepting("the daemon is stopping and takes no new utterances")
            if self._pending >= self.max_pending:
                raise QueueFull(f"{self._pending} utterances are already waiting; try again later")
            record = self.store.add_turn(text, client=client, queued=True)
            self.inbox.put(record.text, record.id)
            self._pending += 1
        self.hub.publish("turn", {"turn_id": record.id, "status": record.status})
        log_event(log, logging.INFO, "turn_accepted", "utterance accepted", turn_id=record.id,
                  chars=len(text), client=client)
        return record

    def _queue(self, record: TurnRecord) -> None:
        self.store.mark_queued(record.id)
        self.inbox.put(record.text, record.id)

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

    def start_recorder(self) -> None:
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
                self._handle(event)
            except Exception:  # one bad event must not stop the recording of the next
                log.error("recording an event failed", exc_info=True, extra={"fields": {"event": "record_failed"}})
            finally:
                self._events.task_done()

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
