"""The OWLv2 adapter: clear errors without weights, and the whole box → mask → 3-D path on a
randomly initialised tiny OWLv2 (a test double for real weights, which are not on this machine)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from manigpt_bt.errors import ConfigError, ModelError
from manigpt_bt.perception.owlv2 import OwlV2Config, OwlV2Detector, make_detector
from manigpt_bt.perception.sim_detector import SimDetector

LABELS = ["mug", "apple", "banana"]


def test_missing_model_path_says_how_to_supply_weights():
    with pytest.raises(ModelError, match="no model_path.*save_pretrained.*nothing is downloaded"):
        OwlV2Detector(OwlV2Config(model_path=None, labels=LABELS))


def test_folder_without_weights_is_a_clear_error(tmp_path):
    with pytest.raises(ModelError, match=f"no OWLv2 weights at {tmp_path}"):
        OwlV2Detector(OwlV2Config(model_path=tmp_path, labels=LABELS))
    (tmp_path / "config.json").write_text("{}")
    with pytest.raises(ModelError, match="cannot load OWLv2"):
        OwlV2Detector(OwlV2Config(model_path=tmp_path, labels=LABELS))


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
