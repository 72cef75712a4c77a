"""The arm's kinematic and collision model, loaded once from the URDF with Pinocchio.

Planning and IK work on the seven arm joint angles (rad), ``q``. The URDF may describe the
Gen3's endless joints as ``continuous``, which Pinocchio stores as (cos, sin) pairs (nq = 11,
nv = 7); :meth:`ArmModel.to_pinocchio` maps the seven angles onto that configuration, so no
other module needs to know. Every joint that is not an arm joint (the gripper's) is locked
at its neutral value in a reduced model, so the model's velocity space is exactly the arm's.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from manigpt_bt.config import did_you_mean
from manigpt_bt.errors import ConfigError
from manigpt_bt.motion.pose import Pose


@dataclass(frozen=True)
class JointLimits:
    """Per-joint bounds of the arm (7 values each): positions rad, velocities rad/s, accelerations rad/s²."""

    lower_rad: np.ndarray
    upper_rad: np.ndarray
    max_velocity_rad_s: np.ndarray
    max_acceleration_rad_s2: np.ndarray


class ArmModel:
    """Pinocchio model, data and collision geometry of the arm, reduced to its arm joints.

    Not thread-safe: it owns one ``pin.Data``. Build one per worker thread.
    """

    def __init__(self, urdf_path: str | Path, joint_names: list[str], tool_frame: str,
                 limits: JointLimits, package_dirs: list[str] | None = None,
                 locked_joint_values: dict[str, float] | None = None):
        urdf_path = Path(urdf_path)
        if not urdf_path.is_file():
            raise ConfigError(f"robot description {urdf_path} does not exist")
        dirs = [str(d) for d in (package_dirs or [urdf_path.parent, urdf_path.parent.parent])]
        full, collision, _visual = pin.buildModelsFromUrdf(str(urdf_path), dirs)
        missing = [n for n in joint_names if not full.existJointName(n)]
        if missing:
            known = [n for n in full.names[1:]]
            raise ConfigError(f"joints {missing} are not in {urdf_path.name}; its joints are {known}"
                              f"{did_you_mean(missing[0], known)}")
        arm_ids = {full.getJointId(n) for n in joint_names}
        locked = [j for j in range(1, full.njoints) if j not in arm_ids]
        self.finger_axes: dict[str, tuple[np.ndarray, float]] = {}
        q_ref = pin.neutral(full)
        for name, value in (locked_joint_values or {}).items():
            if full.existJointName(name):
                q_ref[full.joints[full.getJointId(name)].idx_q] = value
        # Each locked prismatic (finger) joint: its geometry names, and the direction (in its parent
        # arm joint's frame) its shapes move per metre of joint travel, found by a finite difference.
        # The collision world slides them to the commanded opening without rebuilding the model.
        full_data = full.createData()
        for j in locked:
            joint = full.joints[j]
            if joint.nq != 1 or not full.existJointName(full.names[j]):
                continue
            q0 = q_ref.copy()
            q1 = q_ref.copy()
            q1[joint.idx_q] += 1e-3
            pin.forwardKinematics(full, full_data, q0)
            at0 = full_data.oMi[full.parents[j]].actInv(full_data.oMi[j]).translation.copy()
            pin.forwardKinematics(full, full_data, q1)
            at1 = full_data.oMi[full.parents[j]].actInv(full_data.oMi[j]).translation.copy()
            axis = (at1 - at0) / 1e-3
            if np.linalg.norm(axis) < 0.5:
                continue  # a revolute joint: nothing slides
            for geom in collision.geometryObjects:
                if geom.parentJoint == j:
                    self.finger_axes[geom.name] = (axis, float(q_ref[joint.idx_q]))
        if locked:
            for name, value in (locked_joint_values or {}).items():
                if full.existJointName(name):
                    q_ref[full.joints[full.getJointId(name)].idx_q] = value
            model, (collision,) = pin.buildReducedModel(full, [collision], locked, q_ref)
        else:
            model = full
        if not model.existFrame(tool_frame):
            frames = [f.name for f in model.frames]
            raise ConfigError(f"tool frame {tool_frame!r} is not in {urdf_path.name}{did_you_mean(tool_frame, frames)}")
        if model.nv != len(joint_names):
            raise ConfigError(f"expected {len(joint_names)} arm joints, the reduced model has {model.nv}")
        self.model = model
        self.data = model.createData()
        self.collision_model = collision
        self.urdf_path = urdf_path
        self.joint_names = list(joint_names)
        self.tool_frame = tool_frame
        self.tool_frame_id = model.getFrameId(tool_frame)
        self.tool_joint_id = model.frames[self.tool_frame_id].parentJoint
        self.joint_T_tool = model.frames[self.tool_frame_id].placement
        self.limits = limits
        self.dof = model.nv
        # Index arrays that map the 7 angles onto Pinocchio's configuration vector (why: see module doc).
        rev_q, rev_a, cos_q, sin_q, cont_a = [], [], [], [], []
        for name in joint_names:
            joint = model.joints[model.getJointId(name)]
            if joint.nq == 2:
                cos_q.append(joint.idx_q)
                sin_q.append(joint.idx_q + 1)
                cont_a.append(joint.idx_v)
            else:
                rev_q.append(joint.idx_q)
                rev_a.append(joint.idx_v)
        self._rev_q, self._rev_a = np.array(rev_q, int), np.array(rev_a, int)
        self._cos_q, self._sin_q, self._cont_a = np.array(cos_q, int), np.array(sin_q, int), np.array(cont_a, int)
        # Angles are indexed by velocity index; joint_names order must match the model's order.
        order = [model.joints[model.getJointId(n)].idx_v for n in joint_names]
        if order != sorted(order):
            raise ConfigError(f"joint names {joint_names} are not in the URDF's chain order")
        self._q_pin = pin.neutral(model)

    @classmethod
    def from_robot_config(cls, robot) -> ArmModel:
        """The arm of a :class:`~manigpt_bt.robot.config.RobotConfig`, fingers locked fully open.

        Open fingers are the widest the hand gets, so a path checked with them stays free
        whatever the gripper does on the way.
        """
        limits = JointLimits(robot.lower_limits_rad, robot.upper_limits_rad,
                             robot.max_velocity_rad_s, robot.max_acceleration_rad_s2)
        half_open = robot.gripper.max_width_m / 2.0
        return cls(robot.urdf, list(robot.arm_joints), robot.tool_frame, limits,
                   locked_joint_values={j: half_open for j in robot.gripper.joints})

    @property
    def continuous_joints(self) -> np.ndarray:
        """Indices (0-based, in the 7 angles) of the endless joints."""
        return self._cont_a.copy()

    def to_pinocchio(self, q: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """Pinocchio configuration for the 7 joint angles ``q`` (rad)."""
        out = self._q_pin.copy() if out is None else out
        out[self._rev_q] = q[self._rev_a]
        if len(self._cont_a):
            a = q[self._cont_a]
            out[self._cos_q] = np.cos(a)
            out[self._sin_q] = np.sin(a)
        return out

    def from_pinocchio(self, q_pin: np.ndarray) -> np.ndarray:
        """The 7 joint angles (rad) of a Pinocchio configuration."""
        q = np.zeros(self.dof)
        q[self._rev_a] = q_pin[self._rev_q]
        q[self._cont_a] = np.arctan2(q_pin[self._sin_q], q_pin[self._cos_q])
        return q

    def forward_kinematics(self, q: np.ndarray, frame: str | None = None) -> Pose:
        """``base_T_frame`` (default: the tool frame) at joint angles ``q`` (rad)."""
        fid = self.tool_frame_id if frame is None else self.frame_id(frame)
        pin.framesForwardKinematics(self.model, self.data, self.to_pinocchio(np.asarray(q, float)))
        return pin.SE3(self.data.oMf[fid])

    def frame_id(self, frame: str) -> int:
        if not self.model.existFrame(frame):
            frames = [f.name for f in self.model.frames]
            raise ConfigError(f"unknown frame {frame!r}{did_you_mean(frame, frames)}")
        return self.model.getFrameId(frame)

    def within_limits(self, q: np.ndarray, tol_rad: float = 1e-9) -> bool:
        return bool(np.all(q >= self.limits.lower_rad - tol_rad) and np.all(q <= self.limits.upper_rad + tol_rad))

    def random_configuration(self, rng: np.random.Generator) -> np.ndarray:
        """Uniform in the joint limits, endless joints drawn in [-pi, pi] (every pose is reachable there)."""
        lo = self.limits.lower_rad.copy()
        hi = self.limits.upper_rad.copy()
        lo[self._cont_a] = np.maximum(lo[self._cont_a], -np.pi)
        hi[self._cont_a] = np.minimum(hi[self._cont_a], np.pi)
        return rng.uniform(lo, hi)

    def reach_m(self) -> float:
        """An upper bound (m) of the distance from :meth:`shoulder_position_m` to the tool frame.

        Triangle inequality: the second joint's offset from the first joint's axis plus the
        lengths of every link after it.
        """
        base_T_j2 = self.model.jointPlacements[1] * self.model.jointPlacements[2]
        lateral = float(np.linalg.norm(base_T_j2.translation[:2]))
        total = sum(float(np.linalg.norm(self.model.jointPlacements[j].translation)) for j in range(3, self.model.njoints))
        return lateral + total + float(np.linalg.norm(self.joint_T_tool.translation))

    def shoulder_position_m(self) -> np.ndarray:
        """The point of the first joint's axis at the second joint's height (m, base frame)."""
        base_T_j2 = self.model.jointPlacements[1] * self.model.jointPlacements[2]
        return np.array([0.0, 0.0, base_T_j2.translation[2]])
