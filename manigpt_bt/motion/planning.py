"""Joint-space motion planning with OMPL's RRTConnect, then path simplification.

The OMPL objects are built inside :func:`plan_joint_path` and only plain numpy arrays leave
it: OMPL's nanobind bindings warn about leaked instances when its objects outlive a call.

Reproducible: every query reseeds OMPL's seed generator from its own seed before it builds
its planner, so its samples do not depend on the queries before it; the search stops on a
budget of validity checks (a count, not the clock), with the time limit only as an outer cap,
and the simplification has no time budget at all (vertex reduction, which ends by itself), so
a loaded machine gives the same paths as a quiet one.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from manigpt_bt.errors import PlanningError


@dataclass(frozen=True)
class PlannerOptions:
    """Budgets and resolutions of :class:`JointPlanner`; angles rad, times s."""

    planner: str = "RRTConnect"  # an OMPL geometric planner class with setRange (RRTConnect, BKPIECE1, ...)
    time_limit_s: float = 1.0
    range_rad: float = 1.5  # RRTConnect's longest tree edge (joint-space L2 norm)
    validity_resolution_rad: float = 0.04  # edge checks every this much joint motion (L2); obstacles are padded to match
    attempts: int = 3  # fresh RRTConnect runs, each with time_limit_s / attempts, before giving up
    max_checks: int = 30000  # validity checks per RRTConnect run (the budget that normally ends a failing run)


#: Validity checks of the last search (``search_checks``) and shortcutting (``simplify_checks``).
LAST_STATS: dict[str, int] = {}


def plan_joint_path(start: np.ndarray, goal: np.ndarray, is_valid: Callable[[np.ndarray], bool],
                    lower_rad: np.ndarray, upper_rad: np.ndarray, options: PlannerOptions | None = None,
                    seed: int | None = None) -> list[np.ndarray]:
    """A collision-free joint path from ``start`` to ``goal`` (rad), simplified; raises :class:`PlanningError`.

    ``is_valid(q) -> bool`` is called on numpy arrays. The path is a list of waypoints; the
    straight segments between them are valid at ``validity_resolution_rad``.
    """
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    opts = options or PlannerOptions()
    start = np.asarray(start, dtype=float)
    goal = np.asarray(goal, dtype=float)
    dof = len(start)
    if seed is not None:
        # Reseeds OMPL's seed generator: the sampler and the simplifier built below draw the same
        # numbers whatever ran before. OMPL logs an error for a reseed after its first sample (the
        # "not deterministic" warning is about sampling already started, which this restarts).
        ou.setLogLevel(ou.LOG_NONE)
        ou.RNG.setSeed(int(seed) % 2_000_000_000 + 1)  # OMPL rejects seed 0
    ou.setLogLevel(ou.LOG_ERROR)
    LAST_STATS.clear()
    if _segment_valid(start, goal, is_valid, opts.validity_resolution_rad):
        return [start.copy(), goal.copy()]  # the straight line is free: no search needed

    space = ob.RealVectorStateSpace(dof)
    bounds = ob.RealVectorBounds(dof)
    for i in range(dof):
        bounds.setLow(i, float(lower_rad[i]))
        bounds.setHigh(i, float(upper_rad[i]))
    space.setBounds(bounds)
    setup = og.SimpleSetup(space)
    buffer = np.empty(dof)
    checks = [0]

    def valid(state) -> bool:
        checks[0] += 1
        buffer[:] = state[0:dof]
        return bool(is_valid(buffer))

    def budget(max_checks: int, seconds: float) -> ob.PlannerTerminationCondition:
        first, deadline = checks[0], time.perf_counter() + seconds
        return ob.PlannerTerminationCondition(
            lambda: checks[0] - first >= max_checks or time.perf_counter() > deadline)

    setup.setStateValidityChecker(valid)
    si = setup.getSpaceInformation()
    si.setStateValidityCheckingResolution(opts.validity_resolution_rad / space.getMaximumExtent())
    planner = getattr(og, opts.planner)(si)
    if hasattr(planner, "setRange"):
        planner.setRange(opts.range_rad)
    setup.setPlanner(planner)
    s = space.allocState()
    g = space.allocState()
    s[0:dof] = start.tolist()
    g[0:dof] = goal.tolist()
    setup.setStartAndGoalStates(s, g)
    for _ in range(max(1, opts.attempts)):
        setup.clear()
        setup.solve(budget(opts.max_checks, opts.time_limit_s / max(1, opts.attempts)))
        if setup.haveExactSolutionPath():  # an approximate solution stops short of the goal
            LAST_STATS["search_checks"] = checks[0]
            path = setup.getSolutionPath()
            _simplify(setup, path)
            LAST_STATS["simplify_checks"] = checks[0] - LAST_STATS["search_checks"]
            return [np.array(path.getState(i)[0:dof]) for i in range(path.getStateCount())]
    raise PlanningError(f"RRTConnect found no collision-free path in {opts.time_limit_s:.2f} s "
                        f"({opts.attempts} attempts)", reason="I could not find a safe path")


def _simplify(setup, path) -> None:
    """Shorten ``path`` in place: OMPL's vertex reduction (random pairs of vertices joined when the
    straight line between them is free), then close vertices collapsed.

    Measured on the planning benchmark's queries that need a search: OMPL's full
    ``simplifySolution`` (partial shortcuts, B-spline smoothing) spent ~5,400 validity checks
    (46 ms CPU median) for paths 3.5 % shorter in time once blended; this spends ~780 (9 ms).
    """
    simplifier = setup.getPathSimplifier()
    simplifier.reduceVertices(path)
    simplifier.collapseCloseVertices(path)


def _segment_valid(a: np.ndarray, b: np.ndarray, is_valid: Callable[[np.ndarray], bool], resolution: float) -> bool:
    n = max(1, int(np.ceil(np.linalg.norm(b - a) / resolution)))
    # Check the midpoint-first order OMPL uses: a blocked line usually fails in its middle.
    order = _bisection_order(n)
    return all(is_valid(a + (b - a) * (k / n)) for k in order)


def _bisection_order(n: int) -> list[int]:
    out, seen = [], set()
    queue = [(0, n)]
    while queue:
        lo, hi = queue.pop(0)
        if hi - lo < 1:
            continue
        mid = (lo + hi) // 2
        for k in (mid,):
            if k not in seen:
                seen.add(k)
                out.append(k)
        if hi - lo > 1:
            queue.append((lo, mid))
            queue.append((mid, hi))
    for k in range(n + 1):
        if k not in seen:
            out.append(k)
    return out


def path_length_rad(path: list[np.ndarray]) -> float:
    """Sum of the joint-space (L2) lengths of the path's segments (rad)."""
    return float(sum(np.linalg.norm(b - a) for a, b in zip(path[:-1], path[1:], strict=False)))


