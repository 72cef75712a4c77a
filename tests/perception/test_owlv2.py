"""The OWLv2 adapter.

Pre- and post-processing (queries from the labels; raw boxes → pixel boxes → masks → base-frame
positions) on :class:`OwlV2ModelDouble`, a test double of the model that returns raw outputs it
is given, on a synthetic camera frame; clear errors when the weights or transformers' OWLv2
classes are missing; and the whole path through transformers on a randomly initialised tiny
OWLv2 (a test double for real weights, which are not on this machine).
"""

from __future__ import annotations

import json
import sys
import types

import numpy as np
import pytest

from manigpt_bt.errors import ConfigError, ModelError, UsageError
from manigpt_bt.perception.owlv2 import (
    OwlV2Config,
    OwlV2Detector,
    OwlV2Model,
    decode_predictions,
    import_owlv2_classes,
    load_labels,
    make_detector,
    owl_queries,
)
from manigpt_bt.perception.sim_detector import SimDetector
from manigpt_bt.robot.backend import CameraFrame

LABELS = ["mug", "apple", "banana"]

# A synthetic wrist frame: 640 x 480, the camera 0.66 m above the table looking straight down
# (optical z along base -z), the table at base z = 0, one 10 cm tall block under pixels
# u 300..379, v 200..279.
H, W, FX, CAMERA_HEIGHT_M, BLOCK_HEIGHT_M = 480, 640, 500.0, 0.66, 0.10
BLOCK_PX = (300, 200, 380, 280)  # x0, y0, x1, y1 (exclusive)


def synthetic_frame() -> CameraFrame:
    depth = np.full((H, W), CAMERA_HEIGHT_M, dtype=np.float32)
    x0, y0, x1, y1 = BLOCK_PX
    depth[y0:y1, x0:x1] = CAMERA_HEIGHT_M - BLOCK_HEIGHT_M
    K = np.array([[FX, 0.0, W / 2], [0.0, FX, H / 2], [0.0, 0.0, 1.0]])
    base_T_camera = np.eye(4)
    base_T_camera[:3, :3] = [[0, -1, 0], [-1, 0, 0], [0, 0, -1]]
    base_T_camera[:3, 3] = [0.4, 0.0, CAMERA_HEIGHT_M]
    return CameraFrame(rgb=np.zeros((H, W, 3), np.uint8), depth=depth, K=K, base_T_camera=base_T_camera)


def normalised_box(x0, y0, x1, y1, side=max(H, W)):
    """[cx, cy, w, h] in the padded square, as OWLv2 predicts it."""
    return [(x0 + x1) / 2 / side, (y0 + y1) / 2 / side, (x1 - x0) / side, (y1 - y0) / side]


class OwlV2ModelDouble:
    """A test double of :class:`OwlV2Model`: records each call, returns the raw outputs it holds."""

    def __init__(self, logits, pred_boxes):
        self.logits = np.asarray(logits, dtype=np.float32)
        self.pred_boxes = np.asarray(pred_boxes, dtype=np.float32)
        self.calls: list[tuple[tuple, list[str]]] = []

    def __call__(self, rgb, queries):
        self.calls.append((rgb.shape, list(queries)))
        return self.logits, self.pred_boxes


def logit(p: float) -> float:
    return float(np.log(p / (1 - p)))


# -- pre-processing ---------------------------------------------------------------------------
def test_queries_are_the_labels_in_the_prompt_in_label_order():
    assert owl_queries(LABELS) == ["a photo of a mug", "a photo of a apple", "a photo of a banana"]
    model = OwlV2ModelDouble(np.zeros((0, 3)), np.zeros((0, 4)))
    detector = OwlV2Detector(OwlV2Config(labels=LABELS, prompt="an image of a {}"), model=model)
    assert detector.detect(synthetic_frame()) == []
    assert model.calls == [((H, W, 3), ["an image of a mug", "an image of a apple", "an image of a banana"])]


def test_labels_come_from_the_catalogue_the_knowledge_base_or_a_file(tmp_path):
    from manigpt_bt.robot.scenes import load_catalogue

    assert load_labels("catalogue") == load_catalogue().labels()
    assert OwlV2Detector(OwlV2Config(), model=OwlV2ModelDouble(np.zeros((0, 72)), np.zeros((0, 4)))).labels \
        == load_catalogue().labels()
    knowledge = load_labels("knowledge")
    assert len(knowledge) > len(load_catalogue().labels()) and "mug" in knowledge
    listed = tmp_path / "labels.txt"
    listed.write_text("# our shelf\nmug\n\ntea towel\n")
    assert load_labels(str(listed)) == ["mug", "tea towel"]
    with pytest.raises(UsageError, match="expected catalogue, knowledge or a file of labels"):
        load_labels(str(tmp_path / "nothing.txt"))


