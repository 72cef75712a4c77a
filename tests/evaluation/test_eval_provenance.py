"""The dataset a model was trained on is found from its train_config.json."""

from __future__ import annotations

import json

from manigpt_bt.evaluation.provenance import training_data_dir


def test_training_data_dir(tmp_path, monkeypatch):
    data = tmp_path / "runs" / "provenance-test-data"
    data.mkdir(parents=True)
    model = tmp_path / "model"
    model.mkdir()
    (model / "train_config.json").write_text(json.dumps({"data": "runs/provenance-test-data"}))
    monkeypatch.chdir(tmp_path)
    assert training_data_dir(model) is None  # no manifest: not a generated dataset
    (data / "manifest.json").write_text("{}")
    assert training_data_dir(model) == tmp_path / "runs" / "provenance-test-data"
    (model / "train_config.json").write_text("{not json")
    assert training_data_dir(model) is None
    assert training_data_dir(tmp_path / "missing") is None
