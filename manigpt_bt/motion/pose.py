"""The one pose type of the motion stack, and the few constructors the skills need.

A pose is a :class:`pinocchio.SE3` (rotation 3x3, translation m). Names carry their frames:
``base_T_tool`` maps tool-frame coordinates into the base frame.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

Pose = pin.SE3


def pose_from_xyz_rpy(xyz_m, rpy_rad=(0.0, 0.0, 0.0)) -> Pose:
    """A pose from a position (m) and roll-pitch-yaw angles (rad, fixed axes x, y, z)."""
    return Pose(pin.rpy.rpyToMatrix(*map(float, rpy_rad)), np.asarray(xyz_m, dtype=float))


def top_down_pose(xyz_m, closing_yaw_rad: float) -> Pose:
    """A tool pose pointing straight down (tool z = -base z), fingers closing along ``closing_yaw_rad``.

    The 2F-85's fingers close along the tool x axis; ``closing_yaw_rad`` is that axis's angle
    about base z.
    """
    c, s = math.cos(closing_yaw_rad), math.sin(closing_yaw_rad)
    x_axis = np.array([c, s, 0.0])
    z_axis = np.array([0.0, 0.0, -1.0])
    y_axis = np.cross(z_axis, x_axis)
    return Pose(np.column_stack([x_axis, y_axis, z_axis]), np.asarray(xyz_m, dtype=float))


def side_pose(xyz_m, approach_yaw_rad: float) -> Pose:
    """A tool pose pointing horizontally along ``approach_yaw_rad`` (about base z), fingers closing horizontally."""
    c, s = math.cos(approach_yaw_rad), math.sin(approach_yaw_rad)
    z_axis = np.array([c, s, 0.0])
    x_axis = np.array([-s, c, 0.0])
    y_axis = np.cross(z_axis, x_axis)
    return Pose(np.column_stack([x_axis, y_axis, z_axis]), np.asarray(xyz_m, dtype=float))


def pose_error(a_T_b: Pose, a_T_c: Pose) -> tuple[float, float]:
    """Translation (m) and rotation (rad) between two poses given in the same frame."""
    b_T_c = a_T_b.actInv(a_T_c)
    return float(np.linalg.norm(b_T_c.translation)), float(np.linalg.norm(pin.log3(b_T_c.rotation)))