# -- post-processing --------------------------------------------------------------------------
def test_decode_scales_both_axes_by_the_padded_square_and_thresholds():
    logits = [[logit(0.9), logit(0.1), logit(0.1)],   # a mug
              [logit(0.1), logit(0.1), logit(0.15)]]  # below the threshold
    boxes = [normalised_box(*BLOCK_PX), normalised_box(0, 0, 64, 48)]
    out_boxes, scores, label_ids = decode_predictions(np.array(logits), np.array(boxes), H, W, threshold=0.2)
    # OWLv2 pads 640 x 480 at the bottom to 640 x 640: y scales by 640, not by 480.
    np.testing.assert_allclose(out_boxes, [BLOCK_PX], atol=1e-6)
    np.testing.assert_allclose(scores, [0.9], atol=1e-6)
    assert label_ids.tolist() == [0]
    with pytest.raises(ModelError, match="unexpected OWLv2 output shapes"):
        decode_predictions(np.zeros((3, 2)), np.zeros((2, 4)), H, W, 0.2)


def test_boxes_become_base_frame_detections_on_a_model_double():
    x0, y0, x1, y1 = BLOCK_PX
    model = OwlV2ModelDouble(
        logits=[[logit(0.8), logit(0.05), logit(0.05)],     # the block, as a mug
                [logit(0.05), logit(0.6), logit(0.05)],     # the same block a little shifted, as an apple
                [logit(0.05), logit(0.05), logit(0.7)],     # bare table: nothing stands there
                [logit(0.01), logit(0.01), logit(0.01)]],   # below the threshold
        pred_boxes=[normalised_box(x0 - 4, y0 - 4, x1 + 4, y1 + 4), normalised_box(x0, y0 + 6, x1, y1 + 6),
                    normalised_box(20, 20, 120, 120), normalised_box(*BLOCK_PX)])
    detections = OwlV2Detector(OwlV2Config(labels=LABELS), model=model).detect(synthetic_frame())
    assert len(detections) == 1  # the apple lost to the better mug (NMS across labels), the table box had no mask
    det, = detections
    assert det.label == "mug" and det.score == pytest.approx(0.8, abs=1e-6)
    assert det.bbox == (x0 - 4, y0 - 4, x1 + 4, y1 + 4)
    # The mask is the part of the box that stands above the table: the block itself.
    ys, xs = np.nonzero(det.mask)
    assert (xs.min(), ys.min(), xs.max() + 1, ys.max() + 1) == BLOCK_PX and det.visible_px == 80 * 80
    # Centre of the block's top: pixel (340, 240) at depth 0.56 m → base x 0.4, y -0.0224; standing on the table.
    z_top = CAMERA_HEIGHT_M - BLOCK_HEIGHT_M
    np.testing.assert_allclose(det.position, [0.4, -(340 - W / 2) / FX * z_top, BLOCK_HEIGHT_M / 2], atol=0.003)
    np.testing.assert_allclose(det.extent, [80 / FX * z_top, 80 / FX * z_top, BLOCK_HEIGHT_M], atol=0.005)


def test_boxes_outside_the_image_are_clipped_or_dropped():
    model = OwlV2ModelDouble([[logit(0.9), 0, 0], [logit(0.9), 0, 0]],
                             [normalised_box(250, 150, 900, 700), normalised_box(700, 10, 800, 60)])
    detections = OwlV2Detector(OwlV2Config(labels=LABELS), model=model).detect(synthetic_frame())
    assert [d.bbox for d in detections] == [(250, 150, W, H)]


# -- errors -------------------------------------------------------------------------------------
def test_missing_model_path_says_how_to_supply_weights():
    with pytest.raises(ModelError, match="no model folder.*save_pretrained.*nothing is downloaded"):
        OwlV2Detector(OwlV2Config(model_path=None, labels=LABELS))


def test_folder_without_weights_names_the_missing_files_and_where_it_looked(tmp_path):
    with pytest.raises(ModelError, match=f"no OWLv2 weights at {tmp_path / 'gone'}: the folder does not exist"):
        OwlV2Detector(OwlV2Config(model_path=tmp_path / "gone", labels=LABELS))
    with pytest.raises(ModelError, match=f"no OWLv2 weights at {tmp_path}: missing config.json, model.safetensors or"):
        OwlV2Detector(OwlV2Config(model_path=tmp_path, labels=LABELS))
    for name in ("config.json", "model.safetensors", "processor_config.json"):
        (tmp_path / name).write_text("{}")
    with pytest.raises(ModelError, match=f"no OWLv2 weights at {tmp_path}: missing tokenizer.json or vocab.json;"):
        OwlV2Model(tmp_path)
    (tmp_path / "tokenizer.json").write_text("{}")
    with pytest.raises(ModelError, match="cannot load OWLv2"):
        OwlV2Detector(OwlV2Config(model_path=tmp_path, labels=LABELS))


