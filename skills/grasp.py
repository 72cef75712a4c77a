"""Grasp skills: find the target, choose a grasp, move, close, lift, hand over, go home.

``grasp.yaml`` (manigpt_bt/assets/trees/) runs them in order. Each step that moves the arm is a
:class:`~manigpt_bt.tree.skill.SlowSkill`: planning and the motion run in a worker, the tick
polls, and a halted tree stops the arm (``backend.stop()``). Every failure says, in words a
person understands, what went wrong ("the cup is too wide for my gripper", "the apple slipped
out of my gripper"); the reply generator tells the person.

Blackboard (``/grasp/*`` are this pipeline's own keys):

- ``/decision/target`` (str, read) and ``/scene/objects`` (list[Detection], read);
- ``/grasp/detection`` (Detection): the target as perceived, written by ``locate_target``;
- ``/grasp/plan`` (:class:`GraspPlan`): poses and width, written by ``choose_grasp``;
- ``/grasp/gripper`` (GripperState): the gripper after ``close_gripper``.

Services: ``backend`` (RobotBackend), ``motion`` (:class:`~manigpt_bt.motion.facade.Motion`;
built from ``robot`` and ``backend`` when the run has none), ``robot`` (RobotConfig),
``detector`` (optional: re-checks the target before the approach), ``settings``
(``handover_wait_s``).
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin
from py_trees.common import Status

from manigpt_bt.errors import GraspError, IKError, MotionError, PlanningError, RobotError, TreeError
from manigpt_bt.motion.facade import TABLE
from manigpt_bt.motion.pose import Pose, side_pose, top_down_pose
from manigpt_bt.motion.trajectory import JointTrajectory
from manigpt_bt.tree.registry import Param, register
from manigpt_bt.tree.skill import Skill, SlowSkill

#: How often a worker checks for cancellation while the arm moves (s).
POLL_S = 0.02
#: Carrying: fractions of the joint speed and acceleration limits (a friction grasp holds better
#: through small accelerations), and both for thin objects held by a narrow band of the pads.
CARRY_VELOCITY_SCALE = 1.0
CARRY_ACCELERATION_SCALE = 1.0
CARRY_DELICATE_ACCELERATION_SCALE = 0.3

_TARGET = {"target": "/decision/target"}
_DETECTION = {"detection": "/grasp/detection"}
_PLAN = {"plan": "/grasp/plan"}


@dataclass(frozen=True)
class GraspPlan:
    """Where the hand goes for one object (poses of the tool frame in the base frame) and how wide it is (m)."""

    label: str
    kind: str  # "top" or "side"
    base_T_pregrasp: Pose
    base_T_grasp: Pose
    width_m: float  # the object's size across the fingers
    opening_m: float  # how far the gripper opens for the approach: the width plus a margin, at most the stroke
    base_T_object: Pose
    object_size_m: tuple[float, float, float]  # along the object's own axes, for the held-object collision box
    allowed: tuple[str, ...] = ()  # obstacles the hand may touch at the grasp (the target; the table under thin ones)
    contact_height_m: float = 0.0  # how much of the pads' length touches the object


def _label_matches(a: str, b: str) -> bool:
    return a.strip().lower() == b.strip().lower()


def _footprint(detection: Any) -> tuple[float, float, float, float]:
    """(long m, short m, height m, yaw of the long side rad) of a detection's footprint."""
    oriented = np.asarray(getattr(detection, "oriented_extent", np.zeros(3)), dtype=float)
    if np.all(oriented > 0):
        return float(oriented[0]), float(oriented[1]), float(oriented[2]), float(detection.yaw_rad)
    ex = np.asarray(detection.extent, dtype=float)
    if ex[0] >= ex[1]:
        return float(ex[0]), float(ex[1]), float(ex[2]), 0.0
    return float(ex[1]), float(ex[0]), float(ex[2]), math.pi / 2


def _object_pose(detection: Any) -> Pose:
    _, _, _, yaw = _footprint(detection)
    c, s = math.cos(yaw), math.sin(yaw)
    return Pose(np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]), np.asarray(detection.position, dtype=float))


