"""A parsed, checked behaviour tree: what the loader validates before anything is constructed.

A :class:`TreeSpec` holds plain dataclasses, one per node, each with the ``file:line:col`` it
came from. Validation (``manigpt-bt tree validate``) stops here; building the py_trees
behaviours (:func:`manigpt_bt.tree.loader.build_tree`) is a separate step that gets services.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

from manigpt_bt.tree.nodes import Condition
from manigpt_bt.tree.registry import BehaviourSpec

COMPOSITE_KINDS = ("sequence", "selector", "parallel")
DECORATOR_KINDS = ("timeout", "retry", "inverter", "one_shot", "guard")
#: Every node kind the YAML format knows, in the order the docs list them.
NODE_KINDS = ("behaviour", *COMPOSITE_KINDS, *DECORATOR_KINDS, "condition", "include")


@dataclass
class LeafSpec:
    """A registered behaviour: its spec, checked parameters and the key of every port."""

    name: str
    where: str
    behaviour: BehaviourSpec
    params: dict[str, Any]
    keys: dict[str, str]  # port → blackboard key, after remapping (includes "reason")

    kind = "behaviour"

    def reads(self) -> list[str]:
        return [self.keys[p] for p in self.behaviour.reads]

    def writes(self) -> list[str]:
        return [self.keys[p] for p in (*self.behaviour.writes, "reason")]

    def remap_keys(self, fn: Callable[[str], str]) -> None:
        self.keys = {port: fn(key) for port, key in self.keys.items()}


@dataclass
class CompositeSpec:
    """``sequence`` / ``selector`` (``memory``) or ``parallel`` (``policy``, ``synchronise``)."""

    kind: str
    name: str
    where: str
    children: list[NodeSpec]
    memory: bool | None = None
    policy: str | None = None  # parallel: success_on_all | success_on_one
    synchronise: bool | None = None

    def reads(self) -> list[str]:
        return []

    def writes(self) -> list[str]:
        return []

    def remap_keys(self, fn: Callable[[str], str]) -> None:
        pass


@dataclass
class DecoratorSpec:
    """``timeout`` / ``retry`` / ``inverter`` / ``one_shot`` / ``guard`` around one child."""

    kind: str
    name: str
    where: str
    child: NodeSpec
    seconds: float | None = None  # timeout
    reason: str = ""  # timeout: written to the reason key when it fires
    reason_key: str = ""  # timeout
    attempts: int | None = None  # retry: failures tolerated before it fails
    one_shot_policy: str | None = None  # on_completion | on_successful_completion
    condition: Condition | None = None  # guard

    @property
    def children(self) -> list[NodeSpec]:
        return [self.child]

    def reads(self) -> list[str]:
        return [self.condition.key] if self.condition else []

    def writes(self) -> list[str]:
        return [self.reason_key] if self.kind == "timeout" else []

    def remap_keys(self, fn: Callable[[str], str]) -> None:
        if self.condition is not None:
            self.condition = _remap_condition(self.condition, fn)
        if self.reason_key:
            self.reason_key = fn(self.reason_key)


@dataclass
class ConditionSpec:
    """A ``condition`` leaf."""

    name: str
    where: str
    condition: Condition

    kind = "condition"
    children: list[NodeSpec] = field(default_factory=list)

    def reads(self) -> list[str]:
        return [self.condition.key]

    def writes(self) -> list[str]:
        return []

    def remap_keys(self, fn: Callable[[str], str]) -> None:
        self.condition = _remap_condition(self.condition, fn)


NodeSpec = LeafSpec | CompositeSpec | DecoratorSpec | ConditionSpec


def _remap_condition(c: Condition, fn: Callable[[str], str]) -> Condition:
    return Condition(key=fn(c.key), op=c.op, operand=c.operand, field=c.field)


def children_of(node: NodeSpec) -> list[NodeSpec]:
    return [] if isinstance(node, LeafSpec) else list(node.children)


def walk(node: NodeSpec) -> Iterator[NodeSpec]:
    """Every node of the subtree, depth first, parents before children."""
    yield node
    for child in children_of(node):
        yield from walk(child)


@dataclass
class TreeSpec:
    """A whole checked tree: the root node, the externally provided keys, the files it spans."""

    path: str
    root: NodeSpec
    provided: frozenset[str] = frozenset()
    files: tuple[str, ...] = ()

    def nodes(self) -> Iterator[NodeSpec]:
        return walk(self.root)

    def leaves(self) -> list[LeafSpec]:
        return [n for n in self.nodes() if isinstance(n, LeafSpec)]

    def blackboard(self) -> dict[str, dict[str, list[str]]]:
        """``{key: {"readers": [...], "writers": [...]}}`` by node name, for docs and ``tree show``."""
        out: dict[str, dict[str, list[str]]] = {}
        for node in self.nodes():
            for key in node.reads():
                out.setdefault(key, {"readers": [], "writers": []})["readers"].append(node.name)
            for key in node.writes():
                out.setdefault(key, {"readers": [], "writers": []})["writers"].append(node.name)
        return out