def test_missing_transformers_classes_are_named(monkeypatch, tmp_path):
    old = types.ModuleType("transformers")
    old.__version__ = "4.20.0"
    old.__file__ = "/somewhere/transformers/__init__.py"
    monkeypatch.setitem(sys.modules, "transformers", old)
    with pytest.raises(ModelError, match=r"transformers 4.20.0 \(/somewhere/transformers\) has no Owlv2Processor "
                                         r"and no Owlv2ForObjectDetection"):
        import_owlv2_classes()
    monkeypatch.setitem(sys.modules, "transformers", None)  # not installed
    with pytest.raises(ModelError, match="needs the transformers package"):
        import_owlv2_classes()


def test_make_detector_names_the_choices():
    assert isinstance(make_detector("sim"), SimDetector)
    with pytest.raises(ConfigError, match="unknown detector 'yolo'; detectors: sim, owlv2"):
        make_detector("yolo")


@pytest.fixture(scope="module")
def tiny_owlv2_double(tmp_path_factory):
    """A randomly initialised 1-layer OWLv2 with a character-level CLIP tokenizer, saved like a checkpoint."""
    from transformers import (
        CLIPTokenizer,
        Owlv2Config,
        Owlv2ForObjectDetection,
        Owlv2ImageProcessorPil,
        Owlv2Processor,
    )

    folder = tmp_path_factory.mktemp("owlv2")
    # OWL treats a query whose first token id is 0 as padding, so the start token must not be 0.
    vocab = {"!": 0, "<|startoftext|>": 1, "<|endoftext|>": 2}
    for ch in "abcdefghijklmnopqrstuvwxyz":
        vocab[ch] = len(vocab)
        vocab[ch + "</w>"] = len(vocab)
    (folder / "vocab.json").write_text(json.dumps(vocab))
    (folder / "merges.txt").write_text("#version: 0.2\n")
    tokenizer = CLIPTokenizer(str(folder / "vocab.json"), str(folder / "merges.txt"))
    config = Owlv2Config(
        text_config=dict(vocab_size=len(vocab), hidden_size=32, intermediate_size=64, num_hidden_layers=1,
                         num_attention_heads=2, max_position_embeddings=16, bos_token_id=1, eos_token_id=2,
                         pad_token_id=2),
        vision_config=dict(hidden_size=32, intermediate_size=64, num_hidden_layers=1, num_attention_heads=2,
                           image_size=64, patch_size=16),
        projection_dim=32)
    import torch

    torch.manual_seed(0)
    checkpoint = folder / "checkpoint"
    Owlv2ForObjectDetection(config).save_pretrained(checkpoint)
    Owlv2Processor(image_processor=Owlv2ImageProcessorPil(size={"height": 64, "width": 64}),
                   tokenizer=tokenizer).save_pretrained(checkpoint)
    return checkpoint


def test_boxes_become_detections_in_the_base_frame(tiny_owlv2_double, robot):
    from manigpt_bt.robot.pybullet_backend import PyBulletBackend

    detector = OwlV2Detector(OwlV2Config(model_path=tiny_owlv2_double, labels=LABELS, score_threshold=0.0))
    with PyBulletBackend(robot, "kitchen", 0, real_time_factor=0.0, start_pose="observe") as sim:
        frame = sim.capture()
    detections = detector.detect(frame)
    assert detections  # random weights still give boxes; this checks the path, not the accuracy
    for det in detections:
        assert det.label in LABELS and 0.0 <= det.score <= 1.0
        x0, y0, x1, y1 = det.bbox
        assert 0 <= x0 < x1 <= frame.width_px and 0 <= y0 < y1 <= frame.height_px
        assert det.mask[y0:y1, x0:x1].sum() == det.mask.sum() == det.visible_px
        # Masks hold only things standing on the table, never the gripper in the bottom of the view.
        assert 0.0 < det.position[2] < 0.4
        assert np.all(np.isfinite(det.position)) and np.all(det.extent > 0)


def test_decode_matches_transformers_post_processing(tiny_owlv2_double):
    """Our post-processing gives transformers' boxes, scores and labels for the same raw outputs."""
    import torch

    model = OwlV2Model(tiny_owlv2_double)
    rgb = np.random.default_rng(0).integers(0, 255, (H, W, 3), dtype=np.uint8)
    queries = owl_queries(LABELS)
    inputs = model.processor(text=[queries], images=rgb, return_tensors="pt", padding="max_length",
                             truncation=True, max_length=16)
    with torch.no_grad():
        outputs = model.model(**inputs)
    side = max(H, W)
    theirs = model.processor.post_process_grounded_object_detection(
        outputs, threshold=0.3, target_sizes=[(side, side)], text_labels=[LABELS])[0]
    logits, pred_boxes = model(rgb, queries)
    boxes, scores, label_ids = decode_predictions(logits, pred_boxes, H, W, threshold=0.3)
    assert len(boxes) == len(theirs["boxes"]) > 0
    np.testing.assert_allclose(boxes, theirs["boxes"].numpy(), atol=1e-3)
    np.testing.assert_allclose(scores, theirs["scores"].numpy(), atol=1e-6)
    assert label_ids.tolist() == theirs["labels"].tolist()