class _GraspSkill(SlowSkill):
    """Shared set-up: the backend, the robot settings and the motion facade."""

    def setup(self, **kwargs: Any) -> None:
        self.backend = self.service("backend")
        self.robot = self.robot_settings()
        if self.services.motion is None:
            from manigpt_bt.motion.facade import Motion

            self.services.motion = Motion(self.robot, self.backend)
        self.motion = self.services.motion
        self._handle: Any = None

    def _execute(self, trajectory: JointTrajectory, cancel: threading.Event, what: str) -> None:
        """Run ``trajectory`` to the end, or stop the arm when cancelled; raise RobotError with ``what`` on failure."""
        handle = self.backend.execute(trajectory)
        self._handle = handle
        deadline = time.monotonic() + trajectory.duration_s * 20 + 30.0  # simulators may run slower than real time
        while not handle.wait(POLL_S):
            if cancel.is_set():
                handle.cancel()
                raise RobotError(f"{what} was cancelled", reason=f"I stopped while {what}")
            if time.monotonic() > deadline:
                handle.cancel()
                raise RobotError(f"{what} did not finish in time", reason=f"I could not finish {what}")
        if handle.error is not None:
            raise RobotError(f"{what} failed: {handle.error}", reason=f"something stopped my arm while {what}")

    def cancel(self) -> None:
        handle = self._handle
        if handle is not None and not handle.done():
            handle.cancel()
        try:
            self.backend.stop()
        except RobotError:
            pass  # the backend is already closed: nothing moves


def _plan_reason(exc: Exception, label: str, where: str) -> str:
    hit = getattr(exc, "hit", None)
    if isinstance(exc, IKError) and hit and hit != "itself":
        return f"I cannot get my hand around the {label} without hitting {hit}"
    if isinstance(exc, IKError):
        return f"I cannot reach the {label} {where}"
    if isinstance(exc, PlanningError):
        return f"I found no safe path to the {label}"
    return getattr(exc, "reason", str(exc))


@register("locate_target", doc="Find the detection of /decision/target among /scene/objects (FAILURE: not seen).",
          reads=_TARGET | {"objects": "/scene/objects"}, writes=_DETECTION)
class LocateTarget(Skill):
    """``/decision/target`` → ``/grasp/detection``, or FAILURE "I don't see the X"."""

    def update(self) -> Status:
        target = self.read("target")
        if not target:
            return self.fail("I was not told what to pick up")
        objects = self.read("objects") or []
        found = [d for d in objects if _label_matches(getattr(d, "label", ""), str(target))]
        if not found:
            seen = ", ".join(d.label for d in objects) or "nothing"
            return self.fail(f"I don't see the {target} (I see {seen})")
        best = max(found, key=lambda d: float(getattr(d, "score", 0.0)))
        self.write("detection", best)
        self.feedback_message = f"{best.label} at {np.round(best.position, 3).tolist()} m"
        return Status.SUCCESS


@register("choose_grasp", doc="Choose a top-down or side grasp for /grasp/detection; FAILURE when too wide.",
          params=[Param("strategy", str, default="auto", choices=("auto", "top", "side"),
                        doc="auto: top-down, side when the top is out of reach"),
                  Param("pregrasp_distance_m", float, default=0.10, min=0.02, max=0.3, unit="m",
                        doc="how far before the grasp the approach starts, along the tool axis"),
                  Param("grasp_depth_m", float, default=0.03, min=0.0, max=0.1, unit="m",
                        doc="how far below the object's top the tool frame goes (top grasps)"),
                  Param("table_clearance_m", float, default=0.003, min=0.0, max=0.05, unit="m",
                        doc="smallest gap between the fingertips and the table"),
                  Param("finger_clearance_m", float, default=0.0025, min=0.0, max=0.03, unit="m",
                        doc="free space wanted on each side of the object when the gripper is open"),
                  Param("preshape_margin_m", float, default=0.015, min=0.0, max=0.05, unit="m",
                        doc="the gripper opens to the object's width plus this on each side, not wider")],
          reads=_DETECTION | {"objects": "/scene/objects"}, writes=_PLAN)
