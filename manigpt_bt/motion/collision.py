"""Collision checking of arm configurations: self-collision and the table and objects around it.

Pinocchio + coal on the URDF's simple collision shapes (boxes, cylinders, spheres, capsules),
with the environment as boxes and cylinders fixed to the base frame. One check runs forward
kinematics and the narrow phase of every active pair in C++, a few tens of microseconds,
which is what lets the planner check thousands of states per query (docs/motion.md compares
this against pybullet).

Self-collision pairs follow MoveIt's setup-assistant rule: links adjacent in the chain, and
pairs found touching in almost every random configuration (their shapes overlap by
construction), are never checked; every other pair is.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterable, Iterator
from dataclasses import dataclass

import coal
import numpy as np
import pinocchio as pin

from manigpt_bt.errors import ConfigError
from manigpt_bt.motion.kinematics import ArmModel
from manigpt_bt.motion.pose import Pose


@dataclass(frozen=True)
class Obstacle:
    """A simple shape fixed in the base frame: ``kind`` "box" (size_m = dx, dy, dz) or "cylinder" (radius, -, height)."""

    name: str
    kind: str
    base_T_obstacle: Pose
    size_m: tuple[float, float, float]
    padding_m: float | None = None  # None: the world's obstacle_padding_m


@dataclass(frozen=True)
class CollisionOptions:
    """Margins of :class:`CollisionWorld`; lengths in m."""

    obstacle_padding_m: float = 0.01  # grows every obstacle: a margin for perception error and path discretisation
    always_colliding_fraction: float = 0.95  # self pairs touching in more of the random samples than this are skipped
    self_pair_samples: int = 400  # random configurations used to find those pairs


class CollisionWorld:
    """The arm's collision geometry plus fixed obstacles, checked together by :meth:`is_valid`.

    Not thread-safe (it owns Pinocchio data); the motion facade serialises access.
    """

    def __init__(self, arm: ArmModel, options: CollisionOptions | None = None, seed: int = 0):
        self.arm = arm
        self.options = options or CollisionOptions()
        self._robot_geoms = [g.copy() for g in arm.collision_model.geometryObjects]
        if not self._robot_geoms:
            raise ConfigError(f"{arm.urdf_path.name} has no collision geometry; the planner needs simple shapes")
        self._obstacles: dict[str, Obstacle] = {}
        self._attached: dict[str, tuple[Pose, tuple[float, float, float]]] = {}
        self._allowed: set[str] = set()
        self._padding_override: float | None = None
        self._skip_self = self._find_skipped_self_pairs(seed)
        self._q_pin = arm.to_pinocchio(np.zeros(arm.dof))
        self._rebuild()

    # -- the world ---------------------------------------------------------------------------
    def set_obstacles(self, obstacles: Iterable[Obstacle]) -> None:
        """Replace every obstacle."""
        self._obstacles = {o.name: o for o in obstacles}
        self._rebuild()

    def add_obstacle(self, obstacle: Obstacle) -> None:
        self._obstacles[obstacle.name] = obstacle
        self._rebuild()

    def remove_obstacle(self, name: str) -> None:
        self._obstacles.pop(name, None)
        self._rebuild()

    @property
    def obstacles(self) -> list[Obstacle]:
        return list(self._obstacles.values())

    def attach(self, name: str, tool_T_object: Pose, size_m: tuple[float, float, float]) -> None:
        """Carry a box of ``size_m`` with the tool (a held object); it is checked against the obstacles."""
        self._attached[name] = (tool_T_object, tuple(float(s) for s in size_m))
        self._rebuild()

    def set_finger_opening(self, width_m: float) -> None:
        """Put the finger shapes at opening ``width_m`` (m; each finger at half of it), as the gripper is commanded.

        The arm model locks the fingers fully open; a gripper pre-shaped narrower fits between
        neighbouring objects, and the world should know it.
        """
        self._robot_geoms = [g.copy() for g in self.arm.collision_model.geometryObjects]
        for geom in self._robot_geoms:
            if geom.name in self.arm.finger_axes:
                axis, locked = self.arm.finger_axes[geom.name]
                shift = pin.SE3(np.eye(3), axis * (width_m / 2.0 - locked))
                geom.placement = shift * geom.placement
        self._rebuild()

    def detach_all(self) -> None:
        self._attached.clear()
        self._rebuild()

    @contextlib.contextmanager
    def allowing(self, names: Iterable[str]) -> Iterator[None]:
        """Within the block, contacts with the named obstacles are allowed (the object being grasped)."""
        previous = self._allowed
        self._allowed = set(previous) | set(names)
        self._rebuild()
        try:
            yield
        finally:
            self._allowed = previous
            self._rebuild()

    @contextlib.contextmanager
    def padded(self, padding_m: float) -> Iterator[None]:
        """Within the block, objects (not obstacles with their own padding, like the table) are padded by ``padding_m``.

        The default padding covers the planner's coarse edge checks; a straight approach checked
        every centimetre, or a single grasp pose, needs only a small margin.
        """
        previous = self._padding_override
        self._padding_override = padding_m
        self._rebuild()
        try:
            yield
        finally:
            self._padding_override = previous
            self._rebuild()

    # -- checks ------------------------------------------------------------------------------
    def is_valid(self, q: np.ndarray) -> bool:
        """True when ``q`` (rad) is within the joint limits and collides with nothing."""
        if not self.arm.within_limits(q):
            return False
        return self.is_collision_free(q)

    def is_collision_free(self, q: np.ndarray) -> bool:
        """:meth:`is_valid` without the limit check, for callers that keep ``q`` in bounds (the planner)."""
        self.arm.to_pinocchio(q, out=self._q_pin)
        return not pin.computeCollisions(self.arm.model, self.arm.data, self._broadphase, self._q_pin, True)

    def colliding_pairs(self, q: np.ndarray) -> list[tuple[str, str]]:
        """Names of every colliding pair at ``q`` (for messages and tests; slower than :meth:`is_valid`)."""
        self.arm.to_pinocchio(q, out=self._q_pin)
        pin.computeCollisions(self.arm.model, self.arm.data, self.geom_model, self.geom_data, self._q_pin, False)
        out = []
        for k, pair in enumerate(self.geom_model.collisionPairs):
            if self.geom_data.collisionResults[k].isCollision():
                a = self.geom_model.geometryObjects[pair.first].name
                b = self.geom_model.geometryObjects[pair.second].name
                out.append((_owner(a), _owner(b)))
        return out

    def colliding_obstacles(self, q: np.ndarray) -> tuple[list[str], bool]:
        """(names of the obstacles ``q`` touches, whether it also collides with itself or a held object)."""
        names, other = [], False
        for a, b in self.colliding_pairs(q):
            hit = [n for n in (a, b) if n in self._obstacles]
            if hit:
                names.extend(n for n in hit if n not in names)
            else:
                other = True
        return names, other

    def describe(self, q: np.ndarray) -> str:
        """A short phrase naming what ``q`` hits ("the table", "itself")."""
        pairs = self.colliding_pairs(q)
        if not pairs:
            return "nothing"
        names = []
        for a, b in pairs:
            for n in (a, b):
                if n in self._obstacles and n not in names:
                    names.append(n)
        if names:
            return "the " + ", the ".join(names)
        return "itself"

    # -- construction ------------------------------------------------------------------------
    def _robot_links(self) -> list[str]:
        return [g.name for g in self._robot_geoms]

    def _find_skipped_self_pairs(self, seed: int) -> set[tuple[str, str]]:
        model = self.arm.model
        geoms = self._robot_geoms
        gm = pin.GeometryModel()
        for g in geoms:
            gm.addGeometryObject(g.copy())
        # Every pair, explicitly: Pinocchio's addAllCollisionPairs leaves out shapes on one joint,
        # and the rebuild below must know about those too.
        for i in range(len(geoms)):
            for j in range(i + 1, len(geoms)):
                gm.addCollisionPair(pin.CollisionPair(i, j))
        skip: set[tuple[str, str]] = set()
        # Links on the same or on adjacent joints always touch at their shared joint.
        for pair in gm.collisionPairs:
            ja, jb = geoms[pair.first].parentJoint, geoms[pair.second].parentJoint
            if ja == jb or model.parents[ja] == jb or model.parents[jb] == ja:
                skip.add(_key(geoms[pair.first].name, geoms[pair.second].name))
        gd = pin.GeometryData(gm)
        rng = np.random.default_rng(seed)
        counts = np.zeros(len(gm.collisionPairs))
        n = self.options.self_pair_samples
        data = model.createData()
        for _ in range(n):
            q = self.arm.to_pinocchio(self.arm.random_configuration(rng))
            pin.computeCollisions(model, data, gm, gd, q, False)
            counts += [r.isCollision() for r in gd.collisionResults]
        for k, pair in enumerate(gm.collisionPairs):
            if counts[k] > self.options.always_colliding_fraction * n:
                skip.add(_key(geoms[pair.first].name, geoms[pair.second].name))
        return skip

    def _rebuild(self) -> None:
        gm = pin.GeometryModel()
        robot_ids = [gm.addGeometryObject(g.copy()) for g in self._robot_geoms]
        pad = self.options.obstacle_padding_m if self._padding_override is None else self._padding_override
        obstacle_ids = []
        for ob in self._obstacles.values():
            if ob.name in self._allowed:
                continue
            obstacle_ids.append(gm.addGeometryObject(_obstacle_geometry(ob, pad if ob.padding_m is None else ob.padding_m)))
        attached_ids = []
        for name, (tool_T_object, size) in self._attached.items():
            geom = pin.GeometryObject(f"attached:{name}", self.arm.tool_joint_id,
                                      self.arm.joint_T_tool * tool_T_object, coal.Box(*size))
            attached_ids.append(gm.addGeometryObject(geom))
        names = [g.name for g in gm.geometryObjects]
        for i, a in enumerate(robot_ids):
            for b in robot_ids[i + 1:]:
                if _key(names[a], names[b]) not in self._skip_self:
                    gm.addCollisionPair(pin.CollisionPair(a, b))
            for b in obstacle_ids:
                # The base link stands on the table: that contact is the mounting, not a collision.
                if gm.geometryObjects[a].parentJoint == 0:
                    continue
                gm.addCollisionPair(pin.CollisionPair(a, b))
        for a in attached_ids:
            for b in obstacle_ids:
                gm.addCollisionPair(pin.CollisionPair(a, b))
            # A held object must not swing into the arm's upper links either.
            for b in robot_ids:
                j = gm.geometryObjects[b].parentJoint
                if j != 0 and j < self.arm.tool_joint_id - 2:
                    gm.addCollisionPair(pin.CollisionPair(a, b))
        self.geom_model = gm
        self.geom_data = pin.GeometryData(gm)
        # A dynamic AABB tree culls the pairs whose boxes are apart before any narrow phase:
        # about three times faster than testing all pairs once the table holds a few objects.
        self._broadphase = pin.BroadPhaseManager_DynamicAABBTreeCollisionManager(self.arm.model, gm, self.geom_data)


def _key(a: str, b: str) -> tuple[str, str]:
    return (a, b) if a < b else (b, a)


def _owner(geometry_name: str) -> str:
    # Pinocchio names URDF collision geometry "<link>_<index>"; obstacles keep their own names.
    head, _, tail = geometry_name.rpartition("_")
    return head if tail.isdigit() and head else geometry_name


def _obstacle_geometry(ob: Obstacle, pad: float) -> pin.GeometryObject:
    sx, sy, sz = ob.size_m
    if ob.kind == "box":
        shape = coal.Box(sx + 2 * pad, sy + 2 * pad, sz + 2 * pad)
    elif ob.kind == "cylinder":
        shape = coal.Cylinder(sx + pad, sz + 2 * pad)
    else:
        raise ConfigError(f"obstacle {ob.name!r} has kind {ob.kind!r}; valid kinds are 'box' and 'cylinder'")
    return pin.GeometryObject(ob.name, 0, pin.SE3(ob.base_T_obstacle), shape)
