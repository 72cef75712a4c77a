"""The Gen3 on a table in pybullet: a :class:`~manigpt_bt.robot.backend.RobotBackend`.

One physics client per backend, its id passed to every call (no global simulator state).
A background thread advances the simulation; every pybullet call holds one lock, so commands
from skill workers, the camera and the stepping thread never interleave. ``real_time_factor``
paces the thread: 1 is real time (GUI, daemon), 0 is as fast as the CPU allows (tests,
benchmarks) — and then the thread idles while nothing moves, so an idle simulator costs nothing.

At 0 the simulator is also lock-step and reproducible: simulated time passes only while a
command runs (a trajectory, the gripper, :meth:`advance`) and while the world settles after it
(until the arm and every object are at rest, at most ``SETTLE_AFTER_S``), and every call that
reads or commands waits for that settling to end first. So the controller's computing takes no
simulated time, each command starts at a simulated instant that does not depend on the CPU,
and the same seed and the same commands give the same run.

Trajectories are tracked with pybullet's position control (target position and velocity from
the trajectory each step, torque capped at the URDF efforts). The gripper closes by physics —
both pads driven to the commanded width with the configured force, stopping on whatever is between
them — and then holds by a fixed constraint created only on verified contact: when a close ends
with both pads pressing on the same object, that object is attached to the tool frame where it
is, with the constraint's force capped at what friction could carry (2 × pad friction × object
friction × grip force). Friction alone in pybullet lets light boxes spin and slip out of a grasp
that would hold in reality; the constraint removes that artefact and nothing else: an object only
one pad touches, or none, is never held. Opening the gripper (or any new gripper command)
releases it.
"""

from __future__ import annotations

import math
import os
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from manigpt_bt.config import did_you_mean
from manigpt_bt.errors import ConfigError, RobotError
from manigpt_bt.motion.trajectory import JointTrajectory
from manigpt_bt.robot.backend import BackendHealth, CameraFrame, GripperState, MotionHandle, check_trajectory
from manigpt_bt.robot.config import RobotConfig
from manigpt_bt.robot.scenes import (
    DEFAULT_SCENES,
    Catalogue,
    PlacedObject,
    SceneObject,
    SceneSpec,
    load_catalogue,
    load_scenes,
    place_scene,
)
from manigpt_bt.startup import import_pybullet

pb = import_pybullet()  # without the C extension's "pybullet build time" line on stderr

#: A trajectory has reached its goal when every joint is this close to the last waypoint (rad).
GOAL_TOLERANCE_RAD = 0.01
#: Falling this far behind the trajectory means the arm is blocked (a collision) (rad).
PATH_TOLERANCE_RAD = 0.25
#: Time allowed after a trajectory's end to reach the goal tolerance (s).
GOAL_TIMEOUT_S = 1.0
#: A held object this far (m) from where it was grasped has slipped out of the fingers.
SLIP_DISTANCE_M = 0.02
#: Longest simulated time the thread keeps stepping after a command so objects come to rest (s);
#: it stops earlier, once the arm and every object are at rest (below), but not before SETTLE_MIN_S.
SETTLE_AFTER_S = 0.3
#: A gripper command ends when the opening has changed less than GRIPPER_STALL_M over the last
#: GRIPPER_STALL_STEPS steps (closed on an object: the soft pads keep the fingers trembling by
#: ~0.1 mm, so their speed never settles to zero), or at the commanded width.
GRIPPER_STALL_STEPS = 12
GRIPPER_STALL_M = 5e-4
SETTLE_MIN_S = 0.02
#: At rest: arm joints slower than this (rad/s), objects slower than these (m/s, rad/s).
REST_JOINT_RAD_S = 0.02
REST_LINEAR_M_S = 0.005
REST_ANGULAR_RAD_S = 0.05


@dataclass
class _ActiveMotion:
    trajectory: JointTrajectory
    start_s: float
    handle: MotionHandle


@dataclass
class _GripperCommand:
    target_width_m: float
    start_s: float
    done: threading.Event
    closing: bool = False
    still_steps: int = 0
    widths: list[float] = field(default_factory=list)  # the opening over the last GRIPPER_STALL_STEPS steps (m)


def _yaw_quaternion(yaw_rad: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, math.sin(yaw_rad / 2.0), math.cos(yaw_rad / 2.0))


