"""Fine-tune a Hugging Face causal LM as Mani-GPT: ``L = L_a + λ·L_r`` through the HF Trainer.

Each turn of the generated dialogues gives the paper's two tasks:

- action prediction: ``prompt`` + ``" grasp(apple)\\n"``; the loss reads the action tokens (``L_a``);
- response prediction: ``prompt`` + ``" grasp(apple)"`` [+ ``"\\nOutcome: …"``] + ``"\\nAI:"`` +
  ``" reply\\n"``; the loss reads the reply tokens (``L_r``).

A per-token ``task_mask`` (0 context, 1 action, 2 reply) says which tokens count where; ``L_a``
and ``L_r`` are token means over the batch. The Trainer brings checkpoints, resume, a progress
bar, mixed precision and multi-GPU DeepSpeed (launch with ``accelerate launch`` or ``deepspeed``,
see docs/hf_causal.md). Without a pretrained model (``model:`` unset) a small GPT-Neo and a
byte-level BPE tokenizer are made from scratch on the training texts (``scratch:``), which is what
the tiny config and the tests use.

    python -m manigpt_bt.model.train_hf --config configs/hf_causal/tiny.yaml
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib.util
import json
import logging
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path

import torch
import torch.nn.functional as F

from manigpt_bt.config import load_config
from manigpt_bt.errors import ManiGptError, UsageError
from manigpt_bt.model.examples import Example, read_examples
from manigpt_bt.model.grammar import action_text
from manigpt_bt.model.hf_causal import encode, fit_prompt, load_causal_lm, max_positions, reply_suffix
from manigpt_bt.model.prompt import clean_utterance, dialogue_prompt

log = logging.getLogger(__name__)

#: ``task_mask`` values: which loss a target token belongs to.
CONTEXT, ACTION, REPLY = 0, 1, 2
EOS = "<|endoftext|>"


@dataclass
class ScratchModel:
    """A randomly initialised GPT-Neo (all global attention) for CPU runs and tests."""

    layers: int = 2
    hidden: int = 64  # width of the residual stream
    heads: int = 2
    vocab_size: int = 512  # byte-level BPE trained on the training texts (at least 257)
    max_positions: int = 512  # context length in tokens


@dataclass
class HFTrainConfig:
    """Training of the causal-LM family; the YAML of ``manigpt-bt train --config FILE`` with ``family: hf_causal``."""

    #: Dialogue JSONL from the data generator (one dialogue per line, every turn an example).
    train_file: str
    #: Where checkpoints (``checkpoint-N/``) and the final model + tokenizer go.
    output_dir: str
    #: Selects this trainer in ``manigpt-bt train``.
    family: str = "hf_causal"
    #: Local folder of the pretrained causal LM to fine-tune (e.g. GPT-Neo 2.7B); unset = ``scratch``.
    model: str | None = None
    #: Shape of the model made from scratch when ``model`` is unset.
    scratch: ScratchModel = field(default_factory=ScratchModel)
    #: Optional dialogue JSONL for an evaluation loss after every epoch.
    eval_file: str | None = None
    #: Use at most this many training examples (turns); 0 = all.
    limit: int = 0
    #: λ in L = L_a + λ·L_r.
    reply_weight: float = 1.0
    #: Passes over the data (the paper: 3).
    epochs: float = 3.0
    #: Stop after this many optimiser steps; -1 = run all epochs.
    max_steps: int = -1
    #: Peak learning rate (the paper: 2e-5).
    learning_rate: float = 2e-5
    #: Weight decay; 0 makes the Trainer's AdamW plain Adam (the paper's optimiser).
    weight_decay: float = 0.0
    #: Warm-up: steps (≥ 1) or a fraction of all steps (< 1).
    warmup: float = 0.0
    #: Learning-rate schedule after warm-up (``linear``, ``cosine``, ``constant`` …).
    lr_scheduler: str = "linear"
    #: Sequences per device per step.
    batch_size: int = 4
    #: Steps whose gradients are summed before an update (effective batch = batch_size × this × GPUs).
    grad_accum: int = 1
    #: Longest sequence in tokens; 0 = the model's position limit. History is windowed to fit.
    max_length: int = 0
    #: Earlier turns kept in a prompt at most (as at inference).
    max_history_turns: int = 8
    #: bfloat16 mixed precision (A100/H100).
    bf16: bool = False
    #: float16 mixed precision (older GPUs).
    fp16: bool = False
    #: Recompute activations in the backward pass (less memory, ~30 % slower).
    gradient_checkpointing: bool = False
    #: DeepSpeed JSON (e.g. configs/hf_causal/deepspeed_zero2.json); needs ``pip install deepspeed``.
    deepspeed: str | None = None
    #: Save a checkpoint every this many steps.
    save_steps: int = 500
    #: Checkpoints kept (oldest deleted).
    save_total_limit: int = 2
    #: Log the losses every this many steps.
    logging_steps: int = 10
    #: Seed of data order and initialisation.
    seed: int = 0
    #: Force the CPU even when CUDA is available.
    cpu: bool = False


def load_train_config(path: str | Path) -> HFTrainConfig:
    """The YAML training config as an :class:`HFTrainConfig` (unknown keys rejected with file:line)."""
    config = load_config(HFTrainConfig, path)
    if config.family != "hf_causal":
        raise UsageError(f"{path}: family is {config.family!r}; this trainer reads family: hf_causal")
    return config


# ---------------------------------------------------------------------------------------------- data

def encode_action_task(tokenizer, ex: Example, max_length: int, max_turns: int) -> dict[str, list[int]]:
    """Prompt + action; ``task_mask`` marks the action tokens."""
    target = encode(tokenizer, action_text(ex.action))
    prompt = fit_prompt(tokenizer, ex.ctx, max_length - len(target), max_turns)
    return {"input_ids": prompt + target, "task_mask": [CONTEXT] * len(prompt) + [ACTION] * len(target)}


def encode_reply_task(tokenizer, ex: Example, max_length: int, max_turns: int) -> dict[str, list[int]]:
    """Prompt + action + outcome + ``AI:`` + reply; ``task_mask`` marks the reply tokens."""
    target = encode(tokenizer, f" {clean_utterance(ex.reply, max_chars=1000)}\n")[: max_length // 2]
    prompt = fit_prompt(tokenizer, ex.ctx, max_length - len(target), max_turns, reply_suffix(ex.action, ex.outcome))
    return {"input_ids": prompt + target, "task_mask": [CONTEXT] * len(prompt) + [REPLY] * len(target)}


def encode_examples(tokenizer, examples: list[Example], max_length: int, max_turns: int) -> list[dict]:
    """Both tasks of every example (the reply task only where there is a reply)."""
    out = []
    for ex in examples:
        out.append(encode_action_task(tokenizer, ex, max_length, max_turns))
        if ex.reply.strip():
            out.append(encode_reply_task(tokenizer, ex, max_length, max_turns))
    return out


class PadCollator:
    """Right-pads ``input_ids`` (pad id) and ``task_mask`` (0) to the longest sequence of the batch."""

    def __init__(self, pad_id: int):
        self.pad_id = pad_id

    def __call__(self, rows: list[dict]) -> dict[str, torch.Tensor]:
        width = max(len(r["input_ids"]) for r in rows)
        ids = torch.full((len(rows), width), self.pad_id, dtype=torch.long)  # (B, T)
        mask = torch.zeros((len(rows), width), dtype=torch.long)  # (B, T) task of each token
        attention = torch.zeros((len(rows), width), dtype=torch.long)  # (B, T)
        for i, r in enumerate(rows):
            n = len(r["input_ids"])
            ids[i, :n] = torch.tensor(r["input_ids"])
            mask[i, :n] = torch.tensor(r["task_mask"])
            attention[i, :n] = 1
        return {"input_ids": ids, "attention_mask": attention, "task_mask": mask}


# ---------------------------------------------------------------------------------------------- loss

def mani_gpt_loss(logits: torch.Tensor, input_ids: torch.Tensor, task_mask: torch.Tensor,
                  reply_weight: float) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """``(L, L_a, L_r)`` with ``L = L_a + λ·L_r``; logits (B, T, V), input_ids and task_mask (B, T).

    Token ``t`` is predicted from position ``t-1``; a loss with no tokens in the batch is 0.
    """
    pred = logits[:, :-1].float()  # (B, T-1, V)
    target = input_ids[:, 1:]  # (B, T-1)
    task = task_mask[:, 1:]  # (B, T-1)
    ce = F.cross_entropy(pred.reshape(-1, pred.shape[-1]), target.reshape(-1), reduction="none").view_as(target)

    def mean_over(code: int) -> torch.Tensor:
        sel = (task == code).float()
        return (ce * sel).sum() / sel.sum().clamp(min=1.0)

    l_a, l_r = mean_over(ACTION), mean_over(REPLY)
    return l_a + reply_weight * l_r, l_a, l_r


def _trainer_class():
    from transformers import Trainer

    class ManiGptTrainer(Trainer):
        """The HF Trainer with the Mani-GPT loss; logs ``loss_action`` and ``loss_reply`` beside ``loss``."""

        loss_is_scaled_for_ga = False  # our loss is a per-batch mean

        def __init__(self, *args, reply_weight: float = 1.0, **kwargs):
            super().__init__(*args, **kwargs)
            self.reply_weight = reply_weight
            self._parts = [0.0, 0.0, 0]  # sums of L_a, L_r and the batches since the last log

        def compute_loss(self, model, inputs, return_outputs=False, num_items_in_batch=None):
            task_mask = inputs.pop("task_mask")
            outputs = model(input_ids=inputs["input_ids"], attention_mask=inputs["attention_mask"])
            loss, l_a, l_r = mani_gpt_loss(outputs.logits, inputs["input_ids"], task_mask, self.reply_weight)
            if model.training:
                self._parts[0] += float(l_a.detach())
                self._parts[1] += float(l_r.detach())
                self._parts[2] += 1
            return (loss, outputs) if return_outputs else loss

        def log(self, logs, start_time=None):
            if "loss" in logs and self._parts[2]:
                logs["loss_action"] = round(self._parts[0] / self._parts[2], 4)
                logs["loss_reply"] = round(self._parts[1] / self._parts[2], 4)
                self._parts = [0.0, 0.0, 0]
            super().log(logs, start_time)

    return ManiGptTrainer


# ---------------------------------------------------------------------------------------------- model

def scratch_tokenizer(texts: list[str], spec: ScratchModel):
    """A byte-level BPE tokenizer trained on ``texts``; any text encodes (it falls back to bytes)."""
    from tokenizers import Tokenizer, decoders, models, pre_tokenizers, trainers
    from transformers import PreTrainedTokenizerFast

    if spec.vocab_size < 257:
        raise UsageError(f"scratch.vocab_size must be at least 257 (the 256 bytes and {EOS}), got {spec.vocab_size}")
    bpe = Tokenizer(models.BPE())
    bpe.pre_tokenizer = pre_tokenizers.ByteLevel(add_prefix_space=False)
    bpe.decoder = decoders.ByteLevel()
    bpe.train_from_iterator(texts, trainers.BpeTrainer(vocab_size=spec.vocab_size, special_tokens=[EOS],
                                                       initial_alphabet=pre_tokenizers.ByteLevel.alphabet(),
                                                       show_progress=False))
    return PreTrainedTokenizerFast(tokenizer_object=bpe, eos_token=EOS, bos_token=EOS, pad_token=EOS,
                                   model_max_length=spec.max_positions)


def scratch_gpt_neo(tokenizer, spec: ScratchModel, seed: int = 0):
    """A randomly initialised GPT-Neo (all layers global attention) for ``tokenizer``."""
    from transformers import GPTNeoConfig, GPTNeoForCausalLM

    if spec.hidden % spec.heads:
        raise UsageError(f"scratch.hidden ({spec.hidden}) must be a multiple of scratch.heads ({spec.heads})")
    eos = tokenizer.eos_token_id
    config = GPTNeoConfig(vocab_size=len(tokenizer), max_position_embeddings=spec.max_positions,
                          hidden_size=spec.hidden, num_layers=spec.layers, num_heads=spec.heads,
                          attention_types=[[["global"], spec.layers]], intermediate_size=4 * spec.hidden,
                          bos_token_id=eos, eos_token_id=eos, pad_token_id=eos)
    torch.manual_seed(seed)
    return GPTNeoForCausalLM(config)


def example_texts(examples: list[Example]) -> list[str]:
    """The strings a scratch tokenizer learns from: prompts, actions and replies."""
    return [dialogue_prompt(ex.ctx) + action_text(ex.action) + "AI: " + ex.reply + "\n" for ex in examples]


def _model_and_tokenizer(config: HFTrainConfig, examples: list[Example], resume: bool):
    if config.model:
        model, tokenizer = load_causal_lm(config.model)
        return model.train(), tokenizer
    out = Path(config.output_dir)
    if resume and (out / "tokenizer.json").is_file():
        # The checkpoint's weights belong to the tokenizer saved when the run began.
        from transformers import AutoTokenizer

        tokenizer = AutoTokenizer.from_pretrained(out, local_files_only=True)
    else:
        tokenizer = scratch_tokenizer(example_texts(examples), config.scratch)  # the same on every rank
        if int(os.environ.get("RANK", "0")) == 0:
            tokenizer.save_pretrained(out)
    return scratch_gpt_neo(tokenizer, config.scratch, config.seed), tokenizer


# ---------------------------------------------------------------------------------------------- train

def _check(config: HFTrainConfig, resume: bool) -> str | None:
    """Fail early with a message that says what to do; returns the checkpoint to resume from."""
    from transformers.trainer_utils import get_last_checkpoint

    if not Path(config.train_file).is_file():
        raise UsageError(f"train_file not found: {config.train_file} (write one with `manigpt-bt data generate`)")
    if config.eval_file and not Path(config.eval_file).is_file():
        raise UsageError(f"eval_file not found: {config.eval_file}")
    if config.deepspeed:
        if not Path(config.deepspeed).is_file():
            raise UsageError(f"deepspeed config not found: {config.deepspeed}")
        if importlib.util.find_spec("deepspeed") is None:
            raise UsageError("deepspeed is set but not installed: pip install 'manigpt-bt[multi-gpu]'")
    if config.bf16 and config.fp16:
        raise UsageError("choose one of bf16 and fp16")
    out = Path(config.output_dir)
    last = get_last_checkpoint(str(out)) if out.is_dir() else None
    if resume and last is None:
        raise UsageError(f"--resume: no checkpoint-N folder in {out} to resume from")
    if not resume and last is not None:
        raise UsageError(f"{out} already holds checkpoints ({Path(last).name}): pass --resume to continue, "
                         "or choose another output_dir")
    return last if resume else None


def train_hf(config: HFTrainConfig, resume: bool = False) -> Path:
    """Train, save the final model and tokenizer in ``config.output_dir`` and return that folder."""
    from transformers import TrainingArguments

    checkpoint = _check(config, resume)
    log.info("resolved training config:\n%s", json.dumps(dataclasses.asdict(config), indent=2))
    train_examples = read_examples(config.train_file, limit=config.limit or None)
    if not train_examples:
        raise UsageError(f"{config.train_file} holds no dialogue turns")
    out = Path(config.output_dir)
    out.mkdir(parents=True, exist_ok=True)
    model, tokenizer = _model_and_tokenizer(config, train_examples, resume)
    max_length = min(config.max_length or 10**9, max_positions(model, tokenizer))
    train_rows = encode_examples(tokenizer, train_examples, max_length, config.max_history_turns)
    eval_rows = (encode_examples(tokenizer, read_examples(config.eval_file), max_length, config.max_history_turns)
                 if config.eval_file else None)
    n_params = sum(p.numel() for p in model.parameters())
    log.info("%s: %.1f M parameters, %d examples -> %d sequences, max_length %d", type(model).__name__,
             n_params / 1e6, len(train_examples), len(train_rows), max_length)
    if config.gradient_checkpointing:
        model.config.use_cache = False
    args = TrainingArguments(
        output_dir=str(out), num_train_epochs=config.epochs, max_steps=config.max_steps,
        learning_rate=config.learning_rate, weight_decay=config.weight_decay, warmup_steps=config.warmup,
        lr_scheduler_type=config.lr_scheduler, optim="adamw_torch",
        per_device_train_batch_size=config.batch_size, per_device_eval_batch_size=config.batch_size,
        gradient_accumulation_steps=config.grad_accum, bf16=config.bf16, fp16=config.fp16,
        activation_checkpointing=config.gradient_checkpointing, deepspeed=config.deepspeed,
        dataloader_pin_memory=torch.cuda.is_available() and not config.cpu,
        save_strategy="steps", save_steps=config.save_steps, save_total_limit=config.save_total_limit,
        eval_strategy="epoch" if eval_rows else "no", logging_steps=config.logging_steps,
        logging_first_step=True, seed=config.seed, use_cpu=config.cpu, report_to="none",
        remove_unused_columns=False, label_names=["task_mask"], prediction_loss_only=True,
        disable_tqdm=False,
    )
    trainer = _trainer_class()(model=model, args=args, train_dataset=train_rows, eval_dataset=eval_rows,
                               data_collator=PadCollator(tokenizer.pad_token_id), processing_class=tokenizer,
                               reply_weight=config.reply_weight)
    result = trainer.train(resume_from_checkpoint=checkpoint)
    log.info("trained %d steps, final loss %.4f", result.global_step, result.training_loss)
    trainer.save_model(str(out))  # model (+ tokenizer through processing_class), on the main process only
    if trainer.is_world_process_zero():
        tokenizer.save_pretrained(out)
        (out / "manigpt_train.json").write_text(json.dumps(
            {"config": dataclasses.asdict(config), "steps": result.global_step,
             "training_loss": result.training_loss}, indent=2) + "\n", encoding="utf-8")
    return out


def main(argv: list[str] | None = None) -> int:
    """Stand-alone entry point, for launchers (``accelerate launch -m``, ``deepspeed --module``)."""
    parser = argparse.ArgumentParser(prog="python -m manigpt_bt.model.train_hf",
                                     description="Fine-tune a Hugging Face causal LM as Mani-GPT (L = L_a + λ·L_r).")
    parser.add_argument("--config", required=True, help="YAML training config (family: hf_causal), "
                                                        "e.g. configs/hf_causal/paper.yaml")
    parser.add_argument("--resume", action="store_true", help="continue from the last checkpoint in output_dir")
    parser.add_argument("--local_rank", "--local-rank", type=int, default=-1,
                        help="set by the deepspeed launcher; the Trainer reads the rank from the environment")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    try:
        out = train_hf(load_train_config(args.config), resume=args.resume)
    except ManiGptError as exc:
        print(f"train_hf: error: {exc}", file=sys.stderr)
        return exc.exit_code
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
