"""The robot's settings (``robot.yaml``, shipped in manigpt_bt/assets/robots/kinova_gen3/) as typed dataclasses.

:func:`load_robot_config` reads the YAML, resolves the URDF next to it, takes the joint position
limits from the URDF (one source of truth for them) and checks that every named pose has one
value per arm joint within those limits. Every error says ``file:line:col``.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from manigpt_bt import resources
from manigpt_bt.config import PosDict, did_you_mean, from_mapping, load_yaml
from manigpt_bt.errors import ConfigError

#: The robot settings used when no path is given.
DEFAULT_ROBOT_YAML = resources.robot_yaml()


@dataclass(frozen=True)
class LimitsConfig:
    """Planning limits per arm joint (rad/s, rad/s²) and the Cartesian speed limit (m/s)."""

    max_velocity_rad_s: list[float]
    max_acceleration_rad_s2: list[float]
    max_cartesian_speed_m_s: float = 0.5


@dataclass(frozen=True)
class GripperConfig:
    """A parallel gripper: two finger joints, each at half the opening width (m).

    ``force_n`` is the grip force, ``speed_m_s`` the closing speed of the opening; the pads'
    friction, torsional (spinning) friction and soft-contact stiffness (N/m) and damping (N·s/m) are the simulator's. Along the
    approach axis the tool frame lies ``tool_past_palm_m`` past the palm and the pad tips
    ``pad_tip_past_tool_m`` past the tool frame (for choosing grasp heights).
    """

    joints: list[str]
    stroke_m: tuple[float, float] = (0.0, 0.085)
    speed_m_s: float = 0.15
    force_n: float = 100.0
    pad_friction: float = 1.2
    pad_spinning_friction: float = 0.03
    pad_stiffness_n_m: float = 100000.0
    pad_damping_n_s_m: float = 2000.0
    tool_past_palm_m: float = 0.035
    pad_tip_past_tool_m: float = 0.0175

    @property
    def max_width_m(self) -> float:
        return self.stroke_m[1]


@dataclass(frozen=True)
class CameraConfig:
    """The wrist camera: a pinhole in frame ``frame`` (optical convention: z forward, x right, y down)."""

    frame: str
    width_px: int = 640
    height_px: int = 480
    horizontal_fov_deg: float = 65.0
    near_m: float = 0.03
    far_m: float = 3.0
    depth_noise_m: float = 0.0

    @property
    def fx_px(self) -> float:
        return (self.width_px / 2.0) / math.tan(math.radians(self.horizontal_fov_deg) / 2.0)

    @property
    def vertical_fov_deg(self) -> float:
        return math.degrees(2.0 * math.atan((self.height_px / 2.0) / self.fx_px))

    def intrinsics(self) -> np.ndarray:
        """The 3×3 pinhole matrix K (px), square pixels, principal point at the image centre."""
        f = self.fx_px
        return np.array([[f, 0.0, self.width_px / 2.0], [0.0, f, self.height_px / 2.0], [0.0, 0.0, 1.0]])


@dataclass(frozen=True)
class MountConfig:
    """Where base_link sits in the world (m, rad): the simulator's world has the floor at z = 0."""

    world_xyz_m: tuple[float, float, float] = (0.0, 0.0, 0.75)
    world_yaw_rad: float = 0.0

    def world_T_base(self) -> np.ndarray:
        c, s = math.cos(self.world_yaw_rad), math.sin(self.world_yaw_rad)
        out = np.eye(4)
        out[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
        out[:3, 3] = self.world_xyz_m
        return out


@dataclass(frozen=True)
class TableConfig:
    """The table in front of the robot, in the base frame; its top surface is at base z = 0."""

    center_xy_m: tuple[float, float] = (0.45, 0.0)
    size_xy_m: tuple[float, float] = (1.2, 1.2)
    thickness_m: float = 0.04
    height_m: float = 0.75
    friction: float = 0.6
    rgba: tuple[float, float, float, float] = (0.62, 0.47, 0.32, 1.0)


@dataclass(frozen=True)
class WorkspaceConfig:
    """The area (base frame, m) where scenes place object centres, and the gap kept between objects."""

    x_range_m: tuple[float, float] = (0.33, 0.63)
    y_range_m: tuple[float, float] = (-0.24, 0.24)
    min_gap_m: float = 0.02


@dataclass(frozen=True)
class RobotConfig:
    """Everything the rest of the project needs to know about the arm.

    ``lower_rad``/``upper_rad`` are the arm joints' position limits read from the URDF.
    """

    name: str
    urdf: Path
    base_frame: str
    tool_frame: str
    end_effector_frame: str
    arm_joints: list[str]
    limits: LimitsConfig
    named_poses: dict[str, list[float]]
    gripper: GripperConfig
    camera: CameraConfig
    mount: MountConfig = field(default_factory=MountConfig)
    table: TableConfig = field(default_factory=TableConfig)
    workspace: WorkspaceConfig = field(default_factory=WorkspaceConfig)
    # Filled in by load_robot_config, not read from the YAML.
    lower_rad: tuple[float, ...] = field(default=(), init=False)
    upper_rad: tuple[float, ...] = field(default=(), init=False)
    source: Path | None = field(default=None, init=False)

    @property
    def dof(self) -> int:
        return len(self.arm_joints)

    @property
    def max_velocity_rad_s(self) -> np.ndarray:
        return np.asarray(self.limits.max_velocity_rad_s, dtype=float)

    @property
    def max_acceleration_rad_s2(self) -> np.ndarray:
        return np.asarray(self.limits.max_acceleration_rad_s2, dtype=float)

    @property
    def lower_limits_rad(self) -> np.ndarray:
        return np.asarray(self.lower_rad, dtype=float)

    @property
    def upper_limits_rad(self) -> np.ndarray:
        return np.asarray(self.upper_rad, dtype=float)

    def pose(self, name: str) -> np.ndarray:
        """A named joint configuration (rad), e.g. ``pose("home")``."""
        try:
            return np.asarray(self.named_poses[name], dtype=float)
        except KeyError:
            raise ConfigError(f"no named pose {name!r}{did_you_mean(name, self.named_poses)}; "
                              f"known poses: {', '.join(sorted(self.named_poses))}") from None


def _urdf_limits(urdf: Path, joints: list[str], where: str) -> tuple[tuple[float, ...], tuple[float, ...], set[str]]:
    """(lower, upper) of ``joints`` and the set of all link names, from the URDF."""
    try:
        root = ET.parse(urdf).getroot()
    except FileNotFoundError:
        raise ConfigError(f"URDF not found: {urdf}", where=where) from None
    except ET.ParseError as exc:
        raise ConfigError(f"URDF {urdf} is not valid XML: {exc}", where=where) from None
    by_name = {j.get("name"): j for j in root.iter("joint")}
    links = {link.get("name") for link in root.iter("link")}
    lower, upper = [], []
    for name in joints:
        joint = by_name.get(name)
        if joint is None:
            raise ConfigError(f"joint {name!r} is not in {urdf.name}{did_you_mean(name, by_name)}", where=where)
        limit = joint.find("limit")
        if limit is None or limit.get("lower") is None or limit.get("upper") is None:
            raise ConfigError(f"joint {name!r} in {urdf.name} has no position limits", where=where)
        lower.append(float(limit.get("lower")))
        upper.append(float(limit.get("upper")))
    return tuple(lower), tuple(upper), links


def load_robot_config(path: str | Path | None = None) -> RobotConfig:
    """Load and check a robot settings file (default: the shipped ``robot.yaml``)."""
    path = Path(path) if path is not None else DEFAULT_ROBOT_YAML
    data = load_yaml(path)
    if not isinstance(data, PosDict):
        raise ConfigError(f"{path}: expected a mapping of robot settings", where=f"{path}:1:1")
    cfg = from_mapping(RobotConfig, data, name=path.name)
    urdf = cfg.urdf if cfg.urdf.is_absolute() else (path.parent / cfg.urdf).resolve()
    lower, upper, links = _urdf_limits(urdf, cfg.arm_joints, data.where("urdf"))
    _urdf_limits(urdf, cfg.gripper.joints, data.where("gripper"))
    for key in ("base_frame", "tool_frame", "end_effector_frame"):
        if getattr(cfg, key) not in links:
            raise ConfigError(f"{key} {getattr(cfg, key)!r} is not a link of {urdf.name}", where=data.where(key))
    if cfg.camera.frame not in links:
        raise ConfigError(f"camera frame {cfg.camera.frame!r} is not a link of {urdf.name}"
                          f"{did_you_mean(cfg.camera.frame, links)}", where=data.where("camera"))
    for key in ("max_velocity_rad_s", "max_acceleration_rad_s2"):
        values = getattr(cfg.limits, key)
        if len(values) != cfg.dof or any(v <= 0 for v in values):
            raise ConfigError(f"limits.{key} needs {cfg.dof} positive values, got {values}",
                              where=data["limits"].where(key))
    poses = data["named_poses"]
    for name, q in cfg.named_poses.items():
        if len(q) != cfg.dof:
            raise ConfigError(f"named pose {name!r} has {len(q)} values, the arm has {cfg.dof} joints",
                              where=poses.where(name))
        for i, value in enumerate(q):
            if not lower[i] <= value <= upper[i]:
                raise ConfigError(f"named pose {name!r}: {cfg.arm_joints[i]} = {value} rad is outside "
                                  f"[{lower[i]}, {upper[i]}]", where=poses.where(name))
    lo_w, hi_w = cfg.gripper.stroke_m
    if not 0.0 <= lo_w < hi_w:
        raise ConfigError(f"gripper.stroke_m must be [min, max] with 0 <= min < max, got {cfg.gripper.stroke_m}",
                          where=data["gripper"].where("stroke_m") if "stroke_m" in data["gripper"] else data.where("gripper"))
    for key in ("x_range_m", "y_range_m"):
        lo_r, hi_r = getattr(cfg.workspace, key)
        if lo_r >= hi_r:
            raise ConfigError(f"workspace.{key} must be [low, high] with low < high, got [{lo_r}, {hi_r}]",
                              where=data.where("workspace"))
    # The dataclass is frozen for its users; the loader completes it once, here.
    for name, value in (("urdf", urdf), ("lower_rad", lower), ("upper_rad", upper), ("source", path)):
        object.__setattr__(cfg, name, value)
    return cfg
