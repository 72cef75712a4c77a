"""The ``perceive`` skill: look at the table from the observation pose and write what is there.

The arm moves to the observation pose (planned by ``services.motion.plan_to_joints`` when the
run has a motion service, otherwise a straight joint-space line within the robot's limits,
which is safe from the poses the tree perceives from: home and retract lie above the table),
the wrist camera captures one RGB-D frame, the detector turns it into
:class:`~manigpt_bt.perception.detection.Detection` s, and the skill writes them to
``/scene/objects`` and the scene's description (where the backend knows it) to
``/scene/description``. The work runs in a worker: the tree keeps ticking while the arm moves.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

from py_trees.common import Status

from manigpt_bt.errors import PerceptionError, RobotError
from manigpt_bt.robot.backend import MotionHandle, joint_interpolation
from manigpt_bt.tree.registry import Param, register
from manigpt_bt.tree.skill import SlowSkill

#: How often the worker checks for cancellation while the arm moves (s).
POLL_S = 0.02


@register("perceive", doc="Move to the observation pose, capture the wrist camera and write the detected objects.",
          params=[Param("pose", str, default="observe", doc="named robot pose to look from"),
                  Param("move", bool, default=True, doc="move to the pose first (false: look from where the arm is)"),
                  Param("timeout_s", float, default=60.0, min=1.0, unit="s", doc="longest wait for the arm"),
                  Param("min_objects", int, default=0, min=0, doc="FAILURE when fewer objects are seen")],
          writes={"objects": "/scene/objects", "description": "/scene/description"})
class Perceive(SlowSkill):
    """Observation pose → capture → detect → ``/scene/objects`` (list[Detection]), ``/scene/description``."""

    def setup(self, **kwargs: Any) -> None:
        self.backend = self.service("backend")
        self.robot = self.robot_settings()
        self.detector = self.services.detector
        if self.detector is None:
            # A simulator frame carries segmentation: the simulated detector is the natural default.
            from manigpt_bt.perception.sim_detector import SimDetector

            self.detector = SimDetector(self.backend)
        self.robot.pose(self.params.get("pose", "observe"))  # an unknown pose fails at setup, not mid-run
        self._handle: MotionHandle | None = None

    def begin(self) -> Callable[[threading.Event], Any]:
        pose = self.params.get("pose", "observe")
        move = self.params.get("move", True)
        timeout_s = self.params.get("timeout_s", 60.0)
        goal = self.robot.pose(pose)

        def work(cancel: threading.Event) -> tuple[list, str | None]:
            if move:
                self._move_to(goal, pose, timeout_s, cancel)
            frame = self.backend.capture()
            detections = self.detector.detect(frame)
            description = getattr(self.backend, "scene_description", None)
            if description is None and isinstance(getattr(self.services, "scene", None), str):
                description = self.services.scene
            return detections, description

        return work

    def _move_to(self, goal: Any, pose: str, timeout_s: float, cancel: threading.Event) -> None:
        start = self.backend.joint_positions()
        motion = getattr(self.services, "motion", None)
        planner = getattr(motion, "plan_to_joints", None)
        trajectory = planner(start, goal) if planner is not None else joint_interpolation(start, goal, self.robot)
        handle = self.backend.execute(trajectory)
        self._handle = handle
        deadline = time.monotonic() + timeout_s
        while not handle.wait(POLL_S):
            if cancel.is_set():
                handle.cancel()
                raise RobotError(f"perceive cancelled on the way to {pose}", reason="the look was cancelled")
            if time.monotonic() > deadline:
                handle.cancel()
                raise RobotError(f"the arm did not reach the {pose} pose within {timeout_s} s",
                                 reason=f"I could not move to look at the table (timeout after {timeout_s:.0f} s)")
        if handle.error is not None:
            raise RobotError(f"moving to the {pose} pose failed: {handle.error}",
                             reason=f"I could not move to look at the table: {handle.error}")

    def finish(self, result: tuple[list, str | None]) -> Status:
        detections, description = result
        minimum = self.params.get("min_objects", 0)
        if len(detections) < minimum:
            raise PerceptionError(f"saw {len(detections)} objects, fewer than {minimum}",
                                  reason="I cannot see enough on the table")
        self.write("objects", detections)
        if description:
            self.write("description", description)
        labels = ", ".join(d.label for d in detections) or "nothing"
        self.feedback_message = f"saw {len(detections)}: {labels}"
        return Status.SUCCESS

    def cancel(self) -> None:
        handle = self._handle
        if handle is not None and not handle.done():
            handle.cancel()