class ChooseGrasp(_GraspSkill):
    """``/grasp/detection`` → ``/grasp/plan``: pose, pre-grasp and width; checks the width against the gripper."""

    def begin(self) -> Callable[[threading.Event], Any]:
        detection = self.read("detection")
        if detection is None:
            raise GraspError("no target detection on the blackboard", reason="I don't know where the object is")
        long_m, short_m, height_m, yaw = _footprint(detection)
        label = detection.label
        max_width = float(self.robot.gripper.max_width_m)
        clearance = self.params.get("finger_clearance_m", 0.0025)
        if short_m + 2 * clearance > max_width:
            raise GraspError(f"{label} is {short_m * 1000:.0f} mm across its narrow side; the gripper opens "
                             f"{max_width * 1000:.0f} mm and needs {clearance * 1000:.0f} mm either side",
                             reason=f"the {label} is too wide for my gripper")
        strategy = self.params.get("strategy", "auto")
        candidates = [self._top(detection, long_m, short_m, height_m, yaw)]
        if long_m - short_m < 0.01:
            # Round (or square) footprint: every closing direction fits, so try more of them
            # when a neighbour blocks the first.
            candidates += [self._top(detection, long_m, short_m, height_m, yaw + math.radians(a))
                           for a in (30, 60, 90, 120, 150)]
        side = self._side(detection, long_m, short_m, height_m, yaw, max_width - 2 * clearance)
        if strategy == "side":
            candidates = [side] if side else []
        elif strategy == "auto" and side is not None:
            candidates.append(side)
        if not candidates:
            raise GraspError(f"no side grasp fits the {label}", reason=f"the {label} is too wide for my gripper")

        objects = self.read("objects")

        def work(cancel: threading.Event) -> GraspPlan:
            # Feasibility only (IK at both ends, collision-free): the motion skills plan for real.
            last: Exception | None = None
            # A new grasp starts with an empty hand: forget what an earlier, failed one left attached.
            self.motion.detach_all()
            self.motion.sync_world(objects)
            for plan in candidates:
                self.motion.set_finger_opening(plan.opening_m)
                try:
                    with self.motion.allowing(plan.allowed), self.motion.close_to_objects():
                        q_grasp = self.motion.solve_ik(plan.base_T_grasp).q
                    self.motion.solve_ik(plan.base_T_pregrasp, q_grasp)
                    return plan
                except MotionError as exc:
                    last = exc
            raise GraspError(f"no grasp of the {label} is reachable: {last}",
                             reason=_plan_reason(last, label, "from where I stand") if last else "no grasp")

        return work

    def finish(self, result: GraspPlan) -> Status:
        self.write("plan", result)
        self.feedback_message = f"{result.kind} grasp, {result.width_m * 1000:.0f} mm"
        return Status.SUCCESS

    def _top(self, det: Any, long_m: float, short_m: float, height_m: float, yaw: float) -> GraspPlan:
        center = np.asarray(det.position, dtype=float)
        top_z = center[2] + height_m / 2.0
        fingertips = self.motion.fingertip_depth_m()
        lowest = fingertips + self.params.get("table_clearance_m", 0.003)
        z = max(top_z - self.params.get("grasp_depth_m", 0.03), lowest)
        # Pointing down, the fingertips are the lowest part of the hand: when they end within the
        # table's padding (thin objects), touching that padding is allowed, nothing else is.
        near_table = z - fingertips < self.motion.options.table_padding_m + 0.005
        allowed = (det.label, TABLE) if near_table else (det.label,)
        contact = min(top_z, z + self.motion.pad_length_m() - fingertips) - max(center[2] - height_m / 2.0,
                                                                                  z - fingertips)
        # Close across the short side: the closing axis is perpendicular to the long side.
        closing = yaw + math.pi / 2
        # A parallel gripper is symmetric: of the two closing directions, take the one that
        # keeps the wrist camera facing away from the robot (less wrist rotation from home).
        if math.cos(closing - math.atan2(center[1], center[0]) - math.pi / 2) < 0:
            closing += math.pi
        base_T_grasp = top_down_pose([center[0], center[1], z], closing)
        base_T_pregrasp = top_down_pose([center[0], center[1], z + self.params.get("pregrasp_distance_m", 0.10)],
                                        closing)
        return GraspPlan(det.label, "top", base_T_pregrasp, base_T_grasp, short_m, self._opening(short_m),
                         _object_pose(det), (long_m, short_m, height_m), allowed, contact)

    def _opening(self, width_m: float) -> float:
        return min(float(self.robot.gripper.max_width_m), width_m + 2 * self.params.get("preshape_margin_m", 0.015))

    def _side(self, det: Any, long_m: float, short_m: float, height_m: float, yaw: float,
              max_across_m: float) -> GraspPlan | None:
        center = np.asarray(det.position, dtype=float)
        approach = math.atan2(center[1], center[0])  # from the robot outwards
        # Width across the fingers: the footprint's extent perpendicular to the approach.
        rel = approach - yaw
        across = abs(long_m * math.sin(rel)) + abs(short_m * math.cos(rel))
        if across > max_across_m:
            return None
        z = max(center[2], 0.04)  # the gripper body is about 3 cm either side of the tool axis
        base_T_grasp = side_pose([center[0], center[1], z], approach)
        offset = base_T_grasp.rotation[:, 2] * self.params.get("pregrasp_distance_m", 0.10)
        base_T_pregrasp = side_pose(np.array([center[0], center[1], z]) - offset, approach)
        return GraspPlan(det.label, "side", base_T_pregrasp, base_T_grasp, across, self._opening(across),
                         _object_pose(det), (long_m, short_m, height_m), (det.label,),
                         self.motion.finger_width_m())


