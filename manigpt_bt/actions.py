"""The four actions of Mani-GPT and their text syntax (``grasp(apple, cup)``, ``respond()``).

This is the one place that parses and formats actions; data, model, evaluation and skills use it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from manigpt_bt.errors import DataError

ACTION_NAMES: tuple[str, ...] = ("grasp", "confirm", "respond", "refuse")
#: Actions that must name at least one object.
OBJECT_ACTIONS: frozenset[str] = frozenset({"grasp", "confirm"})

_ACTION_RE = re.compile(r"^\s*([a-z_]+)\s*\((.*)\)\s*$", re.DOTALL)


@dataclass(frozen=True)
class Action:
    """One decision: an action name and the labels it is about (exactly as in view)."""

    name: str
    objects: tuple[str, ...] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        if self.name not in ACTION_NAMES:
            raise DataError(f"unknown action {self.name!r}; expected one of {', '.join(ACTION_NAMES)}")
        if self.name in OBJECT_ACTIONS and not self.objects:
            raise DataError(f"action {self.name}() needs at least one object")

    def __str__(self) -> str:
        return f"{self.name}({', '.join(self.objects)})"

    def object_set(self) -> frozenset[str]:
        """Labels compared case-insensitively, order ignored (the eval format's rule)."""
        return frozenset(o.lower() for o in self.objects)


def parse_action(text: str, visible: list[str] | None = None) -> Action:
    """Parse ``name(label, …)``; with ``visible`` every label must be one of them.

    Labels are matched to ``visible`` case-insensitively and returned in their visible spelling.
    """
    m = _ACTION_RE.match(text or "")
    if not m:
        raise DataError(f"malformed action {text!r}; expected e.g. 'grasp(apple)' or 'respond()'")
    name, inner = m.group(1), m.group(2).strip()
    labels = tuple(s.strip() for s in inner.split(",")) if inner else ()
    if any(not s for s in labels):
        raise DataError(f"empty label in action {text!r}")
    if visible is not None:
        by_lower = {v.lower(): v for v in visible}
        resolved = []
        for label in labels:
            if label.lower() not in by_lower:
                raise DataError(f"action {text!r} names {label!r}, which is not in view: {', '.join(visible)}")
            resolved.append(by_lower[label.lower()])
        labels = tuple(resolved)
    return Action(name, labels)
