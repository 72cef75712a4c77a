"""An open-vocabulary detector for real camera images: OWLv2 through transformers.

The model is queried with the labels of the scene catalogue (or of the knowledge base, or of a
file: ``--detector-labels``) as "a photo of a mug", … and returns scored boxes; each box becomes a :class:`Detection` whose mask is the part of the box that stands above
the table in the depth image, so its 3-D centre and size come out as the simulator's do.

Weights are read from a local folder only (``model_path``, ``--detector-model DIR``); nothing is
downloaded at run time. The work splits into pre-processing (:func:`owl_queries`), the model
(:class:`OwlV2Model`, or a test double of it), and post-processing (:func:`decode_predictions`,
then non-maximum suppression and the 3-D geometry in :meth:`OwlV2Detector._to_detections`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import cv2
import numpy as np

from manigpt_bt.errors import ConfigError, ModelError, UsageError
from manigpt_bt.perception.detection import Detection
from manigpt_bt.perception.geometry import deproject, object_geometry
from manigpt_bt.robot.backend import CameraFrame

if TYPE_CHECKING:
    from manigpt_bt.runtime.config import RuntimeConfig

HOW_TO_GET_WEIGHTS = (
    "on a machine with internet, save an OWLv2 checkpoint such as google/owlv2-base-patch16-ensemble "
    "(Owlv2Processor.from_pretrained(name).save_pretrained(DIR) and Owlv2ForObjectDetection likewise, "
    "or `hf download google/owlv2-base-patch16-ensemble --local-dir DIR`), copy DIR to the robot and pass it "
    "with --detector owlv2 --detector-model DIR (run, daemon, perceive); nothing is downloaded at run time"
)


@dataclass(frozen=True)
class OwlV2Config:
    """Settings of the OWLv2 detector. ``labels`` empty means every catalogue label; ``prompt``
    turns a label into its text query; boxes overlapping a better one by ``nms_iou`` or more are
    dropped, whatever their labels."""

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


#: What a checkpoint folder must hold; each entry is satisfied by any one of its names.
REQUIRED_FILES: tuple[tuple[str, ...], ...] = (
    ("config.json",),
    ("model.safetensors", "model.safetensors.index.json", "pytorch_model.bin", "pytorch_model.bin.index.json"),
    ("processor_config.json", "preprocessor_config.json"),
    ("tokenizer.json", "vocab.json"),
)


def missing_files(path: Path) -> list[str]:
    """The entries of :data:`REQUIRED_FILES` that ``path`` lacks, as "a or b" (all of them when
    ``path`` is not a folder)."""
    return [" or ".join(names) for names in REQUIRED_FILES
            if not path.is_dir() or not any((path / name).is_file() for name in names)]


def weights_problem(path: Path | None) -> str | None:
    """None when ``path`` looks like an OWLv2 checkpoint, else a sentence naming what is missing."""
    if path is None:
        return "the OWLv2 detector has no model folder (--detector-model DIR, or OwlV2Config.model_path)"
    path = Path(path).expanduser()
    if not path.exists():
        return f"no OWLv2 weights at {path}: the folder does not exist"
    missing = missing_files(path)
    if missing:
        return f"no OWLv2 weights at {path}: missing {', '.join(missing)}"
    return None


def import_owlv2_classes() -> tuple[Any, Any]:
    """``(Owlv2Processor, Owlv2ForObjectDetection)`` from transformers, or :class:`ModelError` naming
    what could not be imported."""
    try:
        import transformers
    except ImportError as exc:
        raise ModelError(f"the OWLv2 detector needs the transformers package (pip install 'transformers>=5'): {exc}",
                         reason="the object detector is not installed") from None
    missing = [name for name in ("Owlv2Processor", "Owlv2ForObjectDetection")
               if _getattr_or_none(transformers, name) is None]
    if missing:
        version = getattr(transformers, "__version__", "?")
        where = Path(getattr(transformers, "__file__", None) or "?").parent
        raise ModelError(f"transformers {version} ({where}) has no {' and no '.join(missing)} (OWLv2 needs "
                         f"transformers >= 4.35; this project pins >= 5)", reason="the object detector is not installed")
    return transformers.Owlv2Processor, transformers.Owlv2ForObjectDetection


def _getattr_or_none(module: Any, name: str) -> Any:
    try:
        return getattr(module, name)
    except (AttributeError, ImportError):  # transformers' lazy modules raise ImportError for a missing backend
        return None


def owl_queries(labels: list[str], prompt: str = "a photo of a {}") -> list[str]:
    """The text queries for ``labels``: one per label, in order (query i is label i)."""
    return [prompt.format(label) for label in labels]


def decode_predictions(logits: np.ndarray, pred_boxes: np.ndarray, height_px: int, width_px: int,
                       threshold: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """OWLv2's raw outputs for one image → boxes [x0, y0, x1, y1] px, scores, query indices.

    ``logits`` (P, Q): per predicted box (one per image patch), a logit per text query;
    ``pred_boxes`` (P, 4): centre x, centre y, width, height, normalised to the square the image
    was padded to (OWLv2 pads at the bottom and right, so both axes scale by the longer side).
    A box's score is the sigmoid of its best query's logit, its label that query; boxes scoring
    ``threshold`` or less are dropped (as transformers' post-processing does).
    """
    logits = np.asarray(logits, dtype=np.float64)
    pred_boxes = np.asarray(pred_boxes, dtype=np.float64)
    if logits.ndim != 2 or pred_boxes.shape != (logits.shape[0], 4):
        raise ModelError(f"unexpected OWLv2 output shapes: logits {logits.shape}, boxes {pred_boxes.shape}")
    if logits.shape[1] == 0:
        return np.zeros((0, 4)), np.zeros(0), np.zeros(0, dtype=int)
    label_ids = np.argmax(logits, axis=1)
    scores = 1.0 / (1.0 + np.exp(-logits[np.arange(len(logits)), label_ids]))
    side = float(max(height_px, width_px))
    cx, cy, w, h = pred_boxes.T
    boxes = np.stack([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], axis=1) * side
    keep = scores > threshold
    return boxes[keep], scores[keep], label_ids[keep]


class OwlV2Model:
    """The real model: processor + Owlv2ForObjectDetection loaded from a local folder.

    Called with an RGB image and the text queries, it returns the raw ``(logits (P, Q),
    pred_boxes (P, 4))`` of :func:`decode_predictions`. Tests hand :class:`OwlV2Detector` a double
    with the same call instead.
    """

    def __init__(self, path: Path, device: str = "cpu"):
        problem = weights_problem(path)
        if problem:
            raise ModelError(f"{problem}; {HOW_TO_GET_WEIGHTS}", reason="the object detector has no weights")
        processor_cls, model_cls = import_owlv2_classes()
        import torch

        path = Path(path).expanduser()
        try:
            self.processor = processor_cls.from_pretrained(str(path), local_files_only=True)
            self.model = model_cls.from_pretrained(str(path), local_files_only=True)
        except (OSError, ValueError) as exc:
            raise ModelError(f"cannot load OWLv2 from {path}: {exc}. {HOW_TO_GET_WEIGHTS}",
                             reason="the object detector could not be loaded") from None
        self.model.eval().to(device)
        self.device = device
        self._torch = torch

    def __call__(self, rgb: np.ndarray, queries: list[str]) -> tuple[np.ndarray, np.ndarray]:
        # OWL's text tower has a fixed number of positions (16): every query is padded to it.
        max_tokens = self.model.config.text_config.max_position_embeddings
        inputs = self.processor(text=[queries], images=rgb, return_tensors="pt", padding="max_length",
                                truncation=True, max_length=max_tokens).to(self.device)
        with self._torch.no_grad():
            outputs = self.model(**inputs)
        return outputs.logits[0].float().cpu().numpy(), outputs.pred_boxes[0].float().cpu().numpy()


def load_labels(source: str) -> list[str]:
    """Query labels from ``catalogue`` (the scene catalogue), ``knowledge`` (every object type of
    the knowledge base) or a text file (one label a line; blank lines and ``#`` comments skipped)."""
    if source == "catalogue":
        from manigpt_bt.robot.scenes import load_catalogue

        return load_catalogue().labels()
    if source == "knowledge":
        from manigpt_bt.data.knowledge import load_knowledge

        return sorted(load_knowledge().objects)
    path = Path(source).expanduser()
    if not path.is_file():
        raise UsageError(f"--detector-labels {source!r}: expected catalogue, knowledge or a file of labels "
                         f"(no file at {path})")
    labels = [line.strip() for line in path.read_text(encoding="utf-8").splitlines()]
    labels = [line for line in labels if line and not line.startswith("#")]
    if not labels:
        raise UsageError(f"--detector-labels {path}: the file holds no labels")
    return labels


class OwlV2Detector:
    """OWLv2 boxes + depth → detections in the base frame. Raises :class:`ModelError` when the
    weights or transformers' OWLv2 classes are missing, saying what is missing and where it looked.

    ``model`` replaces the real :class:`OwlV2Model` (a test double: a callable
    ``(rgb, queries) -> (logits, pred_boxes)``); then ``config.model_path`` is not read.
    """

    def __init__(self, config: OwlV2Config, *, support_z_m: float = 0.0, model: Any = None):
        self.config = config
        self.support_z_m = support_z_m
        self.labels = list(config.labels) if config.labels else load_labels("catalogue")
        self.queries = owl_queries(self.labels, config.prompt)
        if model is None:
            problem = weights_problem(config.model_path)
            if problem:
                raise ModelError(f"{problem}; {HOW_TO_GET_WEIGHTS}", reason="the object detector has no weights")
            model = OwlV2Model(Path(config.model_path), config.device)
        self.model = model

    def detect(self, frame: CameraFrame) -> list[Detection]:
        logits, pred_boxes = self.model(frame.rgb, self.queries)
        boxes, scores, label_ids = decode_predictions(logits, pred_boxes, frame.height_px, frame.width_px,
                                                      self.config.score_threshold)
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
    """The detector named ``kind`` (a name of :data:`manigpt_bt.runtime.factory.DETECTORS`).

    Kept for callers from before the registry; new code builds detectors with
    :func:`manigpt_bt.runtime.factory.build_detector`.
    """
    from manigpt_bt.runtime.factory import DETECTORS

    if kind not in DETECTORS:
        raise ConfigError(f"unknown detector {kind!r}; detectors: {', '.join(DETECTORS)}")
    if kind == "owlv2":
        return OwlV2Detector(owlv2 or OwlV2Config())
    return DETECTORS[kind].load().detector_from_config(None, backend)


# -- the runtime factory's entry points (manigpt_bt.runtime.factory, detector "owlv2") ----------
def check_detector_config(config: RuntimeConfig) -> None:
    """Before anything loads: a model folder that holds a checkpoint, labels that can be read,
    transformers installed. Errors (exit status 2) say what is missing and where it looked."""
    import importlib.util

    settings = config.detector_settings
    problem = weights_problem(settings.model_dir)
    if problem:
        raise UsageError(f"--detector owlv2: {problem}; {HOW_TO_GET_WEIGHTS}")
    if importlib.util.find_spec("transformers") is None:
        raise UsageError("--detector owlv2 needs the transformers package (pip install 'transformers>=5')")
    if not 0.0 <= settings.score_threshold <= 1.0:
        raise UsageError(f"--detector-threshold {settings.score_threshold}: expected a score in [0, 1]")
    load_labels(settings.labels)


def detector_from_config(config: RuntimeConfig, backend: Any = None) -> OwlV2Detector:
    """OWLv2 from ``config.detector_settings`` (weights from its ``model_dir``)."""
    settings = config.detector_settings
    return OwlV2Detector(OwlV2Config(model_path=settings.model_dir, score_threshold=settings.score_threshold,
                                     labels=load_labels(settings.labels), device=settings.device))