@register("move_to_pregrasp", doc="Open the gripper and move, around the obstacles, to the pre-grasp pose.",
          params=[Param("world", str, default="detections", choices=("detections", "simulator"),
                        doc="obstacles from /scene/objects or the simulator's ground truth")],
          reads=_PLAN | {"objects": "/scene/objects"})
class MoveToPregrasp(_GraspSkill):
    """Obstacles from what the camera saw; IK for the pre-grasp pose, RRTConnect, time parameterisation, execute."""

    def begin(self) -> Callable[[threading.Event], Any]:
        plan: GraspPlan | None = self.read("plan")
        if plan is None:
            raise GraspError("no grasp plan on the blackboard", reason="I have no grasp for it")
        objects = self.read("objects") if self.params.get("world", "detections") == "detections" else None

        def work(cancel: threading.Event) -> None:
            self.motion.detach_all()
            self.motion.sync_world(objects)
            # Pre-shape before moving: the fingers then fit between the target's neighbours,
            # and the collision world checks them at that opening.
            self.backend.open_gripper(plan.opening_m)
            self.motion.set_finger_opening(plan.opening_m)
            try:
                trajectory = self.motion.plan_to_pose(plan.base_T_pregrasp)
            except MotionError as exc:
                raise GraspError(str(exc), reason=_plan_reason(exc, plan.label, "from above")) from None
            self._execute(trajectory, cancel, f"moving to the {plan.label}")

        return work


@register("approach", doc="Check the target is still there, then move the hand straight onto it.",
          params=[Param("recheck", bool, default=True, doc="look again with the wrist camera before the approach"),
                  Param("moved_tolerance_m", float, default=0.03, min=0.0, max=0.2, unit="m",
                        doc="the target counts as moved beyond this distance")],
          reads=_PLAN)
