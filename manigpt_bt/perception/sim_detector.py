"""A detector for the simulator: labelled boxes from the camera's segmentation buffer.

The simulator knows which object each pixel shows; this detector turns that buffer into what a
real detector reports — boxes from connected components (tiny fragments dropped), and the 3-D
centre and size from the depth image — so everything downstream runs as on the real robot.
A partly occluded object is still reported, with the box of the part that is visible.
"""

from __future__ import annotations

from typing import Any

import cv2
import numpy as np

from manigpt_bt.errors import PerceptionError
from manigpt_bt.perception.detection import Detection
from manigpt_bt.perception.geometry import deproject, object_geometry
from manigpt_bt.robot.backend import CameraFrame


class SimDetector:
    """Detections from a :class:`CameraFrame` with a segmentation buffer (the pybullet backend's).

    ``backend`` supplies the id → label table when a frame does not carry one.

    ``min_area_px``: connected components smaller than this are ignored (an object peeking in at
    a border, a sliver between two others); ``support_z_m``: the table top in the base frame.
    """

    def __init__(self, backend: Any = None, *, min_area_px: int = 40, support_z_m: float = 0.0):
        self.backend = backend
        self.min_area_px = int(min_area_px)
        self.support_z_m = float(support_z_m)

    def detect(self, frame: CameraFrame) -> list[Detection]:
        if frame.segmentation is None:
            raise PerceptionError("SimDetector needs a camera frame with a segmentation buffer (the simulator's); "
                                  "on a real camera use an image detector such as OwlV2Detector",
                                  reason="the camera gives no segmentation")
        labels = frame.labels
        if not labels and self.backend is not None:  # a frame saved without its label table
            labels = self.backend.segmentation_labels()
        seg = frame.segmentation
        detections = []
        for object_id in np.unique(seg):
            if object_id < 0 or int(object_id) not in labels:
                continue
            mask = self._kept_components(seg == object_id)
            if mask is None:
                continue
            geometry = object_geometry(deproject(frame, mask), self.support_z_m)
            if geometry is None:
                continue
            ys, xs = np.nonzero(mask)
            bbox = (int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1)
            detections.append(Detection(
                label=labels[int(object_id)], score=1.0, bbox=bbox, mask=mask, position=geometry.position,
                extent=geometry.extent, yaw_rad=geometry.yaw_rad, oriented_extent=geometry.oriented_extent,
                visible_px=int(mask.sum())))
        detections.sort(key=lambda d: -d.visible_px)
        return detections

    def _kept_components(self, mask: np.ndarray) -> np.ndarray | None:
        """The union of the mask's connected components of at least ``min_area_px`` pixels."""
        count, components, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
        keep = [i for i in range(1, count) if stats[i, cv2.CC_STAT_AREA] >= self.min_area_px]
        if not keep:
            return None
        return np.isin(components, keep)


# -- the runtime factory's entry point (manigpt_bt.runtime.factory, detector "sim") -------------
def detector_from_config(config: Any, backend: Any) -> SimDetector:
    """The segmentation detector of the simulator ``backend`` (it needs the sim backend's frames)."""
    return SimDetector(backend)
