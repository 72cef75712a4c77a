"""Mani-GPT as any Hugging Face causal LM (the paper's GPT-Neo setting) behind the Policy interface.

Stage 1, ``decide``: the text prompt (scene, labels, windowed history, query, ``Action:``) and
constrained decoding of the action (:mod:`manigpt_bt.model.grammar`); a top choice less
probable than ``confirm_below`` becomes a ``confirm`` of its object (KnowNo-style: ask rather
than act). Stage 2, ``reply``: the prompt, ``Action: …``, ``Outcome: …`` when it failed and
``AI:``, then greedy generation to the end of the line.

The text layout and the token boundaries (prompt ids + ids of ``" grasp(apple)\\n"``,
prompt ids + ids of ``" reply\\n"``) are exactly those :mod:`manigpt_bt.model.train_hf` trains on.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import threading
from dataclasses import dataclass
from pathlib import Path

import torch

from manigpt_bt.actions import Action
from manigpt_bt.dialogue import DONE, DialogueContext
from manigpt_bt.errors import ModelError
from manigpt_bt.model.grammar import DECODING_MODES, ConstrainedActionDecoder, forward_step
from manigpt_bt.model.policy import Decision
from manigpt_bt.model.prompt import clean_utterance, dialogue_prompt, scene_prompt, window_history

log = logging.getLogger(__name__)

#: Said when generation produced nothing usable (an untrained or broken model).
EMPTY_REPLY = "Sorry, I am not sure what to say."


@dataclass
class HFPolicyConfig:
    """How the causal-LM policy decodes. ``model_dir`` is a folder written by ``save_pretrained``."""

    model_dir: str = ""
    #: ``exact`` scores every candidate action (confidence = its normalised probability); ``greedy`` follows the masked argmax.
    decoding: str = "exact"
    #: Most labels one ``grasp`` may name (``grasp(apple, cup)`` needs 2).
    max_objects: int = 2
    #: A top choice with probability below this becomes ``confirm(its first object)`` (or ``respond()``); 0 disables.
    confirm_below: float = 0.0
    #: Earlier turns kept in the prompt at most (oldest dropped first, also when the context is full).
    max_history_turns: int = 8
    #: Most tokens of a reply.
    max_reply_tokens: int = 48
    #: Candidate actions scored per forward pass (memory: this many copies of the prompt's cache).
    score_batch: int = 32
    #: ``cpu``, ``cuda``, ``cuda:1`` … or ``auto`` (CUDA when available).
    device: str = "cpu"
    #: Entries of ``Decision.scores`` (the most probable candidates).
    top_scores: int = 10

    def check(self) -> None:
        if self.decoding not in DECODING_MODES:
            raise ModelError(f"decoding must be one of {', '.join(DECODING_MODES)}, got {self.decoding!r}")
        if not 0.0 <= self.confirm_below <= 1.0:
            raise ModelError(f"confirm_below is a probability in [0, 1], got {self.confirm_below}")
        if self.max_objects < 1 or self.max_reply_tokens < 1:
            raise ModelError("max_objects and max_reply_tokens must be at least 1")


def is_hf_causal_dir(path: str | Path) -> bool:
    """Whether ``path`` looks like a saved Hugging Face causal LM (a ``config.json`` naming a ``*ForCausalLM``)."""
    try:
        cfg = json.loads((Path(path) / "config.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    return any(str(a).endswith("ForCausalLM") for a in cfg.get("architectures") or [])


def load_causal_lm(model_dir: str | Path, device: str = "cpu"):
    """Model (eval mode, on ``device``) and tokenizer from a local folder; never touches the hub."""
    from transformers import AutoModelForCausalLM, AutoTokenizer

    path = Path(model_dir)
    expected = ("expected a folder written by save_pretrained (config.json, model.safetensors, "
                "tokenizer.json), e.g. the output_dir of `manigpt-bt train --config configs/hf_causal/tiny.yaml`")
    if not path.is_dir():
        raise ModelError(f"model directory not found: {path}; {expected}")
    if not (path / "config.json").is_file():
        raise ModelError(f"{path} has no config.json; {expected}")
    try:
        tokenizer = AutoTokenizer.from_pretrained(path, local_files_only=True)
        model = AutoModelForCausalLM.from_pretrained(path, local_files_only=True)
    except (OSError, ValueError, KeyError, TypeError, RuntimeError) as exc:
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise ModelError(f"cannot load a causal LM from {path}: {first}; {expected}") from None
    if tokenizer.pad_token_id is None:
        tokenizer.pad_token = tokenizer.eos_token
    if device == "auto":
        device = "cuda" if torch.cuda.is_available() else "cpu"
    try:
        model.to(device)
    except (RuntimeError, AssertionError) as exc:
        raise ModelError(f"cannot move the model to {device!r}: {exc}") from None
    return model.eval(), tokenizer


def max_positions(model, tokenizer) -> int:
    """Longest sequence the model accepts (its position embeddings), else the tokenizer's limit, else 2048."""
    cfg = model.config
    for name in ("max_position_embeddings", "n_positions", "n_ctx"):
        value = getattr(cfg, name, None)
        if isinstance(value, int) and value > 0:
            return value
    limit = getattr(tokenizer, "model_max_length", 0)
    return limit if 0 < limit < 1_000_000 else 2048


def encode(tokenizer, text: str) -> list[int]:
    return list(tokenizer(text, add_special_tokens=False, verbose=False)["input_ids"])


