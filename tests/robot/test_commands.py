"""The robot CLI: sim summary, perceive with JSON and an annotated image, clear errors."""

from __future__ import annotations

import json

import cv2

from manigpt_bt.cli import main


def test_sim_prints_what_is_where(capsys):
    assert main(["sim", "--scene", "garage", "--seed", "4"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("garage: a garage (seed 4)")
    assert len([line for line in out.splitlines() if " at (" in line]) == 6


def test_sim_json_and_list(capsys):
    assert main(["sim", "--scene", "study", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["description"] == "a study" and len(summary["objects"]) == 6
    assert main(["sim", "--list"]) == 0
    assert "café: a café" in capsys.readouterr().out


def test_perceive_json_and_image(capsys, tmp_path):
    image = tmp_path / "wrist.png"
    assert main(["perceive", "--scene", "kitchen", "--seed", "2", "--json", "--image", str(image)]) == 0
    result = json.loads(capsys.readouterr().out)
    assert len(result["detections"]) == 6
    for det in result["detections"]:
        assert set(det) >= {"label", "score", "bbox_px", "position_m", "extent_m"} and "mask" not in det
    picture = cv2.imread(str(image))
    assert picture.shape == (480, 640, 3)
    green = (picture[:, :, 1] > 200) & (picture[:, :, 0] < 80) & (picture[:, :, 2] < 80)
    assert green.sum() > 1000  # the boxes and label plates were drawn


def test_errors_are_messages_not_tracebacks(capsys, tmp_path):
    assert main(["perceive", "--scene", "kitchn"]) == 2
    assert "unknown scene 'kitchn'; did you mean 'kitchen'" in capsys.readouterr().err
    assert main(["perceive", "--image", str(tmp_path / "no" / "x.png")]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert main(["perceive", "--detector", "owlv2"]) == 2  # checked before the simulator starts
    assert "no model folder (--detector-model DIR" in capsys.readouterr().err
    assert main(["bench", "perception", "--scenes", "0"]) == 2


def test_bench_perception_figures(capsys):
    assert main(["bench", "perception", "--scenes", "2", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["recall"] == 1.0 and result["false_labels"] == 0
    assert result["error_mm"]["max"] < 20.0