class Approach(_GraspSkill):
    """A straight tool line from the pre-grasp to the grasp pose, contact with the target allowed."""

    def begin(self) -> Callable[[threading.Event], Any]:
        plan: GraspPlan | None = self.read("plan")
        if plan is None:
            raise GraspError("no grasp plan on the blackboard", reason="I have no grasp for it")
        detector = getattr(self.services, "detector", None)
        recheck = self.params.get("recheck", True) and detector is not None
        tolerance = self.params.get("moved_tolerance_m", 0.03)

        def work(cancel: threading.Event) -> None:
            if recheck:
                self._recheck(detector, plan, tolerance)
            try:
                with self.motion.allowing(plan.allowed), self.motion.close_to_objects():
                    trajectory = self.motion.plan_line(plan.base_T_grasp)
            except MotionError as exc:
                raise GraspError(str(exc), reason=_plan_reason(exc, plan.label, "with a straight move")) from None
            self._execute(trajectory, cancel, f"reaching for the {plan.label}")

        return work

    def _recheck(self, detector: Any, plan: GraspPlan, tolerance: float) -> None:
        detections = detector.detect(self.backend.capture())
        seen = [d for d in detections if _label_matches(d.label, plan.label)]
        if not seen:
            raise GraspError(f"the {plan.label} is no longer in view from the pre-grasp pose",
                             reason=f"the {plan.label} is gone")
        # Compare horizontal positions: from close up the camera sees the top, not the whole height,
        # and of a long object perhaps only a part, whose centre may lie up to half the extra
        # length away from the whole object's centre.
        shift = min(float(np.linalg.norm(np.asarray(d.position)[:2] - plan.base_T_object.translation[:2]))
                    for d in seen)
        long_m, short_m = plan.object_size_m[0], plan.object_size_m[1]
        if shift > tolerance + 0.5 * (long_m - short_m):
            raise GraspError(f"the {plan.label} moved {shift * 100:.0f} cm since I looked",
                             reason=f"the {plan.label} moved")


@register("close_gripper", doc="Close the gripper on the target; FAILURE when it closes on nothing.",
          params=[Param("empty_width_m", float, default=0.004, min=0.0, max=0.05, unit="m",
                        doc="a gripper closed below this width holds nothing")],
          reads=_PLAN, writes={"gripper": "/grasp/gripper"})
class CloseGripper(_GraspSkill):
    """Close; a grasp carries the object in the collision world from now on."""

    def begin(self) -> Callable[[threading.Event], Any]:
        plan: GraspPlan | None = self.read("plan")
        if plan is None:
            raise GraspError("no grasp plan on the blackboard", reason="I have no grasp for it")
        empty = self.params.get("empty_width_m", 0.004)

        def work(cancel: threading.Event) -> Any:
            state = self.backend.close_gripper(0.0)
            if not state.grasped:
                if state.width_m < empty:
                    raise GraspError(f"the gripper closed to {state.width_m * 1000:.1f} mm on nothing",
                                     reason=f"the {plan.label} was gone when I closed my gripper")
                raise GraspError(f"the gripper stopped at {state.width_m * 1000:.1f} mm without a two-finger contact",
                                 reason=f"I could not get a grip on the {plan.label}")
            self.backend.stop()  # hold the arm where it is while the fingers squeeze
            self.motion.attach(plan.label, plan.base_T_object, plan.object_size_m)
            return state

        return work

    def finish(self, result: Any) -> Status:
        self.write("gripper", result)
        self.feedback_message = f"holding at {result.width_m * 1000:.0f} mm"
        return Status.SUCCESS


@register("verify_grasp", doc="Check the gripper still holds the target (width and contact); FAILURE: slipped.",
          params=[Param("width_tolerance_m", float, default=0.015, min=0.0, max=0.05, unit="m",
                        doc="how far the finger opening may differ from the object's width")],
          reads=_PLAN)
class VerifyGrasp(Skill):
    """Fast check on the tick: the gripper's contact flag, what it holds, and its opening against the plan."""

    def setup(self, **kwargs: Any) -> None:
        if self.services is None:
            raise TreeError(f"behaviour {self.name!r} needs the runtime's services (none were given to the tree)")
        self.backend = self.services.require("backend", repr(self.name))

    def update(self) -> Status:
        plan: GraspPlan | None = self.read("plan")
        if plan is None:
            return self.fail("I have no grasp to check")
        state = self.backend.gripper_state()
        if not state.grasped:
            return self.fail(f"the {plan.label} slipped out of my gripper")
        if state.holding is not None and not _label_matches(state.holding, plan.label):
            return self.fail(f"I picked up the {state.holding} instead of the {plan.label}")
        tolerance = self.params.get("width_tolerance_m", 0.015)
        if state.width_m > plan.width_m + tolerance:
            return self.fail(f"the {plan.label} slipped out of my gripper")
        self.feedback_message = f"holding the {plan.label} ({state.width_m * 1000:.0f} mm)"
        return Status.SUCCESS


