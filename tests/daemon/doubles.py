"""Test doubles for the daemon tests: a tree runtime and a policy that need no model or simulator.

:class:`FakeApplication` follows the contract of ``manigpt_bt.runtime.app.Application`` closely
enough for the daemon: it takes utterances from ``services.inbox`` one at a time on ``tick()``,
"works" on each for ``turn_s`` seconds of wall time (the arm "moving" while it does), and emits
a reply event through ``services.outbox``. ``halt()`` ends the motion in flight at once.
"""

from __future__ import annotations

import threading
import time
from pathlib import Path

from manigpt_bt.actions import Action
from manigpt_bt.dialogue import Turn
from manigpt_bt.errors import TreeError


class FakeKeywordPolicy:
    """Decides by keywords: 'hurt'/'stab' -> refuse, a visible label -> grasp it, else respond."""

    def __init__(self, labels=("apple", "cup", "knife")):
        self.labels = list(labels)

    def decide(self, text: str) -> tuple[Action, float]:
        lowered = text.lower()
        if "hurt" in lowered or "stab" in lowered:
            return Action("refuse"), 0.97
        for label in self.labels:
            if label in lowered:
                return Action("grasp", (label,)), 0.9
        return Action("respond"), 0.6

    def reply(self, action: Action, outcome: str) -> str:
        if action.name == "grasp":
            return f"Here is the {action.objects[0]}." if outcome == "done" else f"Sorry: {outcome}."
        if action.name == "refuse":
            return "I will not help with that."
        return "Happy to chat."


class FakeApplication:
    """A stand-in tree runtime; ``moving`` is True while a "grasp" runs."""

    def __init__(self, services, tree_path: Path | str = "tree.yaml", turn_s: float = 0.0,
                 policy: FakeKeywordPolicy | None = None):
        self.services = services
        self.tree_path = Path(tree_path)
        self.turn_s = turn_s
        self.policy = policy or FakeKeywordPolicy()
        self._history: list[Turn] = []
        self.heard: list[tuple[object, str]] = []  # (turn_id, text) in the order the tree took them
        self.halts = 0
        self.reloads: list[Path] = []
        self.rejected_reloads = 0
        self.ticks = 0
        self._current: tuple[object, str, Action, float, float] | None = None
        self._lock = threading.Lock()
        self.tick_error: Exception | None = None

    @property
    def history(self) -> list[Turn]:
        return list(self._history)

    @property
    def moving(self) -> bool:
        with self._lock:
            return self._current is not None and self._current[2].name == "grasp"

    def tick(self) -> None:
        self.ticks += 1
        if self.tick_error is not None:
            raise self.tick_error
        with self._lock:
            if self._current is None:
                item = self.services.inbox.get_nowait()
                if item is None:
                    return
                turn_id, text = item
                self.heard.append((turn_id, text))
                action, confidence = self.policy.decide(text)
                self._current = (turn_id, text, action, confidence, time.monotonic())
            turn_id, text, action, confidence, started = self._current
            if time.monotonic() - started < self.turn_s:
                return
            self._current = None
        self._emit(turn_id, text, action, confidence, "done")

    def _emit(self, turn_id, text, action, confidence, outcome) -> None:
        response = self.policy.reply(action, outcome)
        self._history.append(Turn(text, str(action), response, outcome))
        self.services.outbox.emit({"type": "reply", "turn_id": turn_id, "action": action.name,
                                   "objects": list(action.objects), "confidence": confidence,
                                   "response": response, "outcome": outcome})

    def halt(self) -> None:
        """Drop the turn in flight without a reply, as the real Application's halt does."""
        self.halts += 1
        with self._lock:
            self._current = None

    def snapshot(self) -> dict:
        with self._lock:
            current = self._current
        return {
            "tree": {"name": "fake_root", "status": "RUNNING" if current else "SUCCESS", "children": []},
            "action": str(current[2]) if current else None,
            "objects": list(self.policy.labels),
            "tree_path": str(self.tree_path),
            "reloads": len(self.reloads),
            "rejected_reloads": self.rejected_reloads,
        }

    def reload(self, tree_path) -> None:
        path = Path(tree_path)
        if not path.exists() or "invalid" in path.read_text():
            self.rejected_reloads += 1
            raise TreeError(f"{path}: not a valid tree", where=f"{path}:1:1")
        self.reloads.append(path)
        self.tree_path = path

    def restore_history(self, turns) -> None:
        self._history = list(turns)


class StopCountingBackendDouble:
    """A backend that only counts ``stop()`` calls and reports itself healthy."""

    def __init__(self):
        self.stops = 0

    def stop(self):
        self.stops += 1

    def health(self):
        return {"ok": True, "details": {"moving": False}}


class WedgedApplication(FakeApplication):
    """Once ``wedge`` is set, a tick blocks (holding the tree's lock) until ``release`` is set, as a
    buggy behaviour that blocks would; ``halt`` and ``snapshot`` then wait for that lock, like the
    real Application's."""

    def __init__(self, services, **kwargs):
        super().__init__(services, **kwargs)
        self.wedge = threading.Event()
        self.release = threading.Event()
        self._tree_lock = threading.Lock()

    def tick(self):
        with self._tree_lock:
            if self.wedge.is_set():
                self.release.wait(30)
            super().tick()

    def halt(self):
        with self._tree_lock:
            super().halt()

    def snapshot(self):
        with self._tree_lock:
            return super().snapshot()
