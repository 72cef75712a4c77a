"""Time parameterisation of joint paths within the arm's velocity and acceleration limits.

- :func:`time_optimal` (planned paths): TOPP-RA (the ``toppra`` library: time-optimal path
  parameterisation by reachability analysis) along a path that blends through the corners of
  the planner's waypoints. The path is a cubic spline by chord length through points laid
  densely along the straight segments, with the points within ``blend_radius_rad`` of each
  corner left out, so the spline follows the checked segments and rounds each corner inside
  that radius; TOPP-RA then times it within every joint's limits, rest to rest. The rounded
  corners leave the checked segments, so the caller checks the timed trajectory for collisions
  (``Motion.plan_to`` does, with :func:`off_path_samples`) and asks again with a smaller radius,
  or with ``blend_radius_rad=0`` (rest at each corner, exactly on the checked segments).
- :func:`time_parameterize`: :func:`time_optimal` with no blending: every segment rest to rest.
- :func:`time_parameterize_curve` (dense Cartesian lines: approach, lift): one trapezoid over
  the whole path, at the speed the most limiting segment allows, so a straight tool motion
  made of many small joint steps does not stop at each of them (its speed is capped along the
  tool line by the caller anyway).
"""

from __future__ import annotations

import numpy as np

from manigpt_bt.errors import MotionError
from manigpt_bt.motion.trajectory import JointTrajectory


def _check(path: list[np.ndarray], sample_period_s: float, velocity_scale: float) -> np.ndarray:
    if not 0.0 < velocity_scale <= 1.0:
        raise MotionError(f"velocity_scale {velocity_scale} must be in (0, 1]")
    if sample_period_s <= 0:
        raise MotionError(f"sample_period_s {sample_period_s} must be positive")
    if len(path) == 0:
        raise MotionError("cannot time an empty path")
    return np.array([np.asarray(p, dtype=float) for p in path])


def _path_limits(u: np.ndarray, v_max: np.ndarray, a_max: np.ndarray) -> tuple[float, float]:
    """Largest path speed and acceleration along unit direction(s) ``u`` (.., dof) that keep every joint in limits."""
    au = np.abs(u)
    with np.errstate(divide="ignore"):
        s_dot = np.where(au > 1e-12, v_max / au, np.inf)
        s_ddot = np.where(au > 1e-12, a_max / au, np.inf)
    return float(np.min(s_dot)), float(np.min(s_ddot))


#: TOPP-RA enforces the limits at its grid points. Along a straight segment the constant-
#: acceleration interpolation between them stays within them exactly; where a blend curves, the
#: acceleration between grid points can exceed them slightly. So it is given these fractions.
LIMIT_MARGIN = 0.995
BLEND_ACCELERATION_MARGIN = 0.97
#: Spacing of the points laid along a segment for the blended spline (rad, joint-space L2).
DENSE_STEP_RAD = 0.1
#: TOPP-RA's grid: a point every GRID_STEP_RAD of path (at least MIN_GRID, at most MAX_GRID
#: intervals), and FINE_GRID_POINTS across each blend (at most FINE_GRID_STEP_RAD apart).
GRID_STEP_RAD = 0.1
MIN_GRID = 20
MAX_GRID = 300
FINE_GRID_STEP_RAD = 0.01
FINE_GRID_POINTS = 120


def time_optimal(path: list[np.ndarray], max_velocity_rad_s: np.ndarray, max_acceleration_rad_s2: np.ndarray,
                 sample_period_s: float = 0.01, velocity_scale: float = 1.0, blend_radius_rad: float = 0.0,
                 acceleration_scale: float | None = None) -> JointTrajectory:
    """The time-optimal :class:`JointTrajectory` along ``path`` (waypoints, rad), rest to rest, by TOPP-RA.

    ``blend_radius_rad`` > 0 rounds each interior corner within that distance of it (at most
    0.45 of either neighbouring segment); 0 stops at every waypoint. ``velocity_scale`` in (0, 1]
    scales the velocity limits and, unless ``acceleration_scale`` is given, the acceleration
    limits too. Sampled every ``sample_period_s``; the last sample is the last waypoint.
    """
    q = _check(path, sample_period_s, velocity_scale)
    acc_scale = velocity_scale if acceleration_scale is None else acceleration_scale
    if not 0.0 < acc_scale <= 1.0:
        raise MotionError(f"acceleration_scale {acc_scale} must be in (0, 1]")
    v_max = np.asarray(max_velocity_rad_s, dtype=float) * velocity_scale * LIMIT_MARGIN
    a_max = np.asarray(max_acceleration_rad_s2, dtype=float) * acc_scale * LIMIT_MARGIN
    keep = [0] + [i for i in range(1, len(q)) if np.linalg.norm(q[i] - q[i - 1]) > 1e-9]
    q = q[keep]
    if len(q) == 1:
        return JointTrajectory(np.zeros(1), q[:1].copy(), np.zeros((1, q.shape[1])))
    if blend_radius_rad <= 0.0 or len(q) == 2:
        pieces = [_toppra(np.array([a, b]), v_max, a_max, sample_period_s) for a, b in zip(q[:-1], q[1:], strict=False)]
        return _concatenate(pieces)
    points, blends = _blended_points(q, blend_radius_rad)
    return _toppra(points, v_max, a_max * BLEND_ACCELERATION_MARGIN / LIMIT_MARGIN, sample_period_s, blends)


