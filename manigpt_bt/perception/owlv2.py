"""An open-vocabulary detector for real camera images: OWLv2 through transformers.

The model is queried with the catalogue's labels ("a photo of a mug", …) and returns scored
boxes; each box becomes a :class:`Detection` whose mask is the part of the box that stands above
the table in the depth image, so its 3-D centre and size come out as the simulator's do.

Weights are read from a local folder only (``model_path``); nothing is downloaded at run time.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from manigpt_bt.errors import ModelError
from manigpt_bt.perception.detection import Detection
from manigpt_bt.perception.geometry import deproject, object_geometry
from manigpt_bt.robot.backend import CameraFrame

HOW_TO_GET_WEIGHTS = (
    "on a machine with internet, save an OWLv2 checkpoint such as google/owlv2-base-patch16-ensemble "
    "(Owlv2Processor.from_pretrained(name).save_pretrained(DIR) and Owlv2ForObjectDetection likewise, "
    "or `hf download google/owlv2-base-patch16-ensemble --local-dir DIR`), copy DIR to the robot and pass it "
    "as the model path (manigpt-bt perceive --detector owlv2 --model-path DIR); nothing is downloaded at run time"
)


@dataclass(frozen=True)
class OwlV2Config:
    """Settings of the OWLv2 detector. ``labels`` empty means every catalogue label."""

    model_path: Path | None = None
    score_threshold: float = 0.2
    nms_iou: float = 0.5
    labels: list[str] = field(default_factory=list)
    prompt: str = "a photo of a {}"
    min_height_above_table_m: float = 0.008
    max_height_above_table_m: float = 0.40
    device: str = "cpu"


def _iou(a: np.ndarray, b: np.ndarray) -> float:
    x0, y0 = max(a[0], b[0]), max(a[1], b[1])
    x1, y1 = min(a[2], b[2]), min(a[3], b[3])
    inter = max(0.0, x1 - x0) * max(0.0, y1 - y0)
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return inter / union if union > 0 else 0.0


class OwlV2Detector:
    """OWLv2 boxes + depth → detections in the base frame. Raises :class:`ModelError` when the
    weights are missing or unreadable, saying how to supply them."""

    def __init__(self, config: OwlV2Config, *, support_z_m: float = 0.0):
        self.config = config
        self.support_z_m = support_z_m
        if config.labels:
            self.labels = list(config.labels)
        else:
            from manigpt_bt.robot.scenes import load_catalogue

            self.labels = load_catalogue().labels()
        path = config.model_path
        if path is None:
            raise ModelError(f"the OWLv2 detector has no model_path: {HOW_TO_GET_WEIGHTS}",
                             reason="the object detector has no weights")
        path = Path(path).expanduser()
        if not path.is_dir() or not (path / "config.json").is_file():
            raise ModelError(f"no OWLv2 weights at {path} (a folder with config.json and the weights is needed): "
                             f"{HOW_TO_GET_WEIGHTS}", reason="the object detector has no weights")
        try:
            import torch
            from transformers import Owlv2ForObjectDetection, Owlv2Processor

            self.processor = Owlv2Processor.from_pretrained(str(path), local_files_only=True)
            self.model = Owlv2ForObjectDetection.from_pretrained(str(path), local_files_only=True)
        except (OSError, ValueError) as exc:
            raise ModelError(f"cannot load OWLv2 from {path}: {exc}. {HOW_TO_GET_WEIGHTS}",
                             reason="the object detector could not be loaded") from None
        self.model.eval().to(config.device)
        self._torch = torch

    def detect(self, frame: CameraFrame) -> list[Detection]:
        cfg = self.config
        queries = [cfg.prompt.format(label) for label in self.labels]
        # OWL's text tower has a fixed number of positions (16): every query is padded to it.
        max_tokens = self.model.config.text_config.max_position_embeddings
        inputs = self.processor(text=[queries], images=frame.rgb, return_tensors="pt", padding="max_length",
                                truncation=True, max_length=max_tokens).to(cfg.device)
        with self._torch.no_grad():
            outputs = self.model(**inputs)
        # OWLv2 pads the image to a square at the bottom and right: boxes come back in that square.
        side = max(frame.height_px, frame.width_px)
        result = self.processor.post_process_grounded_object_detection(
            outputs, threshold=cfg.score_threshold, target_sizes=[(side, side)], text_labels=[self.labels])[0]
        boxes = result["boxes"].cpu().numpy()
        scores = result["scores"].cpu().numpy()
        label_ids = result["labels"].cpu().numpy()
        return self._to_detections(frame, boxes, scores, label_ids)

    def _to_detections(self, frame: CameraFrame, boxes: np.ndarray, scores: np.ndarray,
                       label_ids: np.ndarray) -> list[Detection]:
        """Non-maximum suppression across labels, then the 3-D geometry of each kept box."""
        order = np.argsort(-scores)
        kept: list[int] = []
        for i in order:
            if all(_iou(boxes[i], boxes[j]) < self.config.nms_iou for j in kept):
                kept.append(int(i))
        above = self._above_table(frame)
        detections = []
        for i in kept:
            x0, y0, x1, y1 = np.clip(np.round(boxes[i]), 0, [frame.width_px, frame.height_px] * 2).astype(int)
            if x1 <= x0 or y1 <= y0:
                continue
            mask = np.zeros_like(above)
            mask[y0:y1, x0:x1] = above[y0:y1, x0:x1]
            mask = _largest_component(mask)
            geometry = object_geometry(deproject(frame, mask), self.support_z_m) if mask is not None else None
            if geometry is None:
                continue
            detections.append(Detection(
                label=self.labels[int(label_ids[i])], score=float(scores[i]), bbox=(int(x0), int(y0), int(x1), int(y1)),
                mask=mask, position=geometry.position, extent=geometry.extent, yaw_rad=geometry.yaw_rad,
                oriented_extent=geometry.oriented_extent, visible_px=int(mask.sum())))
        return detections

    def _above_table(self, frame: CameraFrame) -> np.ndarray:
        """Pixels whose depth puts them on something standing on the table: above the top by the
        minimum margin, and below the maximum (the gripper and arm in view are higher)."""
        everything = frame.depth > 0
        heights = np.full(frame.depth.shape, -np.inf)
        heights[everything] = deproject(frame, everything)[:, 2] - self.support_z_m
        return (heights > self.config.min_height_above_table_m) & (heights < self.config.max_height_above_table_m)


def _largest_component(mask: np.ndarray) -> np.ndarray | None:
    count, components, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    if count <= 1:
        return None
    best = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    return components == best


def make_detector(kind: str, backend: Any = None, owlv2: OwlV2Config | None = None) -> Any:
    """The detector named ``kind``: ``sim`` (segmentation) or ``owlv2`` (weights from ``owlv2.model_path``)."""
    if kind == "sim":
        from manigpt_bt.perception.sim_detector import SimDetector

        return SimDetector(backend)
    if kind == "owlv2":
        return OwlV2Detector(owlv2 or OwlV2Config())
    from manigpt_bt.errors import ConfigError

    raise ConfigError(f"unknown detector {kind!r}; detectors: sim, owlv2")