def fit_prompt(tokenizer, ctx: DialogueContext, budget: int, max_turns: int = 8, suffix: str = "") -> list[int]:
    """Token ids of ``dialogue_prompt(ctx) + suffix`` in at most ``budget`` tokens.

    Oldest history turns go first; if even the bare prompt is too long (a huge query), the
    middle is cut, keeping the scene prompt ``p`` at the start and the end of the query, the
    suffix and the trailing ``Action:``/``AI:`` that decoding continues from.
    """
    if budget < 8:
        raise ModelError(f"the model's context leaves only {budget} tokens for the prompt; use a model with more positions")

    def ids(turns) -> list[int]:
        return encode(tokenizer, dialogue_prompt(ctx, turns) + suffix)

    turns = window_history(ctx.history, lambda t: len(ids(t)) <= budget, max_turns)
    out = ids(turns)
    if len(out) <= budget:
        return out
    head = min(len(encode(tokenizer, scene_prompt(ctx.scene, ctx.objects) + "\n")), budget // 2)
    return out[:head] + out[len(out) - (budget - head):]


def reply_suffix(action: Action, outcome: str) -> str:
    """What follows ``Action:`` before the reply: the action, the outcome when it failed, ``AI:``."""
    suffix = f" {action}"
    if outcome and outcome != DONE:
        suffix += f"\nOutcome: {clean_utterance(outcome, max_chars=300)}"
    return suffix + "\nAI:"


class HFCausalPolicy:
    """:class:`manigpt_bt.model.policy.Policy` for a Hugging Face causal LM in a local folder."""

    def __init__(self, model, tokenizer, config: HFPolicyConfig | None = None):
        self.config = config or HFPolicyConfig()
        self.config.check()
        self.model, self.tokenizer = model, tokenizer
        self.decoder = ConstrainedActionDecoder(model, tokenizer, mode=self.config.decoding,
                                                max_objects=self.config.max_objects,
                                                score_batch=self.config.score_batch)
        self.context_tokens = max_positions(model, tokenizer)
        self._newline_free: dict[int, bool] = {}
        self._lock = threading.Lock()  # one model, called from skill workers

    @classmethod
    def from_dir(cls, model_dir: str | Path, config: HFPolicyConfig | None = None,
                 fallback_threshold: float | None = None) -> HFCausalPolicy:
        """Load from a folder; ``fallback_threshold`` overrides ``config.confirm_below``."""
        config = dataclasses.replace(config) if config else HFPolicyConfig()
        config.model_dir = str(model_dir)
        if fallback_threshold is not None:
            config.confirm_below = fallback_threshold
        config.check()
        model, tokenizer = load_causal_lm(model_dir, config.device)
        log.info("hf_causal policy from %s (%s, %d positions): %s", model_dir, type(model).__name__,
                 max_positions(model, tokenizer), config)
        return cls(model, tokenizer, config)

    # Stage 1: P(a_t | p, h, q_t)
    def decide(self, ctx: DialogueContext) -> Decision:
        with self._lock:
            budget = self.context_tokens - self.decoder.longest_candidate(ctx.objects)
            prompt_ids = fit_prompt(self.tokenizer, ctx, budget, self.config.max_history_turns)
            choice = self.decoder.decode(prompt_ids, ctx.objects)
        ranked = choice.ranked()
        scores = {str(a): p for a, p in ranked[:self.config.top_scores] if p > 0.0}
        top, p_top = choice.action, choice.probability
        if p_top >= self.config.confirm_below:
            return Decision(top, p_top, top=top, scores=scores)
        asked = Action("confirm", top.objects[:1]) if top.objects else Action("respond")
        p_asked = dict(ranked).get(asked, 0.0)
        log.info("top choice %s has p=%.3f < %.3f: %s instead", top, p_top, self.config.confirm_below, asked)
        return Decision(asked, p_asked, fallback=True, top=top, scores=scores)

    # Stage 2: P(r_t | p, h, q_t, a_t, outcome)
    def reply(self, ctx: DialogueContext, action: Action, outcome: str, harm_category: str = "") -> str:
        suffix = reply_suffix(action, outcome)
        budget = self.context_tokens - self.config.max_reply_tokens
        with self._lock:
            prompt_ids = fit_prompt(self.tokenizer, ctx, budget, self.config.max_history_turns, suffix)
            text = self._generate_line(prompt_ids)
        return clean_utterance(text, max_chars=1000) or EMPTY_REPLY

    @torch.inference_mode()
    def _generate_line(self, prompt_ids: list[int]) -> str:
        """Greedy tokens after the prompt until a newline, end of text or ``max_reply_tokens``."""
        device = next(self.model.parameters()).device
        eos = self.tokenizer.eos_token_id
        logits, cache = forward_step(self.model, torch.tensor([prompt_ids], device=device))
        generated: list[int] = []
        for _ in range(self.config.max_reply_tokens):
            tok = int(logits[0, -1].argmax())
            if tok == eos:
                break
            generated.append(tok)
            if not self._is_newline_free(tok):
                break
            logits, cache = forward_step(self.model, torch.tensor([[tok]], device=device), cache)
        return self.tokenizer.decode(generated, skip_special_tokens=True).split("\n", 1)[0]

    def _is_newline_free(self, tok: int) -> bool:
        if tok not in self._newline_free:
            self._newline_free[tok] = "\n" not in self.tokenizer.decode([tok])
        return self._newline_free[tok]
