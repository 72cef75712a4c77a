"""What the grasp skills use: IK, planning and timing on one collision world, behind one lock.

:class:`Motion` owns the arm model, the collision world (the table, the objects on it, a held
object) and the solvers. Every public method takes the lock, so skills running in worker
threads use it one at a time; the Pinocchio data inside is not shared with anyone else.
"""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin

from manigpt_bt.errors import IKError, MotionError, PlanningError
from manigpt_bt.motion.collision import CollisionOptions, CollisionWorld, Obstacle
from manigpt_bt.motion.ik import IKOptions, IKResult, IKSolver
from manigpt_bt.motion.kinematics import ArmModel
from manigpt_bt.motion.planning import JointPlanner, PlannerOptions
from manigpt_bt.motion.pose import Pose
from manigpt_bt.motion.timing import off_path_samples, time_optimal, time_parameterize_curve
from manigpt_bt.motion.trajectory import JointTrajectory

TABLE = "table"


@dataclass(frozen=True)
class CartesianOptions:
    """Straight tool-frame lines (approach, lift): step length m, joint jump rad, speed fraction of the limits."""

    step_m: float = 0.01
    max_joint_step_rad: float = 0.25  # a bigger jump between neighbouring IK solutions means a flip, not a line
    velocity_scale: float = 0.3  # approach and lift gently: the hand is next to the object
    max_speed_m_s: float = 0.1  # tool speed along the line
    escape_distance_m: float = 0.08  # how far the tool backs away from objects it touches before planning


@dataclass(frozen=True)
class MotionOptions:
    """The options of every solver the facade builds, and the speed of free-space motions (fraction of the limits)."""

    ik: IKOptions = field(default_factory=IKOptions)
    planner: PlannerOptions = field(default_factory=PlannerOptions)
    collision: CollisionOptions = field(default_factory=CollisionOptions)
    cartesian: CartesianOptions = field(default_factory=CartesianOptions)
    velocity_scale: float = 1.0
    # Free-space motions round the planned path's corners within this distance (joint-space L2, rad),
    # then halve it until the timed trajectory is collision-free; 0 stops at every corner.
    blend_radius_rad: float = 0.5
    blend_attempts: int = 3
    contact_padding_m: float = 0.003  # objects' margin at the grasp itself: checked finely, no planner gaps to cover
    table_padding_m: float = 0.002  # the hand works close to the table top; objects get the larger default