class JointPlanner:
    """Plans between joint configurations in a :class:`~manigpt_bt.motion.collision.CollisionWorld`."""

    def __init__(self, world, options: PlannerOptions | None = None):
        self.world = world
        self.options = options or PlannerOptions()

    def plan(self, q_start: np.ndarray, q_goal: np.ndarray, seed: int | None = None) -> list[np.ndarray]:
        """A simplified collision-free path (list of waypoints, rad); raises :class:`PlanningError` saying why not."""
        arm = self.world.arm
        for what, q in (("start", q_start), ("goal", q_goal)):
            q = np.asarray(q, dtype=float)
            if q.shape != (arm.dof,):
                raise PlanningError(f"the {what} configuration has shape {q.shape}; expected ({arm.dof},)")
            if not arm.within_limits(q, tol_rad=1e-6):
                bad = [i + 1 for i in range(arm.dof)
                       if not arm.limits.lower_rad[i] - 1e-6 <= q[i] <= arm.limits.upper_rad[i] + 1e-6]
                raise PlanningError(f"the {what} configuration is outside the limits of joints {bad}",
                                    reason="that pose is outside my joint limits")
            if not self.world.is_valid(np.clip(q, arm.limits.lower_rad, arm.limits.upper_rad)):
                hit = self.world.describe(q)
                raise PlanningError(f"the {what} configuration collides with {hit}",
                                    reason=f"the arm would hit {hit}")
        lo, hi = arm.limits.lower_rad, arm.limits.upper_rad
        # OMPL samples inside the bounds and the straight-line check interpolates between points
        # inside them, so the planner skips the limit check.
        return plan_joint_path(np.clip(q_start, lo, hi), np.clip(q_goal, lo, hi), self.world.is_collision_free,
                               lo, hi, self.options, seed=seed)