def _quaternion(rotation: np.ndarray) -> tuple[float, float, float, float]:
    """(x, y, z, w) of a rotation matrix."""
    m = rotation
    w = math.sqrt(max(0.0, 1.0 + m[0, 0] + m[1, 1] + m[2, 2])) / 2.0
    x = math.copysign(math.sqrt(max(0.0, 1.0 + m[0, 0] - m[1, 1] - m[2, 2])) / 2.0, m[2, 1] - m[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1.0 - m[0, 0] + m[1, 1] - m[2, 2])) / 2.0, m[0, 2] - m[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1.0 - m[0, 0] - m[1, 1] + m[2, 2])) / 2.0, m[1, 0] - m[0, 1])
    return (x, y, z, w)


def _pose_matrix(position: Any, quaternion: Any, client: int) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3] = np.array(pb.getMatrixFromQuaternion(quaternion, physicsClientId=client)).reshape(3, 3)
    out[:3, 3] = position
    return out


class PyBulletBackend:
    """The simulated robot in scene ``scene`` (a name from the scenes file), objects placed from ``seed``.

    ``real_time_factor`` 1.0 steps in real time, 0 as fast as possible; ``time_step_s`` is the
    physics step (s); ``start_pose`` a named pose of the robot settings.
    """

    def __init__(self, robot: RobotConfig, scene: str = "kitchen", seed: int = 0, gui: bool = False, *,
                 real_time_factor: float = 1.0, time_step_s: float = 1.0 / 240.0, start_pose: str = "home",
                 catalogue: Catalogue | None = None, scenes_file: str | Path | None = None):
        if real_time_factor < 0:
            raise ConfigError(f"real_time_factor must be >= 0 (0 = as fast as possible), got {real_time_factor}")
        self.robot = robot
        self.seed = seed
        self.real_time_factor = float(real_time_factor)
        self.time_step_s = float(time_step_s)
        self.catalogue = catalogue or load_catalogue()
        scenes = load_scenes(scenes_file, self.catalogue)
        if scene not in scenes:
            raise ConfigError(f"unknown scene {scene!r}{did_you_mean(scene, scenes)}; scenes: {', '.join(scenes)}",
                              where=str(scenes_file or DEFAULT_SCENES))
        self.scene: SceneSpec = scenes[scene]
        self.placements: list[PlacedObject] = place_scene(self.scene, self.catalogue, robot, seed)
        start_q = robot.pose(start_pose)

        self._lock = threading.RLock()
        self._wake = threading.Event()
        self._closing = threading.Event()
        self._closed = False
        self._sim_time_s = 0.0
        self._settle_until_s = 0.0  # settling after a command: stepping until at rest, at most until then
        self._settle_min_s = 0.0  # ... and at least until then
        self._advance_until_s = 0.0  # advance(): stepping until then, at rest or not
        self._motion: _ActiveMotion | None = None
        self._gripper: _GripperCommand | None = None
        self._grasp: tuple[str, int, np.ndarray] | None = None  # (label, constraint id, tool_T_object) held
        self._error: str | None = None
        self.gui = gui
        if gui and sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            raise RobotError("--gui needs a display (DISPLAY is not set); run without --gui for a headless simulator")
        self._client = pb.connect(pb.GUI if gui else pb.DIRECT)
        if self._client < 0:
            raise RobotError("pybullet could not connect (a GUI needs a display, and only one per process)")
        try:
            self._build_world(start_q)
        except Exception:
            pb.disconnect(physicsClientId=self._client)
            raise
        self._thread = threading.Thread(target=self._run, name="pybullet-step", daemon=True)
        self._thread.start()

    # -- world ------------------------------------------------------------------------------
    def _build_world(self, start_q: np.ndarray) -> None:
        c = self._client
        robot = self.robot
        pb.resetSimulation(physicsClientId=c)
        pb.setGravity(0, 0, -9.81, physicsClientId=c)
        # More solver iterations than the default 50 keep friction grasps from creeping.
        pb.setPhysicsEngineParameter(fixedTimeStep=self.time_step_s, numSolverIterations=150, physicsClientId=c)
        if self.gui:
            pb.configureDebugVisualizer(pb.COV_ENABLE_GUI, 0, physicsClientId=c)
        self.world_T_base = robot.mount.world_T_base()
        self.base_T_world = np.linalg.inv(self.world_T_base)
        floor = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=c)
        self._floor = pb.createMultiBody(0, floor, physicsClientId=c)
        self._table = self._build_table()
        base_xyz = self.world_T_base[:3, 3]
        self._robot = pb.loadURDF(str(robot.urdf), basePosition=base_xyz.tolist(),
                                  baseOrientation=_yaw_quaternion(robot.mount.world_yaw_rad), useFixedBase=True,
                                  flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=c)
        joints = {}
        links = {}
        for i in range(pb.getNumJoints(self._robot, physicsClientId=c)):
            info = pb.getJointInfo(self._robot, i, physicsClientId=c)
            joints[info[1].decode()] = (i, info)
            links[info[12].decode()] = i
        self._arm = [joints[name][0] for name in robot.arm_joints]
        self._arm_effort = [float(joints[name][1][10]) for name in robot.arm_joints]
        self._fingers = [joints[name][0] for name in robot.gripper.joints]
        self._camera_link = links[robot.camera.frame]
        self._tool_link = links[robot.tool_frame]
        for finger in self._fingers:
            pb.changeDynamics(self._robot, finger, lateralFriction=robot.gripper.pad_friction,
                              spinningFriction=robot.gripper.pad_spinning_friction,
                              contactStiffness=robot.gripper.pad_stiffness_n_m,
                              contactDamping=robot.gripper.pad_damping_n_s_m, physicsClientId=c)
        # The robot starts at rest in the start pose with the gripper fully open.
        open_q = robot.gripper.max_width_m / 2.0
        for index, value in zip(self._arm, start_q, strict=True):
            pb.resetJointState(self._robot, index, float(value), physicsClientId=c)
        for finger in self._fingers:
            pb.resetJointState(self._robot, finger, open_q, physicsClientId=c)
        self._hold_arm(start_q)
        self._drive_fingers(robot.gripper.max_width_m)
        self._objects: dict[str, int] = {}
        self._object_specs: dict[str, PlacedObject] = {}
        for placed in self.placements:
            self._objects[placed.label] = self._spawn(placed)
            self._object_specs[placed.label] = placed
        self._labels_by_id = {uid: label for label, uid in self._objects.items()}
        # Let everything come to rest before the first command.
        for _ in range(int(0.3 / self.time_step_s)):
            pb.stepSimulation(physicsClientId=c)
        self._sim_time_s = 0.0
        if self.gui:
            pb.resetDebugVisualizerCamera(1.3, 60.0, -35.0, (self.world_T_base @ [0.45, 0.0, 0.0, 1.0])[:3].tolist(),
                                          physicsClientId=c)

    def _build_table(self) -> int:
        c, table = self._client, self.robot.table
        sx, sy = table.size_xy_m
        cx, cy = table.center_xy_m
        top_half = [sx / 2.0, sy / 2.0, table.thickness_m / 2.0]
        top_centre = self.world_T_base @ [cx, cy, -table.thickness_m / 2.0, 1.0]
        col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=top_half, physicsClientId=c)
        vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=top_half, rgbaColor=table.rgba, physicsClientId=c)
        body = pb.createMultiBody(0, col, vis, basePosition=top_centre[:3].tolist(),
                                  baseOrientation=_yaw_quaternion(self.robot.mount.world_yaw_rad), physicsClientId=c)
        pb.changeDynamics(body, -1, lateralFriction=table.friction, physicsClientId=c)
        leg_height = table.height_m - table.thickness_m
        leg_half = [0.03, 0.03, leg_height / 2.0]
        leg_vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=leg_half, rgbaColor=table.rgba, physicsClientId=c)
        for fx in (-1, 1):
            for fy in (-1, 1):
                leg = self.world_T_base @ [cx + fx * (sx / 2 - 0.05), cy + fy * (sy / 2 - 0.05),
                                           -table.thickness_m - leg_height / 2.0, 1.0]
                pb.createMultiBody(0, -1, leg_vis, basePosition=leg[:3].tolist(), physicsClientId=c)
        return body

    def _spawn(self, placed: PlacedObject) -> int:
        c, spec = self._client, placed.spec
        if spec.shape == "box":
            half = [v / 2.0 for v in spec.size_m]
            col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=c)
            vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=spec.rgba, physicsClientId=c)
        elif spec.shape == "cylinder":
            radius, height = spec.size_m[0] / 2.0, spec.size_m[1]
            col = pb.createCollisionShape(pb.GEOM_CYLINDER, radius=radius, height=height, physicsClientId=c)
            vis = pb.createVisualShape(pb.GEOM_CYLINDER, radius=radius, length=height, rgbaColor=spec.rgba,
                                       physicsClientId=c)
        else:
            radius = spec.size_m[0] / 2.0
            col = pb.createCollisionShape(pb.GEOM_SPHERE, radius=radius, physicsClientId=c)
            vis = pb.createVisualShape(pb.GEOM_SPHERE, radius=radius, rgbaColor=spec.rgba, physicsClientId=c)
        base_T_object = placed.base_T_object
        base_T_object[2, 3] += 0.001  # dropped from 1 mm so it never starts inside the table
        world_T_object = self.world_T_base @ base_T_object
        body = pb.createMultiBody(spec.mass_kg, col, vis, basePosition=world_T_object[:3, 3].tolist(),
                                  baseOrientation=_yaw_quaternion(placed.yaw_rad + self.robot.mount.world_yaw_rad),
                                  physicsClientId=c)
        # Rolling friction keeps balls where they were put on a table that is perfectly flat anyway.
        pb.changeDynamics(body, -1, lateralFriction=spec.friction, spinningFriction=0.002,
                          rollingFriction=0.002 if spec.shape == "sphere" else 0.0, physicsClientId=c)
        return body

    # -- stepping ---------------------------------------------------------------------------
    def _busy(self) -> bool:
        return (self._motion is not None or self._gripper is not None or self._sim_time_s < self._settle_until_s
                or self._sim_time_s < self._advance_until_s - 1e-9)

    def _open_settle(self) -> None:
        """Keep stepping after a command until the world is at rest (at least SETTLE_MIN_S, at most SETTLE_AFTER_S)."""
        self._settle_min_s = self._sim_time_s + SETTLE_MIN_S
        self._settle_until_s = max(self._settle_until_s, self._sim_time_s + SETTLE_AFTER_S)

    def _at_rest(self) -> bool:
        c = self._client
        states = pb.getJointStates(self._robot, self._arm, physicsClientId=c)
        if max(abs(s[1]) for s in states) > REST_JOINT_RAD_S:
            return False
        for uid in self._objects.values():
            linear, angular = pb.getBaseVelocity(uid, physicsClientId=c)
            if max(abs(v) for v in linear) > REST_LINEAR_M_S or max(abs(v) for v in angular) > REST_ANGULAR_RAD_S:
                return False
        return True

    def _end_settle_at_rest(self) -> None:
        if (self._motion is None and self._gripper is None and self._settle_min_s <= self._sim_time_s
                < self._settle_until_s and self._at_rest()):
            self._settle_until_s = self._sim_time_s

    def _wait_quiet(self, timeout_s: float = 30.0) -> None:
        """As fast as possible (lock-step): wait until settling after the last command has ended.

        Not while a command runs (reading the arm mid-motion is allowed); not in real time.
        Never called with the lock held, nor from the stepping thread.
        """
        if self.real_time_factor != 0.0 or threading.current_thread() is self._thread:
            return
        deadline = time.monotonic() + timeout_s
        while not self._closed and self._error is None and time.monotonic() < deadline:
            with self._lock:
                settling = self._motion is None and self._gripper is None and (
                    self._sim_time_s < self._settle_until_s or self._sim_time_s < self._advance_until_s - 1e-9)
            if not settling:
                return
            time.sleep(0.0005)

    def _run(self) -> None:
        next_wall = time.monotonic()
        try:
            while not self._closing.is_set():
                if self.real_time_factor == 0.0 and not self._busy():
                    self._wake.wait(0.05)
                    self._wake.clear()
                    next_wall = time.monotonic()
                    continue
                with self._lock:
                    if self._closing.is_set():
                        break
                    self._control_step()
                    pb.stepSimulation(physicsClientId=self._client)
                    self._sim_time_s += self.time_step_s
                    self._end_settle_at_rest()
                if self.real_time_factor > 0.0:
                    next_wall += self.time_step_s / self.real_time_factor
                    delay = next_wall - time.monotonic()
                    if delay > 0:
                        time.sleep(delay)
                    elif delay < -0.25:  # fell behind (a slow render): do not race to catch up
                        next_wall = time.monotonic()
                else:
                    time.sleep(0)  # let the camera and command threads take the lock
        except pb.error as exc:  # the client went away under us
            self._error = f"simulation stopped: {exc}"
            if self._motion is not None:
                self._motion.handle.finish(self._error)

    def _control_step(self) -> None:
        motion = self._motion
        if motion is not None:
            t = self._sim_time_s - motion.start_s
            q = self._arm_positions()
            q_goal = motion.trajectory.positions[-1]
            if t >= motion.trajectory.duration_s:
                self._hold_arm(q_goal)
                error = np.abs(q - q_goal)
                if np.all(error < GOAL_TOLERANCE_RAD):
                    self._end_motion(None)
                elif t > motion.trajectory.duration_s + GOAL_TIMEOUT_S:
                    j = int(np.argmax(error))
                    self._end_motion(f"did not reach the goal: {self.robot.arm_joints[j]} off by {error[j]:.3f} rad")
            else:
                q_ref, v_ref = motion.trajectory.sample(t)
                lag = np.abs(q - q_ref)
                if np.any(lag > PATH_TOLERANCE_RAD):
                    j = int(np.argmax(lag))
                    self._hold_arm(q)
                    self._end_motion(f"the arm is blocked: {self.robot.arm_joints[j]} is {lag[j]:.2f} rad "
                                     f"behind its trajectory (a collision?)")
                else:
                    pb.setJointMotorControlArray(self._robot, self._arm, pb.POSITION_CONTROL,
                                                 targetPositions=q_ref.tolist(), targetVelocities=v_ref.tolist(),
                                                 forces=self._arm_effort, positionGains=[0.3] * len(self._arm),
                                                 velocityGains=[1.0] * len(self._arm), physicsClientId=self._client)
        if self._grasp is not None:
            self._check_slip()
        grip = self._gripper
        if grip is not None:
            velocities = [pb.getJointState(self._robot, f, physicsClientId=self._client)[1] for f in self._fingers]
            width = self._width()
            elapsed = self._sim_time_s - grip.start_s
            grip.still_steps = grip.still_steps + 1 if max(abs(v) for v in velocities) < 1e-3 else 0
            grip.widths = [*grip.widths[-(GRIPPER_STALL_STEPS - 1):], width]
            stalled = len(grip.widths) == GRIPPER_STALL_STEPS and max(grip.widths) - min(grip.widths) < GRIPPER_STALL_M
            reached = abs(width - grip.target_width_m) < 5e-4
            if elapsed > 0.05 and (reached or grip.still_steps >= 12 or stalled) or elapsed > 3.0:
                self._gripper = None
                self._open_settle()
                if grip.closing:
                    self._attach_held()
                grip.done.set()

    def _end_motion(self, error: str | None) -> None:
        motion, self._motion = self._motion, None
        self._open_settle()
        if motion is not None:
            motion.handle.finish(error)

    def _hold_arm(self, q: np.ndarray) -> None:
        pb.setJointMotorControlArray(self._robot, self._arm, pb.POSITION_CONTROL,
                                     targetPositions=[float(v) for v in q], targetVelocities=[0.0] * len(self._arm),
                                     forces=self._arm_effort, positionGains=[0.3] * len(self._arm),
                                     velocityGains=[1.0] * len(self._arm), physicsClientId=self._client)

    def _drive_fingers(self, width_m: float) -> None:
        g = self.robot.gripper
        target = min(max(width_m, g.stroke_m[0]), g.stroke_m[1]) / 2.0
        for finger in self._fingers:
            pb.setJointMotorControl2(self._robot, finger, pb.POSITION_CONTROL, targetPosition=target,
                                     force=g.force_n, maxVelocity=g.speed_m_s / 2.0, positionGain=0.2,
                                     physicsClientId=self._client)

    def _arm_positions(self) -> np.ndarray:
        states = pb.getJointStates(self._robot, self._arm, physicsClientId=self._client)
        return np.array([s[0] for s in states])

    def _width(self) -> float:
        states = pb.getJointStates(self._robot, self._fingers, physicsClientId=self._client)
        return float(sum(s[0] for s in states))

    def _check_open(self) -> None:
        if self._closed:
            raise RobotError("the simulator is closed")
        if self._error is not None:
            raise RobotError(self._error)

    # -- RobotBackend -----------------------------------------------------------------------
    def __enter__(self) -> PyBulletBackend:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def close(self) -> None:
        """Stop the stepping thread and disconnect the physics client; safe to call twice."""
        if self._closed:
            return
        self._closing.set()
        self._wake.set()
        self._thread.join(timeout=5.0)
        with self._lock:
            self._closed = True
            if self._motion is not None:
                self._motion.handle.finish("the simulator was closed")
                self._motion = None
            if self._gripper is not None:
                self._gripper.done.set()
            pb.disconnect(physicsClientId=self._client)

    @property
    def client_id(self) -> int:
        """The pybullet physics client id (for tests and debugging views)."""
        return self._client

    @property
    def sim_time_s(self) -> float:
        """Simulated time since the scene came to rest (s); lock-step: once settling after the last command ended."""
        self._wait_quiet()
        return self._sim_time_s

    def joint_positions(self) -> np.ndarray:
        self._wait_quiet()
        with self._lock:
            self._check_open()
            return self._arm_positions()

    def joint_velocities(self) -> np.ndarray:
        """Current arm joint velocities, shape (7,), rad/s."""
        self._wait_quiet()
        with self._lock:
            self._check_open()
            states = pb.getJointStates(self._robot, self._arm, physicsClientId=self._client)
            return np.array([s[1] for s in states])

    def execute(self, trajectory: JointTrajectory) -> MotionHandle:
        self._wait_quiet()
        with self._lock:
            self._check_open()
            check_trajectory(trajectory, self.robot, start_rad=self._arm_positions())
            if self._motion is not None:
                self._motion.handle.finish("preempted")
            handle = MotionHandle(on_cancel=self._cancel)
            self._motion = _ActiveMotion(trajectory, self._sim_time_s, handle)
        self._wake.set()
        return handle

    def _cancel(self, handle: MotionHandle) -> None:
        with self._lock:
            if self._motion is not None and self._motion.handle is handle and not self._closed:
                self._hold_arm(self._arm_positions())
                self._motion = None
                self._open_settle()
                self._wake.set()
        handle.finish("cancelled")

    def stop(self) -> None:
        with self._lock:
            self._check_open()
            self._hold_arm(self._arm_positions())
            if self._motion is not None:
                self._end_motion("stopped")
        self._wake.set()

    def _move_gripper(self, width_m: float, timeout_s: float) -> GripperState:
        g = self.robot.gripper
        if not g.stroke_m[0] <= width_m <= g.stroke_m[1]:
            raise RobotError(f"gripper width {width_m:.4f} m is outside the stroke [{g.stroke_m[0]}, {g.stroke_m[1]}] m")
        self._wait_quiet()
        with self._lock:
            self._check_open()
            if self._gripper is not None:
                self._gripper.done.set()
            self._release()
            command = _GripperCommand(width_m, self._sim_time_s, threading.Event(), closing=width_m < self._width())
            self._gripper = command
            self._drive_fingers(width_m)
        self._wake.set()
        if not command.done.wait(timeout_s):
            raise RobotError(f"the gripper did not settle within {timeout_s} s")
        return self.gripper_state()

    def open_gripper(self, width_m: float | None = None, timeout_s: float = 30.0) -> GripperState:
        return self._move_gripper(self.robot.gripper.max_width_m if width_m is None else width_m, timeout_s)

    def close_gripper(self, width_m: float = 0.0, timeout_s: float = 30.0) -> GripperState:
        return self._move_gripper(width_m, timeout_s)

    def gripper_state(self) -> GripperState:
        self._wait_quiet()
        with self._lock:
            self._check_open()
            width = self._width()
            # A constraint exists only while the fingers stay closed on a contact-verified object;
            # pybullet's contact points flicker under it, so it, not this step's contacts, says what is held.
            holding = self._grasp[0] if self._grasp is not None else self._held_label()
        return GripperState(width_m=width, grasped=holding is not None, holding=holding)

    def _attach_held(self) -> None:
        """Attach the object both pads press on to the tool frame, as it lies between them."""
        label = self._held_label()
        if label is None:
            return
        c, uid = self._client, self._objects[label]
        tool = pb.getLinkState(self._robot, self._tool_link, computeForwardKinematics=True, physicsClientId=c)
        world_T_tool = _pose_matrix(tool[4], tool[5], c)
        position, quaternion = pb.getBasePositionAndOrientation(uid, physicsClientId=c)
        tool_T_object = np.linalg.inv(world_T_tool) @ _pose_matrix(position, quaternion, c)
        # The tool link's inertial frame is its link frame (URDF), so the offset is tool_T_object.
        constraint = pb.createConstraint(self._robot, self._tool_link, uid, -1, pb.JOINT_FIXED, (0, 0, 0),
                                         tool_T_object[:3, 3].tolist(), (0, 0, 0),
                                         parentFrameOrientation=_quaternion(tool_T_object[:3, :3]),
                                         physicsClientId=c)
        spec = self._object_specs[label].spec
        hold_n = 2.0 * self.robot.gripper.pad_friction * spec.friction * self.robot.gripper.force_n
        pb.changeConstraint(constraint, maxForce=hold_n, physicsClientId=c)
        self._grasp = (label, constraint, tool_T_object)

    def _check_slip(self) -> None:
        """Let go of a held object that a force above the constraint's cap dragged out of the fingers."""
        label, _, tool_T_object = self._grasp
        c = self._client
        tool = pb.getLinkState(self._robot, self._tool_link, computeForwardKinematics=True, physicsClientId=c)
        position, _ = pb.getBasePositionAndOrientation(self._objects[label], physicsClientId=c)
        expected = _pose_matrix(tool[4], tool[5], c) @ tool_T_object
        if np.linalg.norm(np.asarray(position) - expected[:3, 3]) > SLIP_DISTANCE_M:
            self._release()

    def _release(self) -> None:
        if self._grasp is not None:
            pb.removeConstraint(self._grasp[1], physicsClientId=self._client)
            self._grasp = None

    def _held_label(self) -> str | None:
        """The object both pads touch, if any: what a friction grasp holds."""
        c = self._client
        touched: list[set[int]] = []
        for finger in self._fingers:
            contacts = pb.getContactPoints(bodyA=self._robot, linkIndexA=finger, physicsClientId=c)
            touched.append({pt[2] for pt in contacts if pt[2] in self._labels_by_id and pt[9] > 0.0})
        both = touched[0] & touched[1]
        if not both:
            return None
        return self._labels_by_id[min(both)]

    def capture(self) -> CameraFrame:
        cam = self.robot.camera
        self._wait_quiet()
        with self._lock:
            self._check_open()
            c = self._client
            state = pb.getLinkState(self._robot, self._camera_link, computeForwardKinematics=True, physicsClientId=c)
            world_T_camera = _pose_matrix(state[4], state[5], c)
            eye = world_T_camera[:3, 3]
            forward, down = world_T_camera[:3, 2], world_T_camera[:3, 1]
            view = pb.computeViewMatrix(eye.tolist(), (eye + forward).tolist(), (-down).tolist(), physicsClientId=c)
            projection = pb.computeProjectionMatrixFOV(cam.vertical_fov_deg, cam.width_px / cam.height_px,
                                                       cam.near_m, cam.far_m, physicsClientId=c)
            renderer = pb.ER_BULLET_HARDWARE_OPENGL if self.gui else pb.ER_TINY_RENDERER
            _, _, rgba, zbuffer, seg = pb.getCameraImage(cam.width_px, cam.height_px, view, projection,
                                                         shadow=0, renderer=renderer, physicsClientId=c)
            stamp = self._sim_time_s
        rgb = np.asarray(rgba, dtype=np.uint8).reshape(cam.height_px, cam.width_px, 4)[:, :, :3].copy()
        zbuffer = np.asarray(zbuffer, dtype=np.float64).reshape(cam.height_px, cam.width_px)
        # OpenGL depth buffer → metric depth along the optical axis.
        depth = cam.far_m * cam.near_m / (cam.far_m - (cam.far_m - cam.near_m) * zbuffer)
        depth[zbuffer >= 1.0] = 0.0
        if cam.depth_noise_m > 0:
            rng = np.random.default_rng(int(stamp * 1e3) + self.seed)
            depth = np.where(depth > 0, depth + rng.normal(0.0, cam.depth_noise_m, depth.shape), 0.0)
        seg = np.asarray(seg, dtype=np.int32).reshape(cam.height_px, cam.width_px)
        segmentation = np.where(np.isin(seg, list(self._labels_by_id)), seg, -1).astype(np.int32)
        return CameraFrame(rgb=rgb, depth=depth.astype(np.float32), K=cam.intrinsics(),
                           base_T_camera=self.base_T_world @ world_T_camera, segmentation=segmentation,
                           labels=dict(self._labels_by_id), stamp_s=stamp)

    def health(self) -> BackendHealth:
        alive = self._thread.is_alive() and not self._closed
        ok = alive and self._error is None
        message = "" if ok else (self._error or "the simulator is closed")
        return BackendHealth(ok=ok, message=message, details={
            "backend": "pybullet", "scene": self.scene.name, "seed": self.seed, "sim_time_s": round(self._sim_time_s, 3),
            "real_time_factor": self.real_time_factor, "objects": len(self._objects), "moving": self._motion is not None})

    # -- simulator extras -------------------------------------------------------------------
    @property
    def scene_description(self) -> str:
        """How the robot describes where it is ("a kitchen")."""
        return self.scene.description

    def scene_labels(self) -> list[str]:
        """Labels of the objects in the scene now, sorted."""
        with self._lock:
            return sorted(self._objects)

    def segmentation_labels(self) -> dict[int, str]:
        """The segmentation ids of the objects in the scene and their labels."""
        with self._lock:
            return dict(self._labels_by_id)

    def _require(self, label: str) -> int:
        try:
            return self._objects[label]
        except KeyError:
            raise RobotError(f"no object {label!r} in the scene{did_you_mean(label, self._objects)}; "
                             f"objects: {', '.join(sorted(self._objects))}") from None

    def object_pose(self, label: str) -> np.ndarray:
        """Ground truth: the 4×4 pose of ``label``'s centre in the base frame."""
        self._wait_quiet()
        with self._lock:
            self._check_open()
            uid = self._require(label)
            position, quaternion = pb.getBasePositionAndOrientation(uid, physicsClientId=self._client)
            return self.base_T_world @ _pose_matrix(position, quaternion, self._client)

    def scene_objects(self) -> list[SceneObject]:
        """Every object on the table with its current pose (base frame) and size (m)."""
        out = []
        with self._lock:
            labels = sorted(self._objects)
        for label in labels:
            spec = self._object_specs[label].spec
            out.append(SceneObject(label=label, shape=spec.shape, size_m=tuple(spec.size_m),
                                   extent_m=tuple(float(v) for v in spec.extent_m),
                                   base_T_object=self.object_pose(label), mass_kg=spec.mass_kg,
                                   graspable=spec.graspable))
        return out

    def remove_object(self, label: str) -> None:
        """Take ``label`` off the table (a person took it; a test needs it gone)."""
        self._wait_quiet()
        with self._lock:
            self._check_open()
            uid = self._require(label)
            if self._grasp is not None and self._grasp[0] == label:
                self._release()
            pb.removeBody(uid, physicsClientId=self._client)
            del self._objects[label]
            del self._object_specs[label]
            del self._labels_by_id[uid]
            self._open_settle()
        self._wake.set()

    def add_object(self, label: str, xy_m: tuple[float, float], yaw_rad: float = 0.0) -> None:
        """Put catalogue object ``label`` on the table at ``xy_m`` (base frame, m), resting."""
        spec = self.catalogue.get(label)
        placed = PlacedObject(label, spec, (float(xy_m[0]), float(xy_m[1])), float(yaw_rad))
        self._wait_quiet()
        with self._lock:
            self._check_open()
            if label in self._objects:
                raise RobotError(f"{label!r} is already in the scene; labels on one table must differ")
            uid = self._spawn(placed)
            self._objects[label] = uid
            self._object_specs[label] = placed
            self._labels_by_id[uid] = label
            self._open_settle()
        self._wake.set()

    def tool_pose(self) -> np.ndarray:
        """The 4×4 pose of the tool frame in the base frame, as the simulator has it."""
        self._wait_quiet()
        with self._lock:
            self._check_open()
            state = pb.getLinkState(self._robot, self._tool_link, computeForwardKinematics=True,
                                    physicsClientId=self._client)
            return self.base_T_world @ _pose_matrix(state[4], state[5], self._client)

    def advance(self, duration_s: float, timeout_s: float = 60.0) -> None:
        """Block until ``duration_s`` of simulated time has passed (stepping even when idle)."""
        self._wait_quiet()
        with self._lock:
            self._check_open()
            until = self._sim_time_s + duration_s
            self._advance_until_s = max(self._advance_until_s, until)
        self._wake.set()
        deadline = time.monotonic() + timeout_s
        while self._sim_time_s < until - 1e-9:
            if time.monotonic() > deadline:
                raise RobotError(f"the simulation did not advance {duration_s} s within {timeout_s} s")
            self._check_open()
            time.sleep(0.002)