def _blended_points(q: np.ndarray, radius: float) -> tuple[np.ndarray, list[tuple[float, float]]]:
    """Points along the polyline ``q``, every <= DENSE_STEP_RAD, none within the blend radius of a corner.

    Also the blends' spans of the points' chord length (where the spline curves).
    """
    lengths = np.linalg.norm(np.diff(q, axis=0), axis=1)
    radii = np.zeros(len(q))
    for i in range(1, len(q) - 1):
        radii[i] = min(radius, 0.45 * lengths[i - 1], 0.45 * lengths[i])
    points = [q[0]]
    for i, length in enumerate(lengths):
        a, b = q[i], q[i + 1]
        lo, hi = radii[i], length - radii[i + 1]  # the straight part of the segment
        n = max(1, int(np.ceil((hi - lo) / DENSE_STEP_RAD)))
        for s in np.linspace(lo, hi, n + 1):
            if 1e-9 < s < length - 1e-9 or (s <= 1e-9 and i == 0) or (s >= length - 1e-9 and i == len(lengths) - 1):
                point = a + (b - a) * (s / length)
                if np.linalg.norm(point - points[-1]) > 1e-6:
                    points.append(point)
    if np.linalg.norm(points[-1] - q[-1]) > 1e-9:
        points.append(q[-1])
    points = np.array(points)
    chord = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    spans, along = [], np.concatenate([[0.0], np.cumsum(lengths)])
    for i in range(1, len(q) - 1):
        if radii[i] > 0:
            # The chord length runs a little short of the polyline's inside a blend: scale.
            at = along[i] * chord[-1] / along[-1]
            spans.append((at - 2.5 * radii[i], at + 2.5 * radii[i]))
    return points, spans


def _toppra(points: np.ndarray, v_max: np.ndarray, a_max: np.ndarray, sample_period_s: float,
            fine: list[tuple[float, float]] = ()) -> JointTrajectory:
    """TOPP-RA along the cubic spline (chord-length parameter) through ``points``, rest to rest.

    The grid has a point every GRID_STEP_RAD of chord length, and FINE_GRID_POINTS across
    each of the ``fine`` spans (the blends: TOPP-RA holds the limits at grid points, and where the
    path curves the acceleration between them would stray beyond them on a coarse grid).
    """
    import toppra
    import toppra.algorithm
    import toppra.constraint

    _quiet_toppra()
    chord = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    # Two points: a straight line, exactly; more: a cubic spline through them.
    spline = toppra.SplineInterpolator(chord, points, bc_type="natural" if len(points) > 2 else "not-a-knot")
    constraints = _constraints(v_max, a_max)
    # Constant acceleration between grid points evaluates the path itself, so the trajectory stays on it.
    length = float(chord[-1])
    grid = [np.linspace(0.0, length, int(np.clip(np.ceil(length / GRID_STEP_RAD), MIN_GRID, MAX_GRID)) + 1)]
    for lo, hi in fine:
        # As fine as the blend is tight: FINE_GRID_POINTS across it, never coarser than FINE_GRID_STEP_RAD.
        step = min(FINE_GRID_STEP_RAD, (hi - lo) / FINE_GRID_POINTS)
        lo, hi = max(lo, 0.0), min(hi, length)
        if hi > lo:
            grid.append(np.linspace(lo, hi, int(np.ceil((hi - lo) / step)) + 1))
    gridpoints = np.unique(np.concatenate(grid))
    gridpoints = gridpoints[np.concatenate([[True], np.diff(gridpoints) > 1e-7])]
    gridpoints[0], gridpoints[-1] = spline.path_interval
    instance = toppra.algorithm.TOPPRA(constraints, spline, gridpoints=gridpoints, parametrizer="ParametrizeConstAccel")
    trajectory = instance.compute_trajectory(0.0, 0.0)
    if trajectory is None:
        raise MotionError("TOPP-RA found no parameterisation within the joint limits")
    duration = float(trajectory.duration)
    n = max(1, int(np.ceil(duration / sample_period_s)))
    t = np.linspace(0.0, duration, n + 1)
    positions = np.asarray(trajectory(t), dtype=float)
    velocities = np.asarray(trajectory(t, 1), dtype=float)
    positions[0], positions[-1] = points[0], points[-1]
    velocities[0], velocities[-1] = 0.0, 0.0
    return JointTrajectory(t, positions, velocities)


