"""A real Kinova Gen3 behind the :class:`~manigpt_bt.robot.backend.RobotBackend` protocol.

The arm is driven through Kinova's Python API, ``kortex_api`` (imported only when the backend
is built: Kinova distributes the wheel, it is not on PyPI), over TCP to the arm's controller:

- joint state from ``BaseCyclic.RefreshFeedback`` (degrees, wrapped to [0, 360) by the arm);
- trajectories as angular waypoint lists (``Base.ExecuteWaypointTrajectory``), checked first
  against our limits (:func:`check_trajectory`) and then by the arm (``ValidateWaypointList``);
  a motion ends when the arm notifies ``ACTION_END`` (or ``ACTION_ABORT``);
- ``stop()`` is ``Base.Stop``: the arm decelerates and holds its position;
- the Robotiq 2F-85 through ``Base.SendGripperCommand`` in position mode (0 open, 1 closed);
- the wrist camera from an optional RealSense (``pyrealsense2``), its pose from the URDF's
  camera frame at the measured joint angles.

Nothing here clears faults on its own: a Gen3 in fault is reported by :meth:`health` and
refuses motions until a person has looked at it.
"""

from __future__ import annotations

import collections
import logging
import math
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from manigpt_bt.errors import PerceptionError, RobotError, UsageError
from manigpt_bt.motion.trajectory import JointTrajectory
from manigpt_bt.robot.backend import BackendHealth, CameraFrame, GripperState, MotionHandle, check_trajectory
from manigpt_bt.robot.config import RobotConfig

if TYPE_CHECKING:
    from manigpt_bt.runtime.config import RuntimeConfig

log = logging.getLogger(__name__)

KORTEX_INSTALL_HINT = (
    "the kortex backend needs Kinova's Python API (kortex_api), which is not on PyPI: download the wheel "
    "(kortex_api-2.6.0.post3-py3-none-any.whl) from the releases of github.com/Kinovarobotics/kortex and run "
    "`pip install kortex_api-2.6.0.post3-py3-none-any.whl` (it pins protobuf 3.20)")
REALSENSE_INSTALL_HINT = "the RealSense camera needs pyrealsense2: `pip install pyrealsense2` (Intel's wheel on PyPI)"


@dataclass(frozen=True)
class KortexConfig:
    """How to reach and drive the arm. Times in s unless the name says ms."""

    address: str = "192.168.1.10"  # the Gen3's factory address
    port: int = 10000  # Kortex API over TCP
    username: str = "admin"
    password: str = "admin"
    session_inactivity_timeout_ms: int = 60_000
    connection_inactivity_timeout_ms: int = 2_000
    camera: str = "none"  # "none" or "realsense"
    waypoint_spacing_s: float = 0.1  # trajectories are resampled to at most one waypoint per this
    gripper_timeout_s: float = 5.0
    gripper_poll_s: float = 0.05
    gripper_settled_m: float = 0.0005  # fingers that moved less than this between polls have stopped
    gripper_start_s: float = 0.5  # fingers that have not moved by then are held where they are
    grasp_margin_m: float = 0.004  # stopped this much wider than asked: something is between the pads

    @classmethod
    def from_args(cls, address: str, credentials_file: Path | None, camera: str = "none") -> KortexConfig:
        """Settings from the daemon's flags; ``credentials_file`` holds ``user:password``."""
        username, password = cls.username, cls.password
        if credentials_file is not None:
            try:
                text = Path(credentials_file).read_text(encoding="utf-8").strip()
            except OSError as exc:
                raise UsageError(f"--kortex-credentials {credentials_file}: cannot read it ({exc})") from None
            username, sep, password = text.partition(":")
            if not sep or not username:
                raise UsageError(f"--kortex-credentials {credentials_file}: expected one line 'user:password'")
        if camera not in ("none", "realsense"):
            raise UsageError(f"camera {camera!r}: expected 'none' or 'realsense'")
        return cls(address=address, username=username, password=password, camera=camera)


@dataclass
class KortexApi:
    """The parts of ``kortex_api`` this backend uses (tests hand in a double of the same shape)."""

    TCPTransport: Any
    RouterClient: Any
    SessionManager: Any
    BaseClient: Any
    BaseCyclicClient: Any
    Base_pb2: Any
    Session_pb2: Any


