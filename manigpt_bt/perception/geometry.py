"""From pixels to the base frame: depth deprojection and an object's centre and size from its mask."""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from manigpt_bt.robot.backend import CameraFrame


def deproject(frame: CameraFrame, mask: np.ndarray) -> np.ndarray:
    """Base-frame points (N, 3) m of the ``mask`` pixels that have a depth return.

    Pixel (u, v) spans [u, u + 1) × [v, v + 1); its ray goes through its centre.
    """
    v, u = np.nonzero(mask & (frame.depth > 0))
    z = frame.depth[v, u].astype(np.float64)
    K = frame.K
    x = (u + 0.5 - K[0, 2]) / K[0, 0] * z
    y = (v + 0.5 - K[1, 2]) / K[1, 1] * z
    camera_points = np.stack([x, y, z], axis=1)
    R, t = frame.base_T_camera[:3, :3], frame.base_T_camera[:3, 3]
    return camera_points @ R.T + t


@dataclass(frozen=True)
class ObjectGeometry:
    """Centre (m, base frame), axis-aligned extent (m), footprint yaw (rad) and oriented extent (m)."""

    position: np.ndarray
    extent: np.ndarray
    yaw_rad: float
    oriented_extent: np.ndarray


def object_geometry(points: np.ndarray, support_z_m: float = 0.0, *, trim: float = 0.01,
                    resting_within_m: float = 0.35) -> ObjectGeometry | None:
    """The object's centre and size from its visible surface points (base frame).

    The camera sees the top and at most some sides, never the bottom; right under a downward
    camera it sees the top alone. So an object whose lowest visible point is within
    ``resting_within_m`` of the support plane ``support_z_m`` is taken to stand on it, its height
    running from the support to its top (objects stacked on others are not told apart).
    ``trim`` drops that fraction of extreme points per side against depth outliers at silhouette
    edges. None for fewer than 10 points.
    """
    if len(points) < 10:
        return None
    lo = np.quantile(points, trim, axis=0)
    hi = np.quantile(points, 1.0 - trim, axis=0)
    inliers = points[np.all((points >= lo - 1e-9) & (points <= hi + 1e-9), axis=1)]
    z_top = float(hi[2])
    z_low = float(lo[2])
    z_bottom = support_z_m if z_low - support_z_m < resting_within_m else z_low
    (cx, cy), (w, h), angle_deg = cv2.minAreaRect(inliers[:, :2].astype(np.float32))
    yaw = math.radians(angle_deg)
    if w < h:  # make the first side the long one
        w, h = h, w
        yaw += math.pi / 2
    yaw = (yaw + math.pi / 2) % math.pi - math.pi / 2  # a rectangle's long axis is defined modulo π
    height = max(z_top - z_bottom, 1e-3)
    position = np.array([cx, cy, z_bottom + height / 2.0])
    extent = np.array([hi[0] - lo[0], hi[1] - lo[1], height])
    return ObjectGeometry(position, extent, yaw, np.array([w, h, height]))
