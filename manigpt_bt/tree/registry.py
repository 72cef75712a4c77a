"""The registry of behaviour ids that YAML trees name, with each behaviour's declared interface.

A behaviour declares its parameters (type, default, range, choices) and its blackboard ports:
``reads``/``writes`` map a port name to its default key. A tree may remap keys (subtree
includes), so a behaviour always reaches the blackboard through ``self.keys[port]``.

    @register("say", doc="Speak the reply to the person.",
              params=[Param("prefix", str, default="", doc="text put before the reply")],
              reads={"text": "/reply/text"})
    class Say(Skill): ...

Tests substitute a double for a real id with :meth:`Registry.substitute`.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field, replace
from typing import Any

import py_trees

from manigpt_bt.config import did_you_mean
from manigpt_bt.errors import TreeError


class _Required:
    def __repr__(self) -> str:
        return "<required>"


REQUIRED: Any = _Required()


@dataclass(frozen=True)
class Param:
    """A declared behaviour parameter. ``type`` is one of int, float, str, bool, list, dict."""

    name: str
    type: type
    default: Any = REQUIRED
    doc: str = ""
    min: float | None = None
    max: float | None = None
    choices: tuple[Any, ...] | None = None
    unit: str = ""

    @property
    def required(self) -> bool:
        return self.default is REQUIRED

    def check(self, value: Any) -> Any:
        """Return ``value`` converted to the declared type, or raise ``ValueError`` saying what was expected."""
        if self.type is float and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if self.type in (int, float) and isinstance(value, bool) or not isinstance(value, self.type):
            raise ValueError(f"expected {self.type.__name__}, got {type(value).__name__} {value!r}")
        if self.min is not None and value < self.min:
            raise ValueError(f"{value!r} is below the minimum {self.min}")
        if self.max is not None and value > self.max:
            raise ValueError(f"{value!r} is above the maximum {self.max}")
        if self.choices is not None and value not in self.choices:
            raise ValueError(f"{value!r} is not one of {', '.join(map(repr, self.choices))}")
        return value

    def describe(self) -> str:
        bits = [self.type.__name__]
        if not self.required:
            bits.append(f"default {self.default!r}")
        if self.min is not None or self.max is not None:
            bits.append(f"range [{self.min if self.min is not None else '-inf'}, {self.max if self.max is not None else 'inf'}]")
        if self.choices:
            bits.append("one of " + "|".join(map(str, self.choices)))
        if self.unit:
            bits.append(self.unit)
        return f"{self.name} ({', '.join(bits)})" + (f": {self.doc}" if self.doc else "")


@dataclass(frozen=True)
class BehaviourSpec:
    """A registered behaviour: its id, the class that builds it, and its declared interface."""

    id: str
    cls: Callable[..., py_trees.behaviour.Behaviour]
    doc: str
    params: tuple[Param, ...] = ()
    reads: dict[str, str] = field(default_factory=dict)
    writes: dict[str, str] = field(default_factory=dict)

    def param(self, name: str) -> Param | None:
        return next((p for p in self.params if p.name == name), None)


class Registry:
    """Behaviour ids → specs. The loader looks ids up here; tests substitute doubles by id."""

    def __init__(self) -> None:
        self._specs: dict[str, BehaviourSpec] = {}

    def add(self, spec: BehaviourSpec) -> None:
        if spec.id in self._specs and self._specs[spec.id].cls is not spec.cls:
            raise TreeError(f"behaviour id {spec.id!r} registered twice")
        self._specs[spec.id] = spec

    def get(self, behaviour_id: str, where: str | None = None) -> BehaviourSpec:
        try:
            return self._specs[behaviour_id]
        except KeyError:
            raise TreeError(f"unknown behaviour {behaviour_id!r}{did_you_mean(behaviour_id, self._specs)}",
                            where=where) from None

    def __contains__(self, behaviour_id: str) -> bool:
        return behaviour_id in self._specs

    def ids(self) -> list[str]:
        return sorted(self._specs)

    def specs(self) -> list[BehaviourSpec]:
        return [self._specs[i] for i in self.ids()]

    def copy(self) -> Registry:
        out = Registry()
        out._specs = dict(self._specs)
        return out

    @contextlib.contextmanager
    def substitute(self, behaviour_id: str, cls: Callable[..., py_trees.behaviour.Behaviour]) -> Iterator[None]:
        """Build ``cls`` wherever a tree names ``behaviour_id`` (same declared interface), then restore."""
        original = self.get(behaviour_id)
        self._specs[behaviour_id] = replace(original, cls=cls)
        try:
            yield
        finally:
            self._specs[behaviour_id] = original


#: The registry the skills register into when ``manigpt_bt.skills`` is imported.
REGISTRY = Registry()


def register(behaviour_id: str, *, doc: str, params: list[Param] | tuple[Param, ...] = (),
             reads: dict[str, str] | None = None, writes: dict[str, str] | None = None,
             registry: Registry | None = None) -> Callable[[type], type]:
    """Class decorator: register a :class:`~manigpt_bt.tree.skill.Skill` under ``behaviour_id``."""

    def deco(cls: type) -> type:
        spec = BehaviourSpec(behaviour_id, cls, doc, tuple(params), dict(reads or {}), dict(writes or {}))
        cls.spec = spec
        (registry or REGISTRY).add(spec)
        return cls

    return deco


def default_registry() -> Registry:
    """The registry with every skill of ``manigpt_bt.skills`` imported and registered."""
    import manigpt_bt.skills as skills_pkg  # noqa: F401 - importing registers the skills
    from manigpt_bt.skills import load_all

    load_all()
    return REGISTRY