def import_kortex_api() -> KortexApi:
    """Import Kinova's API, or raise :class:`RobotError` saying how to install it."""
    try:
        from kortex_api.autogen.client_stubs.BaseClientRpc import BaseClient
        from kortex_api.autogen.client_stubs.BaseCyclicClientRpc import BaseCyclicClient
        from kortex_api.autogen.messages import Base_pb2, Session_pb2
        from kortex_api.RouterClient import RouterClient
        from kortex_api.SessionManager import SessionManager
        from kortex_api.TCPTransport import TCPTransport
    except ImportError as exc:
        raise RobotError(f"{KORTEX_INSTALL_HINT} ({exc})") from None
    return KortexApi(TCPTransport, RouterClient, SessionManager, BaseClient, BaseCyclicClient, Base_pb2, Session_pb2)


class RealSenseCamera:
    """An Intel RealSense: colour and depth aligned to colour, depth in metres."""

    def __init__(self, width_px: int = 640, height_px: int = 480, fps: int = 30, serial: str | None = None):
        try:
            import pyrealsense2 as rs
        except ImportError as exc:
            raise RobotError(f"{REALSENSE_INSTALL_HINT} ({exc})") from None
        self._rs = rs
        self._pipeline = rs.pipeline()
        config = rs.config()
        if serial:
            config.enable_device(serial)
        config.enable_stream(rs.stream.color, width_px, height_px, rs.format.rgb8, fps)
        config.enable_stream(rs.stream.depth, width_px, height_px, rs.format.z16, fps)
        try:
            profile = self._pipeline.start(config)
        except RuntimeError as exc:
            raise RobotError(f"cannot start the RealSense camera: {exc}") from None
        self._depth_scale_m = profile.get_device().first_depth_sensor().get_depth_scale()
        self._align = rs.align(rs.stream.color)

    def grab(self, timeout_ms: int = 2000) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """``(rgb (H, W, 3) uint8, depth (H, W) float32 m, K 3×3 px, stamp s)``."""
        try:
            frames = self._align.process(self._pipeline.wait_for_frames(timeout_ms))
        except RuntimeError as exc:
            raise PerceptionError(f"the RealSense gave no frame: {exc}", reason="the camera gave no image") from None
        color, depth = frames.get_color_frame(), frames.get_depth_frame()
        if not color or not depth:
            raise PerceptionError("the RealSense frame lacks colour or depth", reason="the camera gave no image")
        intr = color.profile.as_video_stream_profile().intrinsics
        K = np.array([[intr.fx, 0.0, intr.ppx], [0.0, intr.fy, intr.ppy], [0.0, 0.0, 1.0]])
        rgb = np.asanyarray(color.get_data()).copy()
        depth_m = np.asanyarray(depth.get_data()).astype(np.float32) * self._depth_scale_m
        return rgb, depth_m, K, color.get_timestamp() / 1000.0

    def close(self) -> None:
        self._pipeline.stop()


def wrap_near(angle_rad: float, reference_rad: float) -> float:
    """``angle_rad`` plus a multiple of 2π, within π of ``reference_rad``."""
    return reference_rad + (angle_rad - reference_rad + math.pi) % (2 * math.pi) - math.pi