def _concatenate(pieces: list[JointTrajectory]) -> JointTrajectory:
    times, positions, velocities = [pieces[0].times], [pieces[0].positions], [pieces[0].velocities]
    t0 = pieces[0].duration_s
    for piece in pieces[1:]:
        times.append(t0 + piece.times[1:])
        positions.append(piece.positions[1:])
        velocities.append(piece.velocities[1:])
        t0 += piece.duration_s
    return JointTrajectory(np.concatenate(times), np.concatenate(positions), np.concatenate(velocities))


_TOPPRA_QUIET = False
_CONSTRAINTS: dict[bytes, list] = {}


def _constraints(v_max: np.ndarray, a_max: np.ndarray) -> list:
    """TOPP-RA's joint velocity and acceleration constraints (they do not depend on the path: built once)."""
    import toppra.constraint

    key = np.concatenate([v_max, a_max]).tobytes()
    if key not in _CONSTRAINTS:
        if len(_CONSTRAINTS) > 64:
            _CONSTRAINTS.clear()
        _CONSTRAINTS[key] = [toppra.constraint.JointVelocityConstraint(np.column_stack([-v_max, v_max])),
                             toppra.constraint.JointAccelerationConstraint(np.column_stack([-a_max, a_max]))]
    return _CONSTRAINTS[key]


def _quiet_toppra() -> None:
    global _TOPPRA_QUIET
    if not _TOPPRA_QUIET:
        import logging

        logging.getLogger("toppra").setLevel(logging.WARNING)
        _TOPPRA_QUIET = True


def off_path_samples(trajectory: JointTrajectory, path: list[np.ndarray], tolerance_rad: float = 1e-3,
                     resolution_rad: float = 0.04) -> np.ndarray:
    """The samples of ``trajectory`` to collision-check: those farther than ``tolerance_rad`` from ``path``'s segments.

    Samples within the tolerance lie on segments the planner checked (its obstacle padding
    covers far more than that). Of the rest, one every ``resolution_rad`` of joint motion
    (L2) and the last of each run are returned, shape (k, dof).
    """
    q = np.asarray(trajectory.positions, dtype=float)
    w = np.asarray(path, dtype=float)
    if len(w) < 2:
        return q[np.linalg.norm(q - w[0], axis=1) > tolerance_rad] if len(w) else q
    a, d = w[:-1], np.diff(w, axis=0)  # (m, dof)
    dd = np.maximum(np.einsum("md,md->m", d, d), 1e-18)
    rel = q[:, None, :] - a[None, :, :]  # (n, m, dof)
    t = np.clip(np.einsum("nmd,md->nm", rel, d) / dd, 0.0, 1.0)
    distance = np.linalg.norm(rel - t[..., None] * d[None], axis=2).min(axis=1)
    off = distance > tolerance_rad
    out, last = [], None
    for i in np.flatnonzero(off):
        ending = i + 1 >= len(q) or not off[i + 1]
        if last is None or np.linalg.norm(q[i] - last) >= resolution_rad or ending:
            out.append(q[i])
            last = q[i]
    return np.array(out).reshape(-1, q.shape[1])


def time_parameterize(path: list[np.ndarray], max_velocity_rad_s: np.ndarray, max_acceleration_rad_s2: np.ndarray,
                      sample_period_s: float = 0.01, velocity_scale: float = 1.0) -> JointTrajectory:
    """A time-optimal :class:`JointTrajectory` through ``path``'s waypoints (rad), at rest at each (TOPP-RA).

    ``velocity_scale`` in (0, 1] scales both limits (a gentler motion near people).
    """
    return time_optimal(path, max_velocity_rad_s, max_acceleration_rad_s2, sample_period_s, velocity_scale)