@register("lift", doc="Lift the held object straight up.",
          params=[Param("height_m", float, default=0.12, min=0.02, max=0.4, unit="m", doc="how far up"),
                  Param("speed_m_s", float, default=0.2, min=0.01, max=0.5, unit="m/s",
                        doc="tool speed along the line (the approach keeps the motion options' 0.1 m/s)"),
                  Param("velocity_scale", float, default=0.5, min=0.05, max=1.0,
                        doc="fraction of the joint speed and acceleration limits along the line")],
          reads=_PLAN)
class Lift(_GraspSkill):
    """A straight vertical tool line; the table under the object is allowed as the object leaves it."""

    def begin(self) -> Callable[[threading.Event], Any]:
        plan: GraspPlan | None = self.read("plan")
        if plan is None:
            raise GraspError("no grasp plan on the blackboard", reason="I have no grasp for it")
        height = self.params.get("height_m", 0.12)
        speed = self.params.get("speed_m_s", 0.2)
        scale = self.params.get("velocity_scale", 0.5)

        def work(cancel: threading.Event) -> None:
            q = self.motion.current_q()
            base_T_tool = self.motion.forward_kinematics(q)
            base_T_lifted = pin.SE3(base_T_tool.rotation, base_T_tool.translation + np.array([0.0, 0.0, height]))
            # Straight up moves away from whatever the held object already touches (the table, a
            # neighbour within the padding): those contacts are allowed, new ones are not.
            allowed = [TABLE, *self.motion.touching(q)]
            try:
                with self.motion.allowing(allowed), self.motion.close_to_objects():
                    trajectory = self.motion.plan_line(base_T_lifted, q, max_speed_m_s=speed, velocity_scale=scale)
            except MotionError as exc:
                raise GraspError(str(exc), reason=f"I cannot lift the {plan.label}") from None
            self._execute(trajectory, cancel, f"lifting the {plan.label}")

        return work


@register("move_to_handover", doc="Carry the held object to the hand-over pose, around the obstacles.",
          params=[Param("pose", str, default="handover", doc="named robot pose where the person takes it"),
                  Param("velocity_scale", float, default=CARRY_VELOCITY_SCALE, min=0.05, max=1.0,
                        doc="fraction of the joint speed limits while carrying"),
                  Param("acceleration_scale", float, default=CARRY_ACCELERATION_SCALE, min=0.05, max=1.0,
                        doc="fraction of the joint acceleration limits while carrying"),
                  Param("delicate_acceleration_scale", float, default=CARRY_DELICATE_ACCELERATION_SCALE, min=0.05,
                        max=1.0, doc="the acceleration fraction for objects held by a narrow band of the pads (thin ones)"),
                  Param("delicate_contact_m", float, default=0.02, min=0.0, max=0.1, unit="m",
                        doc="a contact band lower than this counts as delicate")],
          reads=_PLAN)
class MoveToHandover(_GraspSkill):
    def setup(self, **kwargs: Any) -> None:
        super().setup(**kwargs)
        self.robot.pose(self.params.get("pose", "handover"))  # an unknown pose fails at setup

    def begin(self) -> Callable[[threading.Event], Any]:
        plan: GraspPlan | None = self.read("plan")
        label = plan.label if plan is not None else "object"
        goal = self.robot.pose(self.params.get("pose", "handover"))
        scale = self.params.get("velocity_scale", CARRY_VELOCITY_SCALE)
        acceleration = self.params.get("acceleration_scale", CARRY_ACCELERATION_SCALE)
        if plan is not None and plan.contact_height_m < self.params.get("delicate_contact_m", 0.02):
            # A narrow band of pad resists little torque: a spoon held by 13 mm slipped at 0.5 in simulation.
            acceleration = min(acceleration, self.params.get("delicate_acceleration_scale",
                                                             CARRY_DELICATE_ACCELERATION_SCALE))

        def work(cancel: threading.Event) -> None:
            try:
                # Gently: a friction grasp holds better through smaller accelerations.
                trajectory = self.motion.plan_to(goal, velocity_scale=scale, acceleration_scale=acceleration)
            except MotionError as exc:
                raise GraspError(str(exc), reason=f"I found no safe way to bring you the {label}") from None
            self._execute(trajectory, cancel, f"bringing you the {label}")

        return work