class KortexBackend:
    """A Gen3 through ``kortex_api``; see the module docstring.

    ``api`` defaults to the real ``kortex_api``; ``camera`` to a :class:`RealSenseCamera` when
    ``config.camera == "realsense"``, else none (then :meth:`capture` raises). Connects on
    ``__enter__`` (or :meth:`connect`).
    """

    def __init__(self, robot: RobotConfig, config: KortexConfig | None = None, *, api: KortexApi | None = None,
                 camera: Any = None):
        self.robot = robot
        self.config = config or KortexConfig()
        self._api = api
        self._camera = camera
        self._lock = threading.RLock()  # one RPC at a time: the router is shared by all threads
        self._connected = False
        self._closed = False
        self._link_error: str | None = None
        self._sent: collections.deque[MotionHandle] = collections.deque()  # sent, not started yet
        self._current: MotionHandle | None = None  # the action the arm is running
        self._current_ident: Any = None  # its action handle identifier, as the arm numbers it
        self._grasped = False
        self._arm_model = None
        # Joint angles come from the arm modulo 360°; each is put within π of the home pose, the
        # branch the planner and the URDF limits use (joint_3's home is near π, not near 0).
        self._reference_rad = robot.pose("home") if "home" in robot.named_poses else np.zeros(robot.dof)

    # -- connection -------------------------------------------------------------------------
    def __enter__(self) -> KortexBackend:
        self.connect()
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def connect(self) -> None:
        """Open the TCP session, select high-level servoing and subscribe to action notifications."""
        if self._connected:
            return
        api = self._api = self._api or import_kortex_api()
        cfg = self.config
        self._transport = api.TCPTransport()
        self._router = api.RouterClient(self._transport, self._on_router_error)
        try:
            self._transport.connect(cfg.address, cfg.port)
            info = api.Session_pb2.CreateSessionInfo()
            info.username = cfg.username
            info.password = cfg.password
            info.session_inactivity_timeout = cfg.session_inactivity_timeout_ms
            info.connection_inactivity_timeout = cfg.connection_inactivity_timeout_ms
            self._sessions = api.SessionManager(self._router)
            self._sessions.CreateSession(info)
        except Exception as exc:
            self._transport.disconnect()
            raise RobotError(f"cannot open a Kortex session with the arm at {cfg.address}:{cfg.port}: {exc}",
                             reason="the arm is not reachable") from None
        self._base = api.BaseClient(self._router)
        self._cyclic = api.BaseCyclicClient(self._router)
        try:
            mode = api.Base_pb2.ServoingModeInformation()
            mode.servoing_mode = api.Base_pb2.SINGLE_LEVEL_SERVOING
            self._base.SetServoingMode(mode)
            self._notification = self._base.OnNotificationActionTopic(self._on_action,
                                                                      api.Base_pb2.NotificationOptions())
        except Exception as exc:
            self._disconnect()
            raise RobotError(f"the arm refused the session setup: {exc}") from None
        if self.config.camera == "realsense" and self._camera is None:
            cam = self.robot.camera
            try:
                self._camera = RealSenseCamera(cam.width_px, cam.height_px)
            except RobotError:
                self._disconnect()
                raise
        self._connected = True
        log.info("connected to the Gen3 at %s:%s", cfg.address, cfg.port)

    def close(self) -> None:
        """Stop the arm, unsubscribe and close the session; safe to call twice."""
        if self._closed:
            return
        if not self._connected:
            self._closed = True
            return
        try:
            self.stop()  # leave the arm holding still, not finishing a motion nobody watches
        except RobotError as exc:
            log.warning("could not stop the arm while closing: %s", exc)
        self._closed = True
        with self._lock:
            self._finish_all("the connection to the arm was closed")
            try:
                self._base.Unsubscribe(self._notification)
            except Exception as exc:
                log.warning("unsubscribing from action notifications failed: %s", exc)
            self._disconnect()
        if self._camera is not None and hasattr(self._camera, "close"):
            self._camera.close()
        self._connected = False

    def _disconnect(self) -> None:
        try:
            self._sessions.CloseSession()
        except Exception as exc:
            log.warning("closing the Kortex session failed: %s", exc)
        self._transport.disconnect()

    def _require(self) -> None:
        if self._closed or not self._connected:
            raise RobotError("the Kortex backend is not connected", reason="the arm is not connected")
        if self._link_error:
            raise RobotError(f"the link to the arm failed: {self._link_error}", reason="the arm is not reachable")

    def _call(self, what: str, fn: Any, *args: Any) -> Any:
        """One RPC under the lock; a Kortex exception becomes a :class:`RobotError` naming the call."""
        self._require()
        with self._lock:
            try:
                return fn(*args)
            except Exception as exc:
                raise RobotError(f"{what} failed on the arm: {exc}", reason=f"the arm refused to {what}") from None

    # -- notifications (the API's thread) ---------------------------------------------------
    def _on_router_error(self, exc: Any) -> None:
        self._link_error = str(exc)
        log.error("Kortex router error: %s", exc)
        with self._lock:
            self._finish_all("the connection to the arm was lost")

    def _on_action(self, notification: Any) -> None:
        b = self._api.Base_pb2
        event = notification.action_event
        # Which action the event is about: events of a replaced action can arrive after the
        # new one started, and must not end it.
        ident = getattr(getattr(notification, "handle", None), "identifier", None)
        terminal = {b.ACTION_END, b.ACTION_ABORT, getattr(b, "ACTION_PREEMPTED", b.ACTION_ABORT)}
        with self._lock:
            if event == b.ACTION_START:
                # The oldest action sent and not replaced is the one the arm starts now; an
                # action replaced before it started never gets events of its own.
                while self._sent:
                    handle = self._sent.popleft()
                    if not handle.done():
                        self._current, self._current_ident = handle, ident
                        break
                return
            if event not in terminal:
                return
            if ident is not None and self._current_ident is not None and ident != self._current_ident:
                return
            handle, self._current, self._current_ident = self._current, None, None
        if handle is None:
            return
        if event == b.ACTION_END:
            handle.finish(None)
        else:
            details = getattr(notification, "abort_details", "")
            handle.finish(f"the arm aborted the motion ({details})" if details != "" else "the arm aborted the motion")

    def _finish_all(self, error: str) -> None:
        for handle in [*self._sent, self._current]:
            if handle is not None:
                handle.finish(error)
        self._sent.clear()
        self._current = None

    # -- joints -----------------------------------------------------------------------------
    def joint_positions(self) -> np.ndarray:
        feedback = self._call("read the joint angles", self._cyclic.RefreshFeedback)
        actuators = list(feedback.actuators)[: self.robot.dof]
        if len(actuators) != self.robot.dof:
            raise RobotError(f"the arm reports {len(actuators)} actuators, the settings expect {self.robot.dof}")
        return np.array([wrap_near(math.radians(a.position), ref) for a, ref in zip(actuators, self._reference_rad,
                                                                                     strict=True)])

    def execute(self, trajectory: JointTrajectory) -> MotionHandle:
        check_trajectory(trajectory, self.robot, start_rad=self.joint_positions())
        self._refuse_in_fault()
        waypoints = self._waypoint_list(trajectory)
        report = self._call("check the trajectory", self._base.ValidateWaypointList, waypoints)
        errors = list(report.trajectory_error_report.trajectory_error_elements)
        if errors:
            first = errors[0]
            raise RobotError(f"the arm rejected the trajectory ({len(errors)} problems; first: "
                             f"{getattr(first, 'message', '') or first})", reason="the arm rejected the motion")
        handle = MotionHandle(on_cancel=self._cancel)
        with self._lock:
            # A new motion replaces the one in flight: the arm blends into the new action.
            for old in [*self._sent, self._current]:
                if old is not None:
                    old.finish("preempted")
            self._sent.append(handle)
            try:
                self._call("start the trajectory", self._base.ExecuteWaypointTrajectory, waypoints)
            except RobotError:
                self._sent.remove(handle)
                raise
        return handle

    def _waypoint_list(self, trajectory: JointTrajectory) -> Any:
        """Angular waypoints (degrees in [0, 360)) each with the time since the previous one."""
        b = self._api.Base_pb2
        times = np.asarray(trajectory.times, dtype=float)
        positions = np.asarray(trajectory.positions, dtype=float)
        keep = [0]
        for i in range(1, len(times)):
            if times[i] - times[keep[-1]] >= self.config.waypoint_spacing_s or i == len(times) - 1:
                keep.append(i)
        if len(keep) == 1:
            keep.append(0)  # a one-point trajectory: hold that point
        waypoints = b.WaypointList()
        waypoints.duration = 0.0  # the waypoints' own durations set the timing
        waypoints.use_optimal_blending = False
        for n, (previous, i) in enumerate(zip(keep, keep[1:], strict=False)):
            wp = waypoints.waypoints.add()
            wp.name = f"waypoint_{n}"
            wp.angular_waypoint.angles.extend([math.degrees(q) % 360.0 for q in positions[i]])
            # At least 10 ms: the arm rejects zero-length segments.
            wp.angular_waypoint.duration = float(max(times[i] - times[previous], 0.01))
        return waypoints

    def _cancel(self, handle: MotionHandle) -> None:
        with self._lock:
            current = handle is self._current or handle in self._sent
        if current:
            self._call("stop", self._base.Stop)
        handle.finish("cancelled")

    def stop(self) -> None:
        self._call("stop", self._base.Stop)
        with self._lock:
            self._finish_all("stopped")

    def _refuse_in_fault(self) -> None:
        state = self._arm_state()
        if state == "ARMSTATE_IN_FAULT":
            raise RobotError("the arm is in fault; look at it and clear the fault (Kinova Web App) before moving",
                             reason="the arm is in a fault state")

    def _arm_state(self) -> str:
        b = self._api.Base_pb2
        state = self._call("read the arm state", self._base.GetArmState)
        try:
            return b.ArmState.Name(state.active_state)
        except (ValueError, AttributeError):
            return str(state.active_state)

    # -- gripper ----------------------------------------------------------------------------
    def _width_to_command(self, width_m: float) -> float:
        return float(np.clip(1.0 - width_m / self.robot.gripper.max_width_m, 0.0, 1.0))

    def _measured_width(self) -> float:
        b = self._api.Base_pb2
        request = b.GripperRequest()
        request.mode = b.GRIPPER_POSITION
        measure = self._call("read the gripper", self._base.GetMeasuredGripperMovement, request)
        fingers = list(measure.finger)
        if not fingers:
            raise RobotError("the arm reports no gripper finger; is the Robotiq 2F-85 connected?")
        return (1.0 - float(fingers[0].value)) * self.robot.gripper.max_width_m

    def _move_gripper(self, width_m: float) -> GripperState:
        g = self.robot.gripper
        if not g.stroke_m[0] <= width_m <= g.stroke_m[1]:
            raise RobotError(f"gripper width {width_m:.4f} m is outside the stroke [{g.stroke_m[0]}, {g.stroke_m[1]}] m")
        b = self._api.Base_pb2
        command = b.GripperCommand()
        command.mode = b.GRIPPER_POSITION
        finger = command.gripper.finger.add()
        finger.finger_identifier = 1
        finger.value = self._width_to_command(width_m)
        before = self._measured_width()
        self._call("move the gripper", self._base.SendGripperCommand, command)
        closing = width_m < before
        started = time.monotonic()
        deadline = started + self.config.gripper_timeout_s
        last = before
        moved = False
        while True:
            time.sleep(self.config.gripper_poll_s)
            width = self._measured_width()
            if abs(width - width_m) <= self.config.gripper_settled_m:
                break
            step = abs(width - last)
            moved = moved or step > self.config.gripper_settled_m
            if moved and step <= self.config.gripper_settled_m:
                break  # stopped short of the target: on an object, or at the end of the stroke
            if not moved and time.monotonic() - started > self.config.gripper_start_s:
                break  # never moved: already closed on an object (or already there)
            if time.monotonic() > deadline:
                raise RobotError(f"the gripper did not settle within {self.config.gripper_timeout_s} s")
            last = width
        self._grasped = closing and width > width_m + self.config.grasp_margin_m
        return GripperState(width_m=width, grasped=self._grasped)

    def open_gripper(self, width_m: float | None = None) -> GripperState:
        return self._move_gripper(self.robot.gripper.max_width_m if width_m is None else width_m)

    def close_gripper(self, width_m: float = 0.0) -> GripperState:
        return self._move_gripper(width_m)

    def gripper_state(self) -> GripperState:
        return GripperState(width_m=self._measured_width(), grasped=self._grasped)

    # -- camera -----------------------------------------------------------------------------
    def capture(self) -> CameraFrame:
        if self._camera is None:
            raise PerceptionError("the kortex backend has no camera configured (start with --camera realsense)",
                                  reason="the robot has no camera")
        q = self.joint_positions()
        rgb, depth, K, stamp = self._camera.grab()
        return CameraFrame(rgb=rgb, depth=depth, K=K, base_T_camera=self._base_T_camera(q), stamp_s=stamp)

    def _base_T_camera(self, q: np.ndarray) -> np.ndarray:
        if self._arm_model is None:
            from manigpt_bt.motion.kinematics import ArmModel

            self._arm_model = ArmModel.from_robot_config(self.robot)
        return np.asarray(self._arm_model.forward_kinematics(q, frame=self.robot.camera.frame).homogeneous)

    # -- health -----------------------------------------------------------------------------
    def health(self) -> BackendHealth:
        details: dict[str, Any] = {"backend": "kortex", "address": f"{self.config.address}:{self.config.port}",
                                   "camera": self.config.camera if self._camera is not None else "none"}
        try:
            state = self._arm_state()
        except RobotError as exc:
            return BackendHealth(ok=False, message=str(exc), details=details)
        details["arm_state"] = state
        with self._lock:
            details["moving"] = self._current is not None or bool(self._sent)
        if state == "ARMSTATE_IN_FAULT":
            return BackendHealth(ok=False, message="the arm is in fault", details=details)
        return BackendHealth(ok=True, details=details)


# -- the runtime factory's entry points (manigpt_bt.runtime.factory, backend "kortex") ----------
# This module is imported only when the kortex backend is asked for; kortex_api itself only on
# connect(). The check says what is missing before the model loads or the arm is contacted.
def check_backend_config(config: RuntimeConfig) -> None:
    """kortex_api (and pyrealsense2 for the RealSense) installed, the credentials readable."""
    import importlib.util

    if importlib.util.find_spec("kortex_api") is None:
        raise UsageError(f"--backend kortex: kortex_api is not installed; {KORTEX_INSTALL_HINT}")
    settings = config.kortex
    if settings.camera == "realsense" and importlib.util.find_spec("pyrealsense2") is None:
        raise UsageError(f"--camera realsense: pyrealsense2 is not installed; {REALSENSE_INSTALL_HINT}")
    KortexConfig.from_args(settings.address, settings.credentials_file, settings.camera)


def backend_from_config(config: RuntimeConfig, robot: RobotConfig) -> KortexBackend:
    """The arm at ``config.kortex.address`` (connects when entered)."""
    settings = config.kortex
    return KortexBackend(robot, KortexConfig.from_args(settings.address, settings.credentials_file, settings.camera))
