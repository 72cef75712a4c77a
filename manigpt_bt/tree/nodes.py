"""The built-in nodes of the YAML tree format that are not registered skills.

- :class:`Condition` — a check on one blackboard value (``equals``, ``not_equals``, ``in``,
  ``is_set``), parsed from YAML and evaluated without ``eval``.
- :class:`ConditionLeaf` — SUCCESS when its condition holds, FAILURE otherwise.
- :class:`Guard` — a decorator that checks its condition once, when it starts: if it holds the
  child runs to completion (a change on the blackboard meanwhile does not abort it, so a grasp is
  never cut off half-way); if not, the guard fails without ticking the child.
- :class:`TimeoutWithReason` — py_trees' timeout that also writes ``/outcome/reason``, so the
  reply can tell the person what timed out.
"""

from __future__ import annotations

import time
import typing
from dataclasses import dataclass
from typing import Any

import py_trees
from py_trees.common import Access, Status

from manigpt_bt.tree.skill import REASON_KEY

#: Comparison operators a condition may use, with what each expects as its operand.
CONDITION_OPS: dict[str, str] = {
    "equals": "a scalar",
    "not_equals": "a scalar",
    "in": "a list of scalars",
    "is_set": "true or false",
}

_MISSING = object()


@dataclass(frozen=True)
class Condition:
    """``key`` (a blackboard key), optional ``field`` (attribute or mapping key of the value), one op."""

    key: str
    op: str
    operand: Any
    field: str | None = None

    def value_of(self, raw: Any) -> Any:
        """The compared value: ``raw`` itself, or its ``field``; ``_MISSING`` when absent."""
        if raw is _MISSING or raw is None or self.field is None:
            return raw
        if isinstance(raw, dict):
            return raw.get(self.field, _MISSING)
        return getattr(raw, self.field, _MISSING)

    def holds(self, raw: Any) -> bool:
        """Whether the condition holds for the blackboard value ``raw`` (``_MISSING`` if unset)."""
        value = self.value_of(raw)
        present = value is not _MISSING and value is not None
        if self.op == "is_set":
            return present == bool(self.operand)
        if not present:
            # An unset key equals nothing; "not_equals" then holds, which is what a reader expects.
            return self.op == "not_equals"
        if self.op == "equals":
            return value == self.operand
        if self.op == "not_equals":
            return value != self.operand
        if self.op == "in":
            return value in self.operand
        raise ValueError(f"unknown condition op {self.op!r}")

    def describe(self) -> str:
        target = f"{self.key}.{self.field}" if self.field else self.key
        return f"{target} {self.op} {self.operand!r}"


class _ConditionReader(py_trees.behaviour.Behaviour):
    """Base of the condition nodes: a READ blackboard client on the condition's key."""

    condition: Condition

    def _attach_condition(self, condition: Condition) -> None:
        self.condition = condition
        self._bb = self.attach_blackboard_client(name=f"{self.name}.condition")
        self._bb.register_key(key=condition.key, access=Access.READ)

    def _check(self) -> bool:
        try:
            raw = self._bb.get(self.condition.key)
        except KeyError:
            raw = _MISSING
        return self.condition.holds(raw)


class ConditionLeaf(_ConditionReader):
    """A leaf that succeeds when its blackboard condition holds and fails otherwise."""

    def __init__(self, name: str, condition: Condition):
        py_trees.behaviour.Behaviour.__init__(self, name=name)
        self._attach_condition(condition)

    def update(self) -> Status:
        ok = self._check()
        self.feedback_message = f"{self.condition.describe()}: {'yes' if ok else 'no'}"
        return Status.SUCCESS if ok else Status.FAILURE


class Guard(_ConditionReader, py_trees.decorators.Decorator):
    """Run the child only if the condition holds when the guard starts; otherwise FAILURE."""

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour, condition: Condition):
        py_trees.decorators.Decorator.__init__(self, name=name, child=child)
        self._attach_condition(condition)
        self._open = False

    def tick(self) -> typing.Iterator[py_trees.behaviour.Behaviour]:
        if self.status != Status.RUNNING:
            self._open = self._check()
            self.feedback_message = f"{self.condition.describe()}: {'yes' if self._open else 'no'}"
            if not self._open and self.decorated.status != Status.INVALID:
                # A closed guard shows its child as not run, not with a status from an earlier entry.
                self.decorated.stop(Status.INVALID)
        if self._open:
            yield from self.decorated.tick()
        new_status = self.update()
        if new_status != Status.RUNNING:
            self.stop(new_status)
        self.status = new_status
        yield self

    def update(self) -> Status:
        return self.decorated.status if self._open else Status.FAILURE


class TimeoutWithReason(py_trees.decorators.Timeout):
    """Fail the child after ``duration`` seconds and write ``reason`` for the reply."""

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour, duration: float, reason: str,
                 reason_key: str = REASON_KEY):
        super().__init__(name=name, child=child, duration=duration)
        self.reason = reason
        self._bb = self.attach_blackboard_client(name=f"{name}.reason")
        self._reason_key = reason_key
        self._bb.register_key(key=reason_key, access=Access.WRITE)

    def update(self) -> Status:
        if self.decorated.status == Status.RUNNING and time.monotonic() > self.finish_time:
            self.decorated.stop(Status.INVALID)
            self.feedback_message = self.reason
            self._bb.set(self._reason_key, self.reason, overwrite=True)
            return Status.FAILURE
        return self.decorated.status