class Motion:
    """IK, planning and time parameterisation for the arm of ``robot``, around what ``backend`` has on its table.

    ``backend`` may be None (planning only); with one, :meth:`sync_world` reads its scene
    objects (a simulator) and the current joint positions come from it.
    """

    def __init__(self, robot: Any, backend: Any = None, options: MotionOptions | None = None, seed: int = 0):
        self.robot = robot
        self.backend = backend
        self.options = options or MotionOptions()
        self.arm = ArmModel.from_robot_config(robot)
        self.world = CollisionWorld(self.arm, self.options.collision, seed=seed)
        self.ik = IKSolver(self.arm, self.options.ik, is_collision_free=self.world.is_valid,
                           describe_collision=self.world.describe)
        self.planner = JointPlanner(self.world, self.options.planner)
        self._seed = seed
        self._base_seed = seed
        self._ik_queries = 0
        self._lock = threading.RLock()
        #: Wall seconds spent inside the facade's solvers (IK, planning, timing, checks), for the benchmarks.
        self.compute_s = 0.0
        self._depth = 0
        #: How the last :meth:`plan_to` was timed: the blend radius used (0: rest at each corner)
        #: and how many samples of the timed trajectory off the planned segments were checked.
        self.last_timing: dict[str, float] = {}
        self.world.set_obstacles([self._table_obstacle()])
        if backend is not None and hasattr(backend, "scene_objects"):
            self.sync_world()

    # -- the world -------------------------------------------------------------------------
    def _table_obstacle(self) -> Obstacle:
        t = self.robot.table
        center = np.array([t.center_xy_m[0], t.center_xy_m[1], -t.thickness_m / 2.0])
        return Obstacle(TABLE, "box", pin.SE3(np.eye(3), center), (t.size_xy_m[0], t.size_xy_m[1], t.thickness_m),
                        padding_m=self.options.table_padding_m)

    def sync_world(self, objects: Iterable[Any] | None = None) -> None:
        """Rebuild the obstacles: the table plus ``objects`` (SceneObjects or Detections; default: the backend's)."""
        with self._lock:
            if objects is None:
                objects = self.backend.scene_objects() if self.backend is not None else []
            obstacles = [self._table_obstacle()]
            for obj in objects:
                obstacles.append(obstacle_from(obj))
            self.world.set_obstacles(obstacles)

    def attach(self, label: str, base_T_object: Pose, size_m: tuple[float, float, float],
               q: np.ndarray | None = None) -> None:
        """The hand now holds ``label``: it moves with the tool and leaves the obstacles."""
        with self._lock:
            q = self.current_q() if q is None else q
            tool_T_object = self.arm.forward_kinematics(q).actInv(base_T_object)
            self.world.remove_obstacle(label)
            self.world.attach(label, tool_T_object, size_m)

    def detach_all(self) -> None:
        with self._lock:
            self.world.detach_all()

    def set_finger_opening(self, width_m: float) -> None:
        """Tell the collision world how far the gripper is open (m)."""
        with self._lock:
            self.world.set_finger_opening(width_m)

    @contextlib.contextmanager
    def close_to_objects(self) -> Iterator[None]:
        """Within the block, objects carry only ``options.contact_padding_m`` (grasp poses, straight approaches)."""
        with self._lock, self.world.padded(self.options.contact_padding_m):
            yield

    def touching(self, q: np.ndarray) -> list[str]:
        """The obstacles configuration ``q`` (rad) is in contact with (with their padding)."""
        with self._lock:
            return self.world.colliding_obstacles(q)[0]

    @contextlib.contextmanager
    def allowing(self, labels: Iterable[str]) -> Iterator[None]:
        """Contacts with ``labels`` are allowed inside the block (the hand closing around the target)."""
        with self._lock, self.world.allowing(labels):
            yield

    @contextlib.contextmanager
    def _computing(self) -> Iterator[None]:
        """Count the wall time of the outermost solver call in :attr:`compute_s` (takes the lock)."""
        with self._lock:
            self._depth += 1
            t0 = time.perf_counter()
            try:
                yield
            finally:
                self._depth -= 1
                if self._depth == 0:
                    self.compute_s += time.perf_counter() - t0

    # -- queries ---------------------------------------------------------------------------
    def current_q(self) -> np.ndarray:
        if self.backend is None:
            raise MotionError("no backend: pass the start configuration explicitly")
        return np.asarray(self.backend.joint_positions(), dtype=float)

    def forward_kinematics(self, q: np.ndarray) -> Pose:
        with self._lock:
            return self.arm.forward_kinematics(q)

    def solve_ik(self, base_T_tool: Pose, q_seed: np.ndarray | None = None) -> IKResult:
        """A collision-free configuration for ``base_T_tool``, nearest ``q_seed`` (default: the arm now)."""
        with self._computing():
            q_seed = self.current_q() if q_seed is None else np.asarray(q_seed, dtype=float)
            # One random stream per query, from the seed and the query's number: a query's random
            # restarts do not depend on how many earlier ones drew (reproducible runs).
            self._ik_queries += 1
            return self.ik.solve(base_T_tool, q_seed, np.random.default_rng([self._base_seed, self._ik_queries]))

    def plan_path(self, q_goal: np.ndarray, q_start: np.ndarray | None = None) -> list[np.ndarray]:
        """A collision-free joint path (waypoints, rad).

        When the arm already touches an object where it stands (a grasp that failed with the hand
        around it, an object that was pushed), the path first backs the tool straight away from
        it (``escape_distance_m``, against the tool axis, with those objects allowed), then plans
        as usual: the arm is where it is, and refusing to move would strand it.
        """
        with self._computing():
            q_start = self.current_q() if q_start is None else np.asarray(q_start, dtype=float)
            q_goal = np.asarray(q_goal, dtype=float)
            self._seed += 1
            prefix: list[np.ndarray] = []
            if self.arm.within_limits(q_start, 1e-6) and not self.world.is_valid(q_start):
                touching, other = self.world.colliding_obstacles(q_start)
                if touching and not other:
                    prefix = self._escape(q_start, touching)
                    q_start = prefix[-1]
            path = self.planner.plan(q_start, q_goal, seed=self._seed)
            return prefix[:-1] + path if prefix else path

    def _escape(self, q_start: np.ndarray, touching: list[str]) -> list[np.ndarray]:
        base_T_tool = self.arm.forward_kinematics(q_start)
        distance = self.options.cartesian.escape_distance_m
        back, up = -base_T_tool.rotation[:, 2], np.array([0.0, 0.0, 1.0])
        diagonal = (back + up) / max(float(np.linalg.norm(back + up)), 1e-9)
        # Back out along the tool, else straight up, else both; farther each round: an object that
        # was pushed against the fingers can still be within the padding after the first distance.
        for scale in (1.0, 2.0, 3.0):
            for direction in (back, up, diagonal):
                base_T_away = pin.SE3(base_T_tool.rotation, base_T_tool.translation + direction * distance * scale)
                try:
                    q_away = self.ik.refine(base_T_away, q_start)
                except IKError:
                    continue
                with self.world.allowing(touching):
                    steps_free = all(self.world.is_valid(q_start + (q_away - q_start) * k / 10)
                                     for k in range(1, 11))
                if steps_free and self.world.is_valid(q_away):  # clear of everything once away
                    return [q_start, q_away]
        raise PlanningError(f"the arm touches {', '.join(touching)} and cannot back away from it",
                            reason=f"my hand is stuck at the {touching[0]}")

    def plan_to(self, q_goal: np.ndarray, q_start: np.ndarray | None = None,
                velocity_scale: float | None = None, acceleration_scale: float | None = None) -> JointTrajectory:
        """A timed collision-free trajectory to joint configuration ``q_goal`` (rad).

        ``velocity_scale`` (fraction of the limits) overrides the options' for this motion;
        ``acceleration_scale`` (default: the velocity scale) the fraction of the acceleration limits.
        """
        with self._computing():
            path = self.plan_path(q_goal, q_start)
            scale = self.options.velocity_scale if velocity_scale is None else velocity_scale
            return self.time_path(path, velocity_scale=scale, acceleration_scale=acceleration_scale)

    def time_path(self, path: list[np.ndarray], velocity_scale: float = 1.0,
                  acceleration_scale: float | None = None) -> JointTrajectory:
        """The time-optimal trajectory (TOPP-RA) along a checked ``path``, blended through its corners.

        The rounded corners leave the segments the planner checked, so every sample of the
        timed trajectory off them (beyond 1 mm-rad) is checked, one per ``validity_resolution_rad``
        of joint motion, as the backend will execute it; when one collides, the blend radius is
        halved, and at last the trajectory stops at each corner (exactly on the checked segments).
        """
        with self._computing():
            limits = (self.robot.max_velocity_rad_s, self.robot.max_acceleration_rad_s2)
            radius = self.options.blend_radius_rad if len(path) > 2 else 0.0
            resolution = self.options.planner.validity_resolution_rad
            checked = 0
            for _ in range(max(1, self.options.blend_attempts)):
                if radius <= 0.0:
                    break
                trajectory = time_optimal(path, *limits, velocity_scale=velocity_scale, blend_radius_rad=radius,
                                          acceleration_scale=acceleration_scale)
                samples = off_path_samples(trajectory, path, resolution_rad=resolution)
                checked += len(samples)
                if all(self.world.is_valid(q) for q in samples):
                    self.last_timing = {"blend_radius_rad": radius, "checked_samples": checked}
                    return trajectory
                radius /= 2.0
            self.last_timing = {"blend_radius_rad": 0.0, "checked_samples": checked}
            return time_optimal(path, *limits, velocity_scale=velocity_scale, acceleration_scale=acceleration_scale)

    def plan_to_joints(self, q_start: np.ndarray, q_goal: np.ndarray) -> JointTrajectory:
        """:meth:`plan_to` with the start first (the signature ``perceive`` calls)."""
        return self.plan_to(q_goal, q_start)

    def _finger_extent(self) -> tuple[float, float, float]:
        """(lowest z, highest z, width along tool y) of the finger shapes in the tool frame (m)."""
        lo, hi, width = 0.0, 0.0, 0.0
        for geom in self.arm.collision_model.geometryObjects:
            if "finger" not in geom.name or geom.parentJoint != self.arm.tool_joint_id:
                continue
            half = getattr(geom.geometry, "halfSide", None)
            if half is None:
                continue
            tool_T_geom = self.arm.joint_T_tool.actInv(geom.placement)
            corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
            points = (tool_T_geom.rotation @ corners.T).T + tool_T_geom.translation
            hi = max(hi, float(points[:, 2].max()))
            lo = min(lo, float(points[:, 2].min()))
            width = max(width, float(points[:, 1].max() - points[:, 1].min()))
        return lo, hi, width

    def fingertip_depth_m(self) -> float:
        """How far (m) the finger pads reach past the tool frame along its z axis, from the collision shapes."""
        return self._finger_extent()[1]

    def pad_length_m(self) -> float:
        """Length (m) of the finger pads along the tool z axis."""
        lo, hi, _ = self._finger_extent()
        return hi - lo

    def finger_width_m(self) -> float:
        """Width (m) of a finger pad across the tool y axis."""
        return self._finger_extent()[2]

    def plan_to_pose(self, base_T_tool: Pose, q_start: np.ndarray | None = None) -> JointTrajectory:
        """IK then :meth:`plan_to`; raises IKError or PlanningError with the reason."""
        with self._computing():
            q_start = self.current_q() if q_start is None else np.asarray(q_start, dtype=float)
            goal = self.solve_ik(base_T_tool, q_start).q
            return self.plan_to(goal, q_start)

    def plan_line(self, base_T_goal: Pose, q_start: np.ndarray | None = None, max_speed_m_s: float | None = None,
                  velocity_scale: float | None = None) -> JointTrajectory:
        """A straight tool-frame line from the tool's pose at ``q_start`` to ``base_T_goal``, checked for collisions.

        ``max_speed_m_s`` (tool speed) and ``velocity_scale`` (fraction of the joint limits)
        override the Cartesian options' for this line.
        """
        opts = self.options.cartesian
        max_speed = opts.max_speed_m_s if max_speed_m_s is None else max_speed_m_s
        with self._computing():
            q = self.current_q() if q_start is None else np.asarray(q_start, dtype=float)
            base_T_start = self.arm.forward_kinematics(q)
            distance = float(np.linalg.norm(base_T_goal.translation - base_T_start.translation))
            n = max(1, int(np.ceil(distance / opts.step_m)))
            delta = pin.log6(base_T_start.actInv(base_T_goal))
            path = [q.copy()]
            for k in range(1, n + 1):
                base_T_k = base_T_start * pin.exp6(delta * (k / n))
                try:
                    q_next = self.ik.refine(base_T_k, q)
                except IKError as exc:
                    raise IKError(f"the straight line to the target leaves the arm's workspace at step {k}/{n}: {exc}",
                                  reason="I cannot move my hand straight to it") from None
                if np.max(np.abs(q_next - q)) > opts.max_joint_step_rad:
                    raise PlanningError(f"the straight line needs a joint jump of {np.max(np.abs(q_next - q)):.2f} rad "
                                        f"at step {k}/{n} (a wrist flip)", reason="I cannot move my hand straight to it")
                if not self.world.is_valid(q_next):
                    hit = self.world.describe(q_next)
                    raise PlanningError(f"the straight line hits {hit} at step {k}/{n}",
                                        reason=f"my hand would hit {hit}")
                path.append(q_next)
                q = q_next
            scale = min(opts.velocity_scale if velocity_scale is None else velocity_scale, 1.0)
            trajectory = time_parameterize_curve(path, self.robot.max_velocity_rad_s,
                                                 self.robot.max_acceleration_rad_s2, velocity_scale=scale)
            # Keep the tool below its speed limit along the line (the joint limits alone allow more).
            min_duration = distance / max_speed
            if trajectory.duration_s < min_duration:
                trajectory = time_parameterize_curve(path, self.robot.max_velocity_rad_s,
                                                     self.robot.max_acceleration_rad_s2,
                                                     velocity_scale=scale * trajectory.duration_s / min_duration)
            return trajectory

def obstacle_from(obj: Any) -> Obstacle:
    """An obstacle box from a SceneObject (pose + extent) or a Detection (position, yaw, oriented extent)."""
    if hasattr(obj, "base_T_object"):
        T = np.asarray(obj.base_T_object, dtype=float)
        kind = "cylinder" if getattr(obj, "shape", "box") == "cylinder" else "box"
        ext = tuple(float(v) for v in obj.extent_m)
        size = (ext[0] / 2.0, 0.0, ext[2]) if kind == "cylinder" else ext
        return Obstacle(obj.label, kind, pin.SE3(T[:3, :3], T[:3, 3]), size)
    oriented = np.asarray(getattr(obj, "oriented_extent", np.zeros(3)), dtype=float)
    extent = oriented if np.all(oriented > 0) else np.asarray(obj.extent, dtype=float)
    yaw = float(getattr(obj, "yaw_rad", 0.0)) if np.all(oriented > 0) else 0.0
    c, s = np.cos(yaw), np.sin(yaw)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return Obstacle(obj.label, "box", pin.SE3(R, np.asarray(obj.position, dtype=float)), tuple(float(v) for v in extent))
