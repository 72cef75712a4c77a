"""Training the joint model: a killed run resumed with --resume ends where an unbroken run ends."""

from __future__ import annotations

from dataclasses import replace

import torch
from safetensors.torch import load_file

from manigpt_bt.model.train_joint import JointTrainConfig, train_joint

TINY = JointTrainConfig(generator_dialogues=40, phenomena_cases=40, safety_cases=40, dev_cases=30, max_steps=4,
                        batch_size=4, warmup_steps=1, checkpoint_every=1, threads=1)


def test_a_resumed_run_ends_where_an_unbroken_one_does(tmp_path):
    straight = train_joint(replace(TINY, out=str(tmp_path / "a")))
    broken = replace(TINY, out=str(tmp_path / "b"))
    train_joint(replace(broken, stop_at_step=2))  # the "kill": stop after two steps, checkpoint kept
    resumed = train_joint(broken, resume=True)
    a, b = load_file(str(straight / "model.safetensors")), load_file(str(resumed / "model.safetensors"))
    assert a.keys() == b.keys()
    for key in a:
        assert torch.equal(a[key], b[key]), key
    assert (resumed / "tokenizer.json").is_file() and (resumed / "train_log.json").is_file()
