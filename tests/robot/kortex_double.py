"""A test double of the parts of Kinova's ``kortex_api`` that KortexBackend uses.

:class:`FakeKortexApiDouble` has the same shape as :class:`manigpt_bt.robot.kortex_backend.KortexApi`
(transport, router, session manager, Base and BaseCyclic clients, the protobuf modules) and
behind it a small simulated controller, :class:`FakeGen3Double`: joint angles in degrees wrapped
to [0, 360) as the real arm reports them, waypoint trajectories played in a thread with
START/END/ABORT notifications, ``Stop``, a fault state, and a gripper that closes at a fixed
speed and stalls on an object of a given width. Nothing here is used outside tests.
"""

from __future__ import annotations

import itertools
import threading
import time
from types import SimpleNamespace

import numpy as np


class _Repeated(list):
    """A protobuf repeated field: ``add()`` appends a new element."""

    def __init__(self, factory=None):
        super().__init__()
        self._factory = factory

    def add(self):
        item = self._factory()
        self.append(item)
        return item


class _Msg(SimpleNamespace):
    """A protobuf message: attributes set freely."""


class FakeBasePb2Double:
    """The enums and messages of ``Base_pb2`` that the backend builds or reads."""

    SINGLE_LEVEL_SERVOING = 2
    ACTION_END = 1
    ACTION_START = 2
    ACTION_PAUSE = 3
    ACTION_ABORT = 4
    ACTION_PREEMPTED = 7
    GRIPPER_POSITION = 3
    ARMSTATE_SERVOING_READY = 3
    ARMSTATE_IN_FAULT = 5

    class ArmState:
        _names = {3: "ARMSTATE_SERVOING_READY", 5: "ARMSTATE_IN_FAULT"}

        @classmethod
        def Name(cls, value):  # noqa: N802 - protobuf's naming
            return cls._names[value]

    @staticmethod
    def ServoingModeInformation():  # noqa: N802
        return _Msg(servoing_mode=0)

    @staticmethod
    def NotificationOptions():  # noqa: N802
        return _Msg()

    @staticmethod
    def WaypointList():  # noqa: N802
        def waypoint():
            return _Msg(name="", angular_waypoint=_Msg(angles=[], duration=0.0))

        return _Msg(duration=0.0, use_optimal_blending=True, waypoints=_Repeated(waypoint))

    @staticmethod
    def GripperCommand():  # noqa: N802
        return _Msg(mode=0, gripper=_Msg(finger=_Repeated(lambda: _Msg(finger_identifier=0, value=0.0))))

    @staticmethod
    def GripperRequest():  # noqa: N802
        return _Msg(mode=0)


class FakeSessionPb2Double:
    @staticmethod
    def CreateSessionInfo():  # noqa: N802
        return _Msg(username="", password="", session_inactivity_timeout=0, connection_inactivity_timeout=0)


class FakeGen3Double:
    """The simulated controller. Speeds in deg/s; gripper position 0 (open) .. 1 (closed)."""

    def __init__(self, start_rad, max_width_m: float = 0.085, username="admin", password="admin"):
        self.angles_deg = np.degrees(np.asarray(start_rad, dtype=float)) % 360.0
        self.gripper = 0.0
        self.gripper_speed_per_s = 2.0  # the full stroke in half a second
        self.object_width_m: float | None = None  # an object between the pads stalls the fingers there
        self.max_width_m = max_width_m
        self.fault = False
        self.reject_next_trajectory = False
        self.reachable = True
        self.credentials = (username, password)
        self.listeners: dict[int, object] = {}
        self.executed: list = []  # every WaypointList started
        self.stops = 0
        self.sessions_open = 0
        self._lock = threading.Lock()
        self._motion_stop: threading.Event | None = None
        self._ids = itertools.count(1)

    # -- arm ----------------------------------------------------------------------------------
    def notify(self, event: int, ident: int, abort_details: str = "") -> None:
        note = _Msg(action_event=event, handle=_Msg(identifier=ident), abort_details=abort_details)
        for callback in list(self.listeners.values()):
            callback(note)

    def execute(self, waypoints) -> None:
        self.executed.append(waypoints)
        with self._lock:
            if self._motion_stop is not None:
                self._motion_stop.set()  # a new action replaces the running one
            stop = self._motion_stop = threading.Event()
        ident = next(self._ids)
        threading.Thread(target=self._play, args=(waypoints, stop, ident), daemon=True).start()

    def _play(self, waypoints, stop: threading.Event, ident: int) -> None:
        self.notify(FakeBasePb2Double.ACTION_START, ident)
        for wp in waypoints.waypoints:
            with self._lock:
                start = self.angles_deg.copy()
            goal = np.asarray(wp.angular_waypoint.angles, dtype=float)
            delta = (goal - start + 180.0) % 360.0 - 180.0  # the short way round, as the arm moves
            duration = wp.angular_waypoint.duration
            began = time.monotonic()
            while True:
                a = min(1.0, (time.monotonic() - began) / duration)
                with self._lock:
                    self.angles_deg = (start + a * delta) % 360.0
                if a >= 1.0:
                    break
                if stop.wait(0.005):
                    self.notify(FakeBasePb2Double.ACTION_ABORT, ident, "stopped")
                    return
        self.notify(FakeBasePb2Double.ACTION_END, ident)

    def stop_motion(self) -> None:
        self.stops += 1
        with self._lock:
            if self._motion_stop is not None:
                self._motion_stop.set()

    # -- gripper ------------------------------------------------------------------------------
    def command_gripper(self, target: float) -> None:
        def run():
            stall = None
            if self.object_width_m is not None:
                stall = 1.0 - self.object_width_m / self.max_width_m
            while True:
                with self._lock:
                    step = self.gripper_speed_per_s * 0.01
                    goal = target if stall is None or target < self.gripper else min(target, stall)
                    if abs(self.gripper - goal) <= step:
                        self.gripper = goal
                        return
                    self.gripper += step if goal > self.gripper else -step
                time.sleep(0.01)

        threading.Thread(target=run, daemon=True).start()


