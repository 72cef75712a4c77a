"""Mani-GPT: the model that decides the action and writes the reply.

Two families behind :class:`~manigpt_bt.model.policy.Policy`: the embedded default
(:mod:`manigpt_bt.model.embedded`, frozen MiniLM + a small trained head, shipped in
``models/manigpt-embedded``) and any Hugging Face causal LM by local path
(:mod:`manigpt_bt.model.hf_causal`).
"""

from __future__ import annotations

import json
from pathlib import Path

from manigpt_bt import PROJECT_ROOT
from manigpt_bt.errors import ModelError

#: The shipped default model.
DEFAULT_MODEL_DIR = PROJECT_ROOT / "models" / "manigpt-embedded"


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
