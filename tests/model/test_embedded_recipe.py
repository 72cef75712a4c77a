"""The embedded baseline's nested config: configs/embedded.yaml, the shipped head's own
train_config.yaml (equal to the flat train_config.json it was trained with), file:line errors."""

from __future__ import annotations

import json
from dataclasses import fields
from pathlib import Path

import pytest

from manigpt_bt.config import config_help, recipe_sections
from manigpt_bt.errors import ConfigError
from manigpt_bt.model.commands import load_train_config
from manigpt_bt.model.train import (
    CONFIG_FILE,
    EmbeddedRecipe,
    flat_config,
    recipe_from_flat,
    recipe_yaml,
)

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "manigpt_bt/assets/models/manigpt-embedded"


def test_the_shipped_head_folder_holds_the_config_it_was_trained_with():
    shipped = load_train_config(str(SHIPPED / CONFIG_FILE), [])
    flat = json.loads((SHIPPED / "train_config.json").read_text())
    assert recipe_from_flat(flat) == shipped
    assert flat_config(shipped) == flat  # every option, both ways
    assert (SHIPPED / CONFIG_FILE).read_text() == recipe_yaml(shipped)


def test_the_config_file_is_nested_and_keeps_its_values():
    cfg = load_train_config(str(ROOT / "configs/embedded.yaml"), [])
    assert cfg.data.folder == "runs/data" and cfg.out == "runs/manigpt-embedded"
    assert (cfg.training.epochs, cfg.training.batch_size, cfg.training.lr, cfg.training.time_budget_min) == (5, 128, 1e-3, 58)
    assert cfg.training.hide_closest_needs == 2 and not cfg.training.bf16 and not cfg.model.tune_top_layer
    assert cfg.model.use_knowledge and cfg.model.count_head and cfg.model.bilinear
    assert load_train_config(str(ROOT / "configs/embedded.yaml"), ["training.epochs=1", "model.init_from=x"]).training.epochs == 1


@pytest.mark.parametrize(("text", "where", "what"), [
    ("family: embedded\nepochs: 1\n", "bad.yaml:2:1", "'training'"),  # an old flat key
    ("family: embedded\nmodel:\n  lr: 0.1\n", "bad.yaml:3:3", "'training'"),
    ("family: embedded\ntraining:\n  seed: 3\n", "bad.yaml:3:3", "top level"),
    ("family: embedded\ntraining:\n  epoch: 3\n", "bad.yaml:3:3", "epochs"),  # did you mean
])
def test_a_key_unknown_or_in_the_wrong_section_is_named_with_its_file_and_line(tmp_path, text, where, what):
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(ConfigError) as err:
        load_train_config(str(bad), [])
    assert where in str(err.value) and what in str(err.value)


def test_every_option_has_its_meaning_in_the_code():
    text = config_help(EmbeddedRecipe)
    for section, cls in recipe_sections(EmbeddedRecipe).items():
        assert section in text
        for f in fields(cls):
            assert f.metadata.get("doc"), f"{section}.{f.name} has no doc"
            assert f"{f.name} (" in text