class FakeKortexApiDouble:
    """Has the attributes of ``KortexApi``; every client talks to ``self.arm``."""

    Base_pb2 = FakeBasePb2Double
    Session_pb2 = FakeSessionPb2Double

    def __init__(self, arm: FakeGen3Double):
        self.arm = arm
        api = self

        class TCPTransport:
            def __init__(self):
                self.connected = False

            def connect(self, address, port):
                if not api.arm.reachable:
                    raise OSError(f"no route to {address}:{port}")
                self.connected = True

            def disconnect(self):
                self.connected = False

        class RouterClient:
            def __init__(self, transport, error_callback):
                self.transport = transport
                api.router_error_callback = error_callback

        class SessionManager:
            def __init__(self, router):
                self.router = router

            def CreateSession(self, info):  # noqa: N802
                if (info.username, info.password) != api.arm.credentials:
                    raise RuntimeError("SESSION_NOT_AUTHORIZED")
                api.arm.sessions_open += 1

            def CloseSession(self):  # noqa: N802
                api.arm.sessions_open -= 1

        class BaseClient:
            def __init__(self, router):
                self.router = router

            def SetServoingMode(self, mode):  # noqa: N802
                api.servoing_mode = mode.servoing_mode

            def OnNotificationActionTopic(self, callback, options):  # noqa: N802
                handle = len(api.arm.listeners) + 1
                api.arm.listeners[handle] = callback
                return handle

            def Unsubscribe(self, handle):  # noqa: N802
                api.arm.listeners.pop(handle, None)

            def GetArmState(self):  # noqa: N802
                b = FakeBasePb2Double
                return _Msg(active_state=b.ARMSTATE_IN_FAULT if api.arm.fault else b.ARMSTATE_SERVOING_READY)

            def ValidateWaypointList(self, waypoints):  # noqa: N802
                errors = []
                if api.arm.reject_next_trajectory:
                    api.arm.reject_next_trajectory = False
                    errors.append(_Msg(message="joint 4 would collide with the base"))
                for wp in waypoints.waypoints:
                    if any(not 0.0 <= a < 360.0 for a in wp.angular_waypoint.angles):
                        errors.append(_Msg(message="angle outside [0, 360)"))
                return _Msg(trajectory_error_report=_Msg(trajectory_error_elements=errors))

            def ExecuteWaypointTrajectory(self, waypoints):  # noqa: N802
                if api.arm.fault:
                    raise RuntimeError("ERROR_DEVICE: arm in fault")
                api.arm.execute(waypoints)

            def Stop(self):  # noqa: N802
                api.arm.stop_motion()

            def SendGripperCommand(self, command):  # noqa: N802
                api.arm.command_gripper(command.gripper.finger[0].value)

            def GetMeasuredGripperMovement(self, request):  # noqa: N802
                with api.arm._lock:
                    return _Msg(finger=[_Msg(finger_identifier=1, value=api.arm.gripper)])

        class BaseCyclicClient:
            def __init__(self, router):
                self.router = router

            def RefreshFeedback(self):  # noqa: N802
                with api.arm._lock:
                    angles = api.arm.angles_deg.copy()
                return _Msg(actuators=[_Msg(position=float(a)) for a in angles])

        self.TCPTransport = TCPTransport
        self.RouterClient = RouterClient
        self.SessionManager = SessionManager
        self.BaseClient = BaseClient
        self.BaseCyclicClient = BaseCyclicClient


class FakeCameraDouble:
    """Stands in for the RealSense: a grey image, a flat table 0.6 m away, the configured size."""

    def __init__(self, width_px: int = 640, height_px: int = 480):
        self.width_px, self.height_px = width_px, height_px
        self.closed = False

    def grab(self):
        rgb = np.full((self.height_px, self.width_px, 3), 128, dtype=np.uint8)
        depth = np.full((self.height_px, self.width_px), 0.6, dtype=np.float32)
        K = np.array([[500.0, 0.0, self.width_px / 2], [0.0, 500.0, self.height_px / 2], [0.0, 0.0, 1.0]])
        return rgb, depth, K, time.time()

    def close(self):
        self.closed = True