def trapezoid_segments(path: list[np.ndarray], max_velocity_rad_s: np.ndarray, max_acceleration_rad_s2: np.ndarray,
                       sample_period_s: float = 0.01, velocity_scale: float = 1.0) -> JointTrajectory:
    """The earlier law, kept for comparison: each segment rest to rest with one trapezoid in the path parameter."""
    q = _check(path, sample_period_s, velocity_scale)
    v_max = np.asarray(max_velocity_rad_s, dtype=float) * velocity_scale
    a_max = np.asarray(max_acceleration_rad_s2, dtype=float) * velocity_scale
    times, positions, velocities = [np.zeros(1)], [q[:1]], [np.zeros((1, q.shape[1]))]
    t0 = 0.0
    for a, b in zip(q[:-1], q[1:], strict=False):
        length = float(np.linalg.norm(b - a))
        if length < 1e-9:
            continue
        u = (b - a) / length
        profile = Trapezoid(length, *_path_limits(u, v_max, a_max))
        t = profile.sample_times(sample_period_s)[1:]
        s, s_dot = profile.at(t)
        seg_q = a + s[:, None] * u
        seg_q[-1] = b  # the end is exact, not the profile's rounding
        times.append(t0 + t)
        positions.append(seg_q)
        velocities.append(s_dot[:, None] * u)
        t0 += profile.duration
    return JointTrajectory(np.concatenate(times), np.concatenate(positions), np.concatenate(velocities))


def time_parameterize_curve(path: list[np.ndarray], max_velocity_rad_s: np.ndarray,
                            max_acceleration_rad_s2: np.ndarray, sample_period_s: float = 0.01,
                            velocity_scale: float = 1.0) -> JointTrajectory:
    """One rest-to-rest trapezoid over the arc length of a dense ``path`` (rad), no stops between its points."""
    q = _check(path, sample_period_s, velocity_scale)
    v_max = np.asarray(max_velocity_rad_s, dtype=float) * velocity_scale
    a_max = np.asarray(max_acceleration_rad_s2, dtype=float) * velocity_scale
    steps = np.diff(q, axis=0)
    lengths = np.linalg.norm(steps, axis=1)
    keep = lengths > 1e-12
    if not np.any(keep):
        return JointTrajectory(np.zeros(1), q[:1].copy(), np.zeros((1, q.shape[1])))
    u = steps[keep] / lengths[keep, None]
    s_dot_max, s_ddot_max = _path_limits(u, v_max, a_max)
    arc = np.concatenate([[0.0], np.cumsum(lengths)])
    profile = Trapezoid(float(arc[-1]), s_dot_max, s_ddot_max)
    t = profile.sample_times(sample_period_s)
    s, s_dot = profile.at(t)
    positions = np.column_stack([np.interp(s, arc, q[:, j]) for j in range(q.shape[1])])
    positions[-1] = q[-1]
    # Joint velocity = direction of the segment at s times the path speed.
    seg = np.clip(np.searchsorted(arc, s, side="right") - 1, 0, len(steps) - 1)
    direction = np.where(lengths[seg, None] > 1e-12, steps[seg] / np.maximum(lengths[seg, None], 1e-12), 0.0)
    velocities = direction * s_dot[:, None]
    velocities[-1] = 0.0
    return JointTrajectory(t, positions, velocities)


class Trapezoid:
    """Rest-to-rest motion over ``length`` with speed <= ``v`` and acceleration <= ``a`` (triangular when short)."""

    def __init__(self, length: float, v: float, a: float):
        if not (v > 0 and a > 0):
            raise MotionError(f"speed {v} and acceleration {a} limits must be positive")
        self.length, self.a = length, a
        if length * a <= v * v:  # too short to reach cruise speed
            self.v = float(np.sqrt(length * a))
            self.t_acc = self.v / a
            self.t_cruise = 0.0
        else:
            self.v = v
            self.t_acc = v / a
            self.t_cruise = (length - v * v / a) / v
        self.duration = 2 * self.t_acc + self.t_cruise

    def sample_times(self, period_s: float) -> np.ndarray:
        """0 to the duration in about ``period_s`` steps, both ends included (s)."""
        n = max(1, int(np.ceil(self.duration / period_s)))
        return np.linspace(0.0, self.duration, n + 1)

    def at(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Distance along the path and path speed at times ``t`` (s)."""
        t = np.asarray(t, dtype=float)
        a, v, ta, tc = self.a, self.v, self.t_acc, self.t_cruise
        td = np.clip(t - ta - tc, 0.0, ta)
        s = np.where(t < ta, 0.5 * a * t * t,
                     np.where(t < ta + tc, 0.5 * a * ta * ta + v * (t - ta),
                              0.5 * a * ta * ta + v * tc + v * td - 0.5 * a * td * td))
        s_dot = np.where(t < ta, a * t, np.where(t < ta + tc, v, np.maximum(v - a * td, 0.0)))
        return np.minimum(s, self.length), s_dot
