"""Mani-GPT: the model that decides the action and writes the reply.

Three families behind :class:`~manigpt_bt.model.policy.Policy`: the joint default
(:mod:`manigpt_bt.model.joint_policy`, MiniLM fine-tuned over the dialogue and the labels in
view, shipped in ``manigpt_bt/assets/models/manigpt-joint``), the earlier embedded model kept as a baseline
(:mod:`manigpt_bt.model.embedded`, frozen MiniLM + small heads, ``manigpt_bt/assets/models/manigpt-embedded``)
and any Hugging Face causal LM by local path (:mod:`manigpt_bt.model.hf_causal`).
"""

from __future__ import annotations

import json
from pathlib import Path

from manigpt_bt import resources
from manigpt_bt.errors import ModelError

#: The shipped default model (package data: ``manigpt_bt/assets/models/manigpt-joint``).
DEFAULT_MODEL_DIR = resources.model_dir(resources.JOINT_MODEL)
#: The previous default (frozen encoder + heads), kept as a baseline:
#: ``--model manigpt_bt/assets/models/manigpt-embedded`` in a checkout.
EMBEDDED_BASELINE_DIR = resources.model_dir(resources.EMBEDDED_MODEL)


def load_policy(model_dir: str | Path | None = None, fallback_threshold: float | None = None,
                bf16_encoder: bool = True):
    """Load a policy from ``model_dir`` (default: the shipped embedded model).

    The family is read from the directory's ``config.json`` (``model_type``). ``bf16_encoder``: the
    embedded family's frozen encoder in bfloat16 where the CPU does that natively.
    """
    path = Path(model_dir) if model_dir is not None else DEFAULT_MODEL_DIR
    config = path / "config.json"
    if not config.is_file():
        raise ModelError(f"no model at {path}: expected {config}")
    try:
        model_type = json.loads(config.read_text()).get("model_type", "")
    except (OSError, json.JSONDecodeError) as exc:
        raise ModelError(f"unreadable model config {config}: {exc}") from None
    if model_type == "manigpt_joint":
        from manigpt_bt.model.joint_policy import JointPolicy

        return JointPolicy.from_dir(path, fallback_threshold)
    if model_type == "manigpt_embedded":
        from manigpt_bt.model.embedded import EmbeddedPolicy

        return EmbeddedPolicy.from_dir(path, fallback_threshold, bf16_encoder=bf16_encoder)
    from manigpt_bt.model.hf_causal import HFCausalPolicy

    return HFCausalPolicy.from_dir(path, fallback_threshold=fallback_threshold)
