"""Time parameterisation of joint paths within the arm's velocity and acceleration limits.

Two laws, both trapezoidal in the path parameter, so every joint moves in step and the
executed motion stays on the checked path:

- :func:`time_parameterize` (planned paths): each straight segment runs rest to rest. The
  speed along a segment is limited by the joint that reaches its limit first (direction u,
  |u_i| s' <= v_max_i, |u_i| s'' <= a_max_i). Stopping at each waypoint costs a little time, but
  after shortcutting a planned path has few corners, and a stop turns the corner exactly.
- :func:`time_parameterize_curve` (dense Cartesian lines: approach, lift): one trapezoid over
  the whole path, at the speed the most limiting segment allows, so a straight tool motion
  made of many small joint steps does not stop at each of them.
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


def time_parameterize(path: list[np.ndarray], max_velocity_rad_s: np.ndarray, max_acceleration_rad_s2: np.ndarray,
                      sample_period_s: float = 0.01, velocity_scale: float = 1.0) -> JointTrajectory:
    """A :class:`JointTrajectory` through ``path``'s waypoints (rad), at rest at each, sampled every ``sample_period_s``.

    ``velocity_scale`` in (0, 1] scales both limits (a gentler motion near people).
    """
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