@register("release_on_take", doc="Hold the object out until the person takes it, then open the gripper.",
          params=[Param("wait_s", float, default=-1.0, unit="s",
                        doc="how long the person takes to reach for it; negative: settings['handover_wait_s'] (default 1)"),
                  Param("simulate_person", bool, default=True,
                        doc="in simulation, the person takes the object out of the hand after the wait")],
          reads=_PLAN)
class ReleaseOnTake(_GraspSkill):
    """In simulation the person is modelled: after ``wait_s`` of simulated time they take the object.

    A real arm would open on a pull felt at the wrist; the Gen3 backend has no such signal
    yet, so on hardware this waits ``wait_s`` and opens.
    """

    def begin(self) -> Callable[[threading.Event], Any]:
        plan: GraspPlan | None = self.read("plan")
        wait_s = self.params.get("wait_s", -1.0)
        if wait_s < 0:
            wait_s = float((self.services.settings or {}).get("handover_wait_s", 1.0))
        simulate = self.params.get("simulate_person", True)

        def work(cancel: threading.Event) -> None:
            advance = getattr(self.backend, "advance", None)
            if advance is not None:
                advance(wait_s)
            else:
                if cancel.wait(wait_s):
                    raise RobotError("hand-over cancelled", reason="I stopped the hand-over")
            remove = getattr(self.backend, "remove_object", None)
            if simulate and remove is not None and plan is not None:
                state = self.backend.gripper_state()
                if state.holding is not None and _label_matches(state.holding, plan.label):
                    remove(state.holding)
            self.backend.open_gripper()
            self.motion.detach_all()
            self.motion.set_finger_opening(float(self.robot.gripper.max_width_m))

        return work


class _ToNamedPose(_GraspSkill):
    """A skill that ends at the named robot pose of its ``pose`` parameter (checked at setup)."""

    def setup(self, **kwargs: Any) -> None:
        super().setup(**kwargs)
        self.goal()  # an unknown pose name fails at setup, not mid-dialogue

    def goal(self):
        return self.robot.pose(self.params.get("pose", "home"))


@register("move_home", doc="Move the arm to its home pose (or another named pose), around the obstacles.",
          params=[Param("pose", str, default="home", doc="named robot pose")])
class MoveHome(_ToNamedPose):
    def begin(self) -> Callable[[threading.Event], Any]:
        goal = self.goal()

        def work(cancel: threading.Event) -> None:
            try:
                trajectory = self.motion.plan_to(goal)
            except MotionError as exc:
                raise GraspError(str(exc), reason="I cannot find a safe way back") from None
            self._execute(trajectory, cancel, "going back")

        return work


@register("recover", doc="After a failed grasp: let go, back away and go home; stays FAILURE, the first reason stands.",
          params=[Param("pose", str, default="home", doc="named robot pose to return to")])
class Recover(_ToNamedPose):
    """Best effort: open the gripper (drop what slipped into it), forget held objects, plan home.

    It returns FAILURE without writing a reason, so ``/outcome/reason`` keeps what went wrong
    first; a recovery that cannot move is logged, not reported (the person needs the first cause).
    """

    def begin(self) -> Callable[[threading.Event], Any]:
        goal = self.goal()

        def work(cancel: threading.Event) -> str:
            try:
                self.backend.open_gripper()
                self.motion.detach_all()
                self.motion.set_finger_opening(float(self.robot.gripper.max_width_m))
                self._execute(self.motion.plan_to(goal), cancel, "going back")
            except (MotionError, RobotError) as exc:
                return str(exc)
            return ""

        return work

    def finish(self, result: str) -> Status:
        self.feedback_message = f"recovery incomplete: {result}" if result else "back home after the failure"
        if result:
            self.logger.warning(f"{self.name}: {result}")
        return Status.FAILURE
