"""What every robot backend offers (simulator or real arm), and the small types it returns.

A backend is a context manager with no global state. ``execute`` never blocks: it returns a
:class:`MotionHandle` the caller polls, waits on or cancels, so a behaviour-tree tick never waits
for the arm. Trajectories outside the robot's joint position or velocity limits are refused
with :class:`~manigpt_bt.errors.RobotError` before anything moves (:func:`check_trajectory`).
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from manigpt_bt.errors import RobotError
from manigpt_bt.motion.trajectory import JointTrajectory
from manigpt_bt.robot.config import RobotConfig


@dataclass(frozen=True)
class GripperState:
    """The gripper after a command: opening ``width_m`` (m), whether the fingers stopped on
    something (``grasped``) and, where the backend knows it, the label of what they hold."""

    width_m: float
    grasped: bool
    holding: str | None = None


@dataclass
class CameraFrame:
    """One wrist-camera capture.

    ``rgb`` (H, W, 3) uint8; ``depth`` (H, W) float32 metres along the optical axis (0 = no
    return); ``segmentation`` (H, W) int32 object ids (-1 background) where the source gives one;
    ``K`` the 3×3 intrinsics (px); ``base_T_camera`` the 4×4 pose of the optical frame in the base
    frame; ``labels`` maps segmentation ids to object labels; ``stamp_s`` the capture time (s).
    """

    rgb: np.ndarray
    depth: np.ndarray
    K: np.ndarray
    base_T_camera: np.ndarray
    segmentation: np.ndarray | None = None
    labels: dict[int, str] = field(default_factory=dict)
    stamp_s: float = 0.0

    @property
    def height_px(self) -> int:
        return int(self.rgb.shape[0])

    @property
    def width_px(self) -> int:
        return int(self.rgb.shape[1])


@dataclass(frozen=True)
class BackendHealth:
    """``ok`` when the backend can take commands; ``message`` says why not; ``details`` free-form."""

    ok: bool
    message: str = ""
    details: dict[str, Any] = field(default_factory=dict)


class MotionHandle:
    """A trajectory in flight. Thread-safe; the backend finishes it once.

    ``done()`` polls, ``wait(timeout_s)`` blocks up to ``timeout_s`` and says whether it finished,
    ``cancel()`` asks the backend to stop this motion, ``error`` is None on success or a short
    reason ("cancelled", "tracking error 0.2 rad on joint_2") once done.
    """

    def __init__(self, on_cancel: Any = None) -> None:
        self._done = threading.Event()
        self._error: str | None = None
        self._on_cancel = on_cancel
        self._lock = threading.Lock()

    def done(self) -> bool:
        return self._done.is_set()

    def wait(self, timeout_s: float | None = None) -> bool:
        return self._done.wait(timeout_s)

    def cancel(self) -> None:
        if self._done.is_set():
            return
        if self._on_cancel is not None:
            self._on_cancel(self)
        else:
            self.finish("cancelled")

    @property
    def error(self) -> str | None:
        return self._error

    def finish(self, error: str | None = None) -> None:
        """Called by the backend: mark the motion finished (``error`` None on success)."""
        with self._lock:
            if self._done.is_set():
                return
            self._error = error
            self._done.set()


@runtime_checkable
class RobotBackend(Protocol):
    """The arm, gripper and wrist camera, simulated or real. Joint values in rad, arm joints 1–7."""

    robot: RobotConfig

    def __enter__(self) -> RobotBackend: ...

    def __exit__(self, *exc: Any) -> None: ...

    def close(self) -> None:
        """Release the simulator or the connection; safe to call twice."""

    def joint_positions(self) -> np.ndarray:
        """Current arm joint positions, shape (7,), rad."""

    def execute(self, trajectory: JointTrajectory) -> MotionHandle:
        """Start tracking ``trajectory`` (from the current state); return at once.

        Raises :class:`RobotError` for a trajectory outside the joint position or velocity
        limits, or one that does not start at the current joint positions. A new trajectory
        replaces one in flight (whose handle finishes with error "preempted").
        """

    def stop(self) -> None:
        """Stop the arm where it is (any motion in flight finishes with error "stopped")."""

    def open_gripper(self, width_m: float | None = None) -> GripperState:
        """Open to ``width_m`` (m; default fully) and return when the fingers stop."""

    def close_gripper(self, width_m: float = 0.0) -> GripperState:
        """Close toward ``width_m`` (m) and return when the fingers stop, on an object or not."""

    def gripper_state(self) -> GripperState:
        """The gripper now."""

    def capture(self) -> CameraFrame:
        """One RGB-D (+ segmentation) frame from the wrist camera."""

    def health(self) -> BackendHealth:
        """Whether the backend can take commands, and why not."""


def check_trajectory(trajectory: JointTrajectory, robot: RobotConfig, *, start_rad: np.ndarray | None = None,
                     start_tolerance_rad: float = 0.05, velocity_margin: float = 1.05) -> None:
    """Raise :class:`RobotError` saying what is wrong if ``trajectory`` must not be executed.

    Checks shapes, increasing times, positions within the URDF limits, velocities (given and
    implied by consecutive waypoints) within ``velocity_margin`` × the planning limits, and,
    when ``start_rad`` is given, that the first waypoint is within ``start_tolerance_rad`` of it.
    """
    times = np.asarray(trajectory.times, dtype=float)
    q = np.asarray(trajectory.positions, dtype=float)
    v = np.asarray(trajectory.velocities, dtype=float)
    dof = robot.dof
    if times.ndim != 1 or len(times) == 0:
        raise RobotError(f"trajectory times must be a non-empty 1-D array, got shape {times.shape}")
    if q.shape != (len(times), dof) or v.shape != (len(times), dof):
        raise RobotError(f"trajectory needs positions and velocities of shape ({len(times)}, {dof}), "
                         f"got {q.shape} and {v.shape}")
    if not (np.all(np.isfinite(times)) and np.all(np.isfinite(q)) and np.all(np.isfinite(v))):
        raise RobotError("trajectory contains NaN or infinite values")
    if abs(times[0]) > 1e-9 or np.any(np.diff(times) <= 0):
        raise RobotError("trajectory times must start at 0 s and strictly increase")
    lower, upper = robot.lower_limits_rad, robot.upper_limits_rad
    bad = np.argwhere((q < lower - 1e-6) | (q > upper + 1e-6))
    if len(bad):
        i, j = bad[0]
        raise RobotError(f"waypoint {i} puts {robot.arm_joints[j]} at {q[i, j]:.4f} rad, outside its limits "
                         f"[{lower[j]:.4f}, {upper[j]:.4f}]", reason="the motion would leave the joint limits")
    vmax = robot.max_velocity_rad_s * velocity_margin
    implied = np.abs(np.diff(q, axis=0)) / np.diff(times)[:, None] if len(times) > 1 else np.zeros((0, dof))
    for name, speeds in (("velocity", np.abs(v)), ("waypoint-to-waypoint speed", implied)):
        over = np.argwhere(speeds > vmax)
        if len(over):
            i, j = over[0]
            raise RobotError(f"trajectory {name} {speeds[i, j]:.3f} rad/s on {robot.arm_joints[j]} at waypoint {i} "
                             f"exceeds the limit {robot.max_velocity_rad_s[j]:.4f} rad/s",
                             reason="the motion would be too fast")
    if start_rad is not None:
        gap = np.abs(q[0] - np.asarray(start_rad, dtype=float))
        if np.max(gap) > start_tolerance_rad:
            j = int(np.argmax(gap))
            raise RobotError(f"trajectory starts {gap[j]:.3f} rad away from the current position of "
                             f"{robot.arm_joints[j]} (tolerance {start_tolerance_rad} rad)",
                             reason="the motion does not start where the arm is")


def joint_interpolation(start_rad: np.ndarray, goal_rad: np.ndarray, robot: RobotConfig,
                        *, speed_fraction: float = 0.5, dt_s: float = 0.02) -> JointTrajectory:
    """A straight line in joint space from ``start_rad`` to ``goal_rad`` with a trapezoidal
    speed profile, every joint within ``speed_fraction`` of its velocity and acceleration limits.

    All joints share one time law so the path stays a straight line; for moves between known
    safe poses (the observation pose), not a substitute for planning around obstacles.
    """
    q0 = np.asarray(start_rad, dtype=float)
    q1 = np.asarray(goal_rad, dtype=float)
    delta = q1 - q0
    vmax = robot.max_velocity_rad_s * speed_fraction
    amax = robot.max_acceleration_rad_s2 * speed_fraction
    # The path parameter s goes 0 → 1; its speed and acceleration limits come from the joint
    # that limits most.
    moving = np.abs(delta) > 1e-9
    if not np.any(moving):
        return JointTrajectory(np.array([0.0]), q0[None, :], np.zeros((1, len(q0))))
    s_dot_max = float(np.min(vmax[moving] / np.abs(delta[moving])))
    s_ddot_max = float(np.min(amax[moving] / np.abs(delta[moving])))
    t_acc = s_dot_max / s_ddot_max
    if s_ddot_max * t_acc**2 >= 1.0:  # never reaches cruise speed: a triangle profile
        t_acc = (1.0 / s_ddot_max) ** 0.5
        s_dot_max = s_ddot_max * t_acc
        t_cruise = 0.0
    else:
        t_cruise = (1.0 - s_ddot_max * t_acc**2) / s_dot_max
    total = 2 * t_acc + t_cruise
    n = max(int(np.ceil(total / dt_s)), 1)
    times = np.linspace(0.0, total, n + 1)
    s = np.empty_like(times)
    s_dot = np.empty_like(times)
    for k, t in enumerate(times):
        if t < t_acc:
            s[k], s_dot[k] = 0.5 * s_ddot_max * t**2, s_ddot_max * t
        elif t < t_acc + t_cruise:
            s[k], s_dot[k] = 0.5 * s_ddot_max * t_acc**2 + s_dot_max * (t - t_acc), s_dot_max
        else:
            r = total - t
            s[k], s_dot[k] = 1.0 - 0.5 * s_ddot_max * r**2, s_ddot_max * r
    s = np.clip(s, 0.0, 1.0)
    return JointTrajectory(times, q0 + s[:, None] * delta, s_dot[:, None] * delta)
