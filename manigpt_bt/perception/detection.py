"""The one detection type every detector returns, and the detector protocol."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from manigpt_bt.robot.backend import CameraFrame


@dataclass
class Detection:
    """One object seen by the camera.

    ``bbox`` [x0, y0, x1, y1] px (x1, y1 exclusive) of the visible part; ``mask`` (H, W) bool;
    ``position`` [x, y, z] m of the object's centre in the base frame; ``extent`` [dx, dy, dz] m
    its axis-aligned size in the base frame. ``yaw_rad`` and ``oriented_extent`` [long, short, dz]
    describe the footprint's best-fit rectangle: its long side points along ``yaw_rad`` about base z
    (what a grasp closes across is the short side). ``visible_px`` counts the mask's pixels.
    """

    label: str
    score: float
    bbox: tuple[int, int, int, int]
    mask: np.ndarray | None
    position: np.ndarray
    extent: np.ndarray
    yaw_rad: float = 0.0
    oriented_extent: np.ndarray = field(default_factory=lambda: np.zeros(3))
    visible_px: int = 0

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready summary (no mask), units in the key names."""
        return {
            "label": self.label,
            "score": round(float(self.score), 4),
            "bbox_px": [int(v) for v in self.bbox],
            "position_m": [round(float(v), 4) for v in self.position],
            "extent_m": [round(float(v), 4) for v in self.extent],
            "yaw_rad": round(float(self.yaw_rad), 4),
            "oriented_extent_m": [round(float(v), 4) for v in self.oriented_extent],
            "visible_px": int(self.visible_px),
        }


@runtime_checkable
class Detector(Protocol):
    """Anything that turns a camera frame into detections."""

    def detect(self, frame: CameraFrame) -> list[Detection]:
        """Detections in ``frame``, best first."""
