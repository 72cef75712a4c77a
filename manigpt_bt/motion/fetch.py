"""Run the real grasp subtree once, in simulation: look, fetch one object, hand it over.

Used by ``manigpt-bt bench grasp`` and the end-to-end tests. The tree is ``perceive`` followed
by the shipped ``grasp.yaml`` exactly as the main tree includes it; the decision is replaced by
writing ``/decision/target``, which is what ``decide`` would write for ``grasp(x)``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import py_trees
from py_trees.common import Access, Status

from manigpt_bt import resources
from manigpt_bt.tree.skill import REASON_KEY

GRASP_TREE = resources.tree_file("grasp.yaml")

_FETCH_TREE = """
blackboard:
  provided: [/decision/target]
root:
  name: Fetch
  memory: true
  sequence:
    - behaviour: perceive
    - include: {include}
"""


@dataclass(frozen=True)
class FetchOutcome:
    """How one fetch went: ``ok``, the reason on failure, wall-clock and simulated seconds, ticks."""

    label: str
    ok: bool
    reason: str
    wall_s: float
    sim_s: float
    ticks: int
    failed_node: str = ""
    #: Simulated and wall-clock seconds by phase (:data:`PHASES`); the simulator stands still while
    #: the skills compute (lock-step), so planning shows in the wall column and in ``compute_s``.
    phase_sim_s: dict[str, float] = field(default_factory=dict)
    phase_wall_s: dict[str, float] = field(default_factory=dict)
    compute_s: float = 0.0  # wall seconds inside the motion facade (IK, planning, timing, checks)


#: The phase of a fetch each grasp-tree behaviour (by class) belongs to.
PHASES = {"Perceive": "perceive", "LocateTarget": "plan", "ChooseGrasp": "plan", "MoveToPregrasp": "pregrasp",
          "Approach": "approach", "CloseGripper": "close", "Lift": "lift", "VerifyGrasp": "verify",
          "MoveToHandover": "carry", "ReleaseOnTake": "handover", "MoveHome": "home", "Recover": "recover"}


def _phase(node: Any) -> str:
    return PHASES.get(type(node).__name__, "other")


def _time_work(node: Any, backend: Any, phase_sim: dict[str, float]) -> None:
    """Add the simulated seconds of each run of ``node``'s worker to ``phase_sim`` under its phase.

    Read in the worker, before and after its work: the lock-step simulator advances only for the
    worker's own commands, so the figure is exact (a tick-by-tick split would depend on when the
    ticks fall).
    """
    begin, phase = node.begin, _phase(node)

    def timed_begin() -> Any:
        work = begin()

        def timed(cancel: Any) -> Any:
            t0 = float(getattr(backend, "sim_time_s", 0.0))
            try:
                return work(cancel)
            finally:
                phase_sim[phase] = phase_sim.get(phase, 0.0) + float(getattr(backend, "sim_time_s", 0.0)) - t0

        return timed

    node.begin = timed_begin


def build_fetch_tree(services: Any, grasp_tree: Path = GRASP_TREE) -> py_trees.behaviour.Behaviour:
    """``perceive`` then the grasp subtree, built with ``services``."""
    from manigpt_bt.tree.loader import build_tree, parse_tree_text
    from manigpt_bt.tree.registry import default_registry

    text = _FETCH_TREE.format(include=grasp_tree.name)
    spec = parse_tree_text(text, default_registry(), file="fetch.yaml", base=grasp_tree.parent)
    return build_tree(spec, services)


def fetch(services: Any, label: str, *, timeout_s: float = 300.0, tick_period_s: float = 0.005,
          grasp_tree: Path = GRASP_TREE, on_tick: Any = None) -> FetchOutcome:
    """Fetch ``label`` with the real skills on ``services.backend``; never raises for a failed grasp."""
    root = build_fetch_tree(services, grasp_tree)
    backend = services.backend
    phase_sim: dict[str, float] = {}
    for node in root.iterate():
        if hasattr(node, "begin"):  # a SlowSkill: its worker is what moves the arm
            _time_work(node, backend, phase_sim)
    tree = py_trees.trees.BehaviourTree(root)
    tree.setup(timeout=15.0)
    client = py_trees.blackboard.Client(name="fetch-driver")
    for key in ("/decision/target", REASON_KEY):
        client.register_key(key=key, access=Access.WRITE)
    client.set("/decision/target", label, overwrite=True)
    client.set(REASON_KEY, "", overwrite=True)
    sim0 = float(getattr(backend, "sim_time_s", 0.0))
    motion = getattr(services, "motion", None)
    compute0 = float(getattr(motion, "compute_s", 0.0))
    start = time.perf_counter()
    ticks = 0
    failed = ""
    phase_wall: dict[str, float] = {}
    running = "other"  # the phase of the leaf that ran since the last tick
    last_wall = start
    try:
        while True:
            tree.tick()
            ticks += 1
            now_wall = time.perf_counter()
            phase_wall[running] = phase_wall.get(running, 0.0) + now_wall - last_wall
            last_wall = now_wall
            active = next((n for n in root.iterate() if n.status == Status.RUNNING and not n.children), None)
            running = _phase(active) if active is not None else "other"
            if not failed:
                # The first leaf seen failing is the cause; the recovery that follows fails too.
                failed = next((n.name for n in root.iterate() if n.status == Status.FAILURE and not n.children
                               and n.name != "recover"), "")
            if on_tick is not None:
                on_tick(tree, ticks)
            if root.status != Status.RUNNING:
                break
            if time.perf_counter() - start > timeout_s:
                root.stop(Status.INVALID)
                return FetchOutcome(label, False, f"timed out after {timeout_s:.0f} s", time.perf_counter() - start,
                                    float(getattr(backend, "sim_time_s", 0.0)) - sim0, ticks)
            time.sleep(tick_period_s)
    finally:
        tree.shutdown()
    reason = ""
    if root.status != Status.SUCCESS:
        reason = client.get(REASON_KEY) or "the grasp failed"
    else:
        failed = ""
    return FetchOutcome(label, root.status == Status.SUCCESS, reason, time.perf_counter() - start,
                        float(getattr(backend, "sim_time_s", 0.0)) - sim0, ticks, failed,
                        {k: round(v, 4) for k, v in phase_sim.items()},
                        {k: round(v, 4) for k, v in phase_wall.items()},
                        round(float(getattr(motion, "compute_s", 0.0)) - compute0, 4))
