"""Training the joint model: a killed run resumed with --resume ends where an unbroken run ends;
its one nested config rebuilds the shipped model and is saved next to the weights."""

from __future__ import annotations

import json
from dataclasses import fields, replace
from pathlib import Path

import pytest
import torch
from safetensors.torch import load_file

from manigpt_bt.errors import ConfigError
from manigpt_bt.model.commands import load_train_config
from manigpt_bt.model.train_joint import (
    CONFIG_FILE,
    SECTIONS,
    JointData,
    JointRecipe,
    JointTraining,
    _section_type,
    config_help,
    recipe_from_mapping,
    train_joint,
)

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "manigpt_bt/assets/models/manigpt-joint"
TINY = JointRecipe(data=JointData(generator_dialogues=40, phenomena_cases=40, safety_cases=40, dev_cases=30),
                   training=JointTraining(max_steps=4, batch_size=4, warmup_steps=1, checkpoint_every=1, threads=1))


def _with(cfg: JointRecipe, out: Path, **training) -> JointRecipe:
    return replace(cfg, out=str(out), training=replace(cfg.training, **training))


def test_a_resumed_run_ends_where_an_unbroken_one_does(tmp_path):
    straight = train_joint(_with(TINY, tmp_path / "a"))
    broken = _with(TINY, tmp_path / "b")
    train_joint(_with(broken, tmp_path / "b", stop_at_step=2))  # the "kill": stop after two steps, checkpoint kept
    resumed = train_joint(broken, resume=True)
    a, b = load_file(str(straight / "model.safetensors")), load_file(str(resumed / "model.safetensors"))
    assert a.keys() == b.keys()
    for key in a:
        assert torch.equal(a[key], b[key]), key
    assert (resumed / "tokenizer.json").is_file() and (resumed / "train_log.json").is_file()
    # The resolved config lies next to the weights, and `train --config` on it is the same run.
    saved = load_train_config(str(straight / CONFIG_FILE), [])
    assert saved == _with(TINY, tmp_path / "a")


def test_the_shipped_model_folder_holds_the_config_that_rebuilds_it():
    ours = load_train_config(str(ROOT / "configs/joint.yaml"), [])
    shipped = load_train_config(str(SHIPPED / CONFIG_FILE), [])
    assert ours == shipped
    # ...and it is the (flat) config its train_log.json recorded, options added since at their defaults.
    flat = json.loads((SHIPPED / "train_log.json").read_text())["config"]
    home = {f.name: s for s in SECTIONS for f in fields(_section_type(s))}
    nested: dict = {}
    for key, value in flat.items():
        if key in home:
            nested.setdefault(home[key], {})[key] = value
        else:
            nested[key] = value
    assert recipe_from_mapping(nested, "train_log.json") == shipped


def test_an_unknown_key_is_named_with_its_file_and_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("family: joint\ntraining:\n  max_steps: 10\n  max_stesp: 3\n")
    with pytest.raises(ConfigError, match="max_stesp") as err:
        load_train_config(str(bad), [])
    assert "bad.yaml:4:3" in str(err.value) and "max_steps" in str(err.value)  # did you mean


@pytest.mark.parametrize(("text", "where", "section"), [
    ("family: joint\nlr: 1.0e-4\n", "misplaced.yaml:2:1", "'training'"),  # an old flat key
    ("family: joint\ndata:\n  max_steps: 3\n", "misplaced.yaml:3:3", "'training'"),
    ("family: joint\ntraining:\n  seed: 3\n", "misplaced.yaml:3:3", "top level"),
])
def test_a_key_in_the_wrong_section_says_where_it_belongs(tmp_path, text, where, section):
    bad = tmp_path / "misplaced.yaml"
    bad.write_text(text)
    with pytest.raises(ConfigError, match="belongs") as err:
        load_train_config(str(bad), [])
    assert where in str(err.value) and section in str(err.value)


def test_set_overrides_a_nested_option():
    cfg = load_train_config(str(ROOT / "configs/joint.yaml"), ["training.max_steps=10", "data.handwritten=[a, b]"])
    assert cfg.training.max_steps == 10 and cfg.data.handwritten == ("a", "b")
    assert cfg.data.generator_dialogues == 12000


def test_every_option_has_its_meaning_in_the_code():
    text = config_help()
    for section in SECTIONS:
        for f in fields(_section_type(section)):
            assert f.metadata.get("doc"), f"{section}.{f.name} has no doc"
            assert f"  {f.name} (" in text


def test_a_run_with_the_similarity_prior_trains_and_loads(tmp_path):
    from manigpt_bt.dialogue import DialogueContext
    from manigpt_bt.model import load_policy

    cfg = replace(_with(TINY, tmp_path / "p", max_steps=2), model=replace(TINY.model, similarity_prior=True))
    folder = train_joint(cfg)
    policy = load_policy(folder)
    assert policy.model.config.similarity_prior
    decision = policy.decide(DialogueContext("a kitchen", ["water bottle", "stapler"], [], "I'm thirsty"))
    assert set(decision.action.objects) <= {"water bottle", "stapler"}
