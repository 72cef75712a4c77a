"""Time parameterisation of joint paths within the arm's velocity and acceleration limits.

Each straight segment of the (simplified) path is run with a trapezoidal velocity profile
along it, starting and ending at rest. The path speed on a segment is limited by the joint
that reaches its limit first (direction u, |u_i| * s_dot <= v_max_i, |u_i| * s_ddot <=
a_max_i), so every joint stays within its limits and all joints arrive together, on the
planned line. Stopping at each waypoint costs time on paths with many corners, but after
shortcutting a path has a few, and the executed motion never leaves the checked segments.
"""

from __future__ import annotations

import numpy as np

from manigpt_bt.errors import MotionError
from manigpt_bt.motion.trajectory import JointTrajectory


def time_parameterize(path: list[np.ndarray], max_velocity_rad_s: np.ndarray, max_acceleration_rad_s2: np.ndarray,
                      sample_period_s: float = 0.01, velocity_scale: float = 1.0) -> JointTrajectory:
    """A :class:`JointTrajectory` through ``path``'s waypoints (rad), sampled every ``sample_period_s`` (s).

    ``velocity_scale`` in (0, 1] scales both limits (a gentler motion near people).
    """
    if not 0.0 < velocity_scale <= 1.0:
        raise MotionError(f"velocity_scale {velocity_scale} must be in (0, 1]")
    if sample_period_s <= 0:
        raise MotionError(f"sample_period_s {sample_period_s} must be positive")
    waypoints = [np.asarray(p, dtype=float) for p in path]
    if not waypoints:
        raise MotionError("cannot time an empty path")
    v_max = np.asarray(max_velocity_rad_s, dtype=float) * velocity_scale
    a_max = np.asarray(max_acceleration_rad_s2, dtype=float) * velocity_scale
    times, positions, velocities = [0.0], [waypoints[0]], [np.zeros_like(waypoints[0])]
    t0 = 0.0
    for a, b in zip(waypoints[:-1], waypoints[1:], strict=False):
        delta = b - a
        length = float(np.linalg.norm(delta))
        if length < 1e-9:
            continue
        u = delta / length
        with np.errstate(divide="ignore"):
            s_dot_max = float(np.min(np.where(np.abs(u) > 1e-12, v_max / np.abs(u), np.inf)))
            s_ddot_max = float(np.min(np.where(np.abs(u) > 1e-12, a_max / np.abs(u), np.inf)))
        profile = _Trapezoid(length, s_dot_max, s_ddot_max)
        n = max(1, int(np.ceil(profile.duration / sample_period_s)))
        for k in range(1, n + 1):
            t = profile.duration * k / n
            s, s_dot = profile.at(t)
            times.append(t0 + t)
            positions.append(a + u * s)
            velocities.append(u * s_dot)
        positions[-1] = b.copy()  # the end is exact, not the profile's rounding
        velocities[-1] = np.zeros_like(b)
        t0 += profile.duration
    return JointTrajectory(np.array(times), np.array(positions), np.array(velocities))


class _Trapezoid:
    """Rest-to-rest motion over ``length`` with speed <= v and acceleration <= a (triangular when short)."""

    def __init__(self, length: float, v: float, a: float):
        self.length, self.a = length, a
        if length * a <= v * v:  # never reaches cruise speed
            self.v = float(np.sqrt(length * a))
            self.t_acc = self.v / a
            self.t_cruise = 0.0
        else:
            self.v = v
            self.t_acc = v / a
            self.t_cruise = (length - v * v / a) / v
        self.duration = 2 * self.t_acc + self.t_cruise

    def at(self, t: float) -> tuple[float, float]:
        """Distance along the segment and speed at time ``t`` (s)."""
        a, v, ta, tc = self.a, self.v, self.t_acc, self.t_cruise
        if t < ta:
            return 0.5 * a * t * t, a * t
        if t < ta + tc:
            return 0.5 * a * ta * ta + v * (t - ta), v
        td = min(t - ta - tc, ta)
        return 0.5 * a * ta * ta + v * tc + v * td - 0.5 * a * td * td, max(v - a * td, 0.0)
