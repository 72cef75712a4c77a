"""``manigpt-bt bench tick``: how fast the main tree ticks while Mani-GPT is thinking.

The tree is the real one (``manigpt_bt/assets/trees/manigpt.yaml`` and its includes) with the real dialogue
skills; the leaves that need a robot are replaced by stand-ins through the registry, by id
(the same substitution tests use), and the model by :class:`HeldDecisionPolicy`, whose decision
stays in flight until the benchmark ends. What is measured is the cost of a tick of a tree whose
tip is a decision in a worker — the tick loop's overhead while the slow leaf works.
"""

from __future__ import annotations

import contextlib
import statistics
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import py_trees
from py_trees.common import Status

from manigpt_bt.actions import Action
from manigpt_bt.errors import UsageError
from manigpt_bt.runtime.services import Services
from manigpt_bt.tree.loader import build_tree, parse_tree
from manigpt_bt.tree.registry import Registry, default_registry
from manigpt_bt.tree.skill import Skill

#: Dialogue skills run for real in the benchmark; every other id in the tree gets a stand-in.
REAL_IDS = frozenset({"wait_for_utterance", "decide", "action_is", "set_outcome", "generate_reply", "say",
                      "record_turn", "log_refusal"})
_BENCH_LABELS = ("apple", "cup", "water bottle", "knife", "sponge")


@dataclass
class _BenchDetection:
    label: str


@dataclass
class _BenchDecision:
    action: Action
    confidence: float


class HeldDecisionPolicy:
    """Stands in for Mani-GPT during the benchmark: ``decide`` blocks until :meth:`release`."""

    def __init__(self) -> None:
        self._released = threading.Event()

    def decide(self, ctx: Any) -> _BenchDecision:
        self._released.wait()
        return _BenchDecision(Action("respond"), 1.0)

    def reply(self, ctx: Any, action: Action, outcome: str, harm_category: str = "") -> str:
        return "benchmark reply"

    def release(self) -> None:
        self._released.set()


class RobotStandIn(Skill):
    """Stands in for a robot skill (perceive, grasp steps): writes a fixed scene and succeeds.

    Works for any declared interface: the port mapped to ``/scene/objects`` gets five
    detections, every other written port is left alone.
    """

    def setup(self, **kwargs: Any) -> None:
        pass  # no robot, no motion planner

    def update(self) -> Status:
        for port in self.spec.writes:
            if self.keys[port] == "/scene/objects":
                self.write(port, [_BenchDetection(label) for label in _BENCH_LABELS])
        return Status.SUCCESS


def bench_tick(tree_path: str | Path, ticks: int = 2000, warmup: int = 50, registry: Registry | None = None) -> dict:
    """Tick the tree ``ticks`` times with a decision in flight; ticks per second and latency.

    ``registry`` is the one whose ids the tree uses (default: every skill); it is copied, not changed.
    """
    if ticks < 1:
        raise UsageError(f"--ticks must be >= 1, got {ticks}")
    tree_path = Path(tree_path)
    policy = HeldDecisionPolicy()
    services = Services(policy=policy, scene="a kitchen")
    registry = (registry if registry is not None else default_registry()).copy()
    robot_ids = sorted({leaf.behaviour.id for leaf in parse_tree(tree_path, registry).leaves()} - REAL_IDS)
    with contextlib.ExitStack() as substitutions:
        for bid in robot_ids:
            substitutions.enter_context(registry.substitute(bid, RobotStandIn))
        root = build_tree(parse_tree(tree_path, registry), services)
    tree = py_trees.trees.BehaviourTree(root)
    tree.setup(timeout=py_trees.common.Duration.INFINITE.value)
    bb = py_trees.blackboard.Client(name="bench")
    for key in ("/dialogue/history", "/scene/description"):
        bb.register_key(key=key, access=py_trees.common.Access.WRITE)
    bb.set("/dialogue/history", [])
    bb.set("/scene/description", "a kitchen")
    services.inbox.put("could you pass me something to drink?", turn_id=1)
    try:
        for _ in range(warmup):
            tree.tick()
        tip = tree.tip()
        if tip is None or getattr(getattr(tip, "spec", None), "id", None) != "decide" or tip.status != Status.RUNNING:
            raise UsageError(f"the benchmark expects a decision in flight after warm-up; the tip is "
                             f"{tip.name if tip else None!r} ({tip.status.value if tip else 'no status'})")
        latencies = []
        start = time.perf_counter()
        for _ in range(ticks):
            t0 = time.perf_counter()
            tree.tick()
            latencies.append(time.perf_counter() - t0)
        elapsed = time.perf_counter() - start
    finally:
        policy.release()
        tree.root.stop(Status.INVALID)
        tree.shutdown()
        services.executor.shutdown(wait=True)
        py_trees.blackboard.Blackboard.clear()
    latencies.sort()
    return {
        "benchmark": "tick",
        "tree": str(tree_path),
        "nodes": sum(1 for _ in tree.root.iterate()),
        "ticks": ticks,
        "ticks_per_s": ticks / elapsed,
        "tick_ms_median": statistics.median(latencies) * 1e3,
        "tick_ms_p99": latencies[min(len(latencies) - 1, int(0.99 * len(latencies)))] * 1e3,
        "tip": "decide (in flight)",
        "stand_ins": robot_ids,
        "floor_ticks_per_s": 200,
    }
