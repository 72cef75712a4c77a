"""The joint policy: the fine-tuned token-level model behind :class:`~manigpt_bt.model.policy.Policy`.

Decoding follows the grammar ``grasp(l+) | confirm(l+) | respond(l*) | refuse(l*)`` over the
labels in view:

- the action is the argmax of the temperature-scaled action probabilities; with nothing in
  view only ``respond`` and ``refuse`` are allowed;
- ``grasp``/``confirm`` take every label whose pointer probability passes the model's
  ``pointer_threshold``, and at least the likeliest one;
- ``respond`` names labels only when two or more pass it: a "which one?" question;
- **the confidence gate**: a ``grasp`` whose calibrated probability is below ``grasp_gate``
  becomes a ``confirm`` of the same objects (``Decision.fallback``), so the arm moves only on a
  clear request.

The harm head's calibrated probability and category go into the decision for the tree's
``safety_guard``. A model folder may hold a separate safety assessment in ``safety/`` (another
joint model, read for its harm head only, with its own harm threshold): then the harm comes from
it, and everything else from the folder's own model (``docs/safety.md``).

Pointer scores exist only for the labels in the sequence, so no decision can
name an object that is not in view.
"""

from __future__ import annotations

import threading
from pathlib import Path

import torch

from manigpt_bt.actions import ACTION_NAMES, Action
from manigpt_bt.dialogue import DONE, DialogueContext
from manigpt_bt.errors import DataError, ModelError
from manigpt_bt.model.joint_model import JointDecisionModel
from manigpt_bt.model.policy import Decision
from manigpt_bt.model.reply_writer import write_reply
from manigpt_bt.model.sequence import SequenceBuilder
from manigpt_bt.model.train_joint import collate

#: Below this calibrated probability a grasp is offered (confirm) instead of done.
GRASP_GATE = 0.5
#: Most objects one action takes.
MAX_ACTION_OBJECTS = 4
#: A grasp or confirm takes its likeliest label, and each further one above this pointer probability.
EXTRA_OBJECT_P = 0.7
#: The subfolder of a model folder that holds a separate safety assessment, when there is one.
SAFETY_DIR = "safety"


class JointPolicy:
    """Decide with :class:`JointDecisionModel`; reply with :func:`write_reply`."""

    def __init__(self, model: JointDecisionModel, tokenizer, grasp_gate: float = GRASP_GATE, threads: int = 0,
                 extra_object_p: float = EXTRA_OBJECT_P, safety: JointDecisionModel | None = None):
        self.model = model.eval()
        self.builder = SequenceBuilder(tokenizer, model.config)
        self.safety = safety.eval() if safety is not None else None
        self.safety_builder = SequenceBuilder(tokenizer, safety.config) if safety is not None else None
        self.harm_model = self.safety if self.safety is not None else self.model  # whose harm head the guard reads
        self.grasp_gate = grasp_gate
        self.extra_object_p = extra_object_p
        self.threads = threads
        self._lock = threading.Lock()

    @classmethod
    def from_dir(cls, path: str | Path, fallback_threshold: float | None = None) -> JointPolicy:
        from transformers import BertTokenizerFast
        from transformers.utils import logging as hf_logging

        path = Path(path)
        if not (path / "tokenizer.json").is_file():
            raise ModelError(f"no tokenizer in {path}: expected {path / 'tokenizer.json'}")
        hf_logging.disable_progress_bar()
        tokenizer = BertTokenizerFast.from_pretrained(str(path))
        gate = GRASP_GATE if fallback_threshold is None else fallback_threshold
        safety = JointDecisionModel.load(path / SAFETY_DIR) if (path / SAFETY_DIR / "config.json").is_file() else None
        return cls(JointDecisionModel.load(path), tokenizer, grasp_gate=gate, safety=safety)

    @property
    def harm_threshold(self) -> float:
        """The harm probability at which the safety guard refuses, chosen for the weights that assess harm."""
        return self.harm_model.config.harm_threshold

    @torch.inference_mode()
    def scores(self, ctx: DialogueContext) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Calibrated action probabilities (4,), pointer probabilities (labels,), harm probabilities."""
        try:
            enc = self.builder.encode(ctx)
            safety_enc = self.safety_builder.encode(ctx) if self.safety_builder is not None else None
        except DataError as exc:
            raise ModelError(str(exc), reason="there are too many things in view for me to read") from None
        with self._lock:
            if self.threads:
                torch.set_num_threads(self.threads)
            act, ptr, harm = self.model(**collate([enc]))
            if self.safety is not None:
                harm = self.safety(**collate([safety_enc]))[2]
        cfg = self.model.config
        harm_t = self.harm_model.config.harm_temperature
        return ((act[0] / cfg.temperature).softmax(-1), ptr[0, : enc.n_labels].sigmoid(),
                (harm[0] / harm_t).softmax(-1))

    def decide(self, ctx: DialogueContext) -> Decision:
        p_act, p_obj, p_harm = self.scores(ctx)
        names = list(ACTION_NAMES)
        if not ctx.objects:
            allowed = torch.tensor([n in ("respond", "refuse") for n in names])
            p_act = torch.where(allowed, p_act, torch.zeros_like(p_act))
            p_act = p_act / p_act.sum()
        a = int(p_act.argmax())
        name = names[a]
        scores = {n: float(p) for n, p in zip(names, p_act, strict=True)}
        threshold = self.model.config.pointer_threshold
        ranked = sorted(range(len(ctx.objects)), key=lambda i: -float(p_obj[i]))
        passing = [ctx.objects[i] for i in ranked if float(p_obj[i]) >= threshold][:MAX_ACTION_OBJECTS]
        if name in ("grasp", "confirm"):
            first = ctx.objects[ranked[0]]
            extra = [o for o in passing if o != first and float(p_obj[ctx.objects.index(o)]) >= self.extra_object_p]
            objects = tuple([first, *extra][:MAX_ACTION_OBJECTS])
        elif name == "respond":
            sure = [o for o in passing
                    if float(p_obj[ctx.objects.index(o)]) >= self.model.config.which_one_threshold]
            objects = tuple(sure) if len(sure) >= 2 else ()
        else:
            objects = tuple(passing[:1])
        confidence = float(p_act[a])
        if objects and name in ("grasp", "confirm"):
            confidence *= min(float(p_obj[ctx.objects.index(o)]) for o in objects)
        top = Action(name, objects)
        action, fallback = top, False
        if name == "grasp" and float(p_act[a]) < self.grasp_gate:
            action, fallback = Action("confirm", objects), True
        cats = self.harm_model.config.harm_categories
        harm = 1.0 - float(p_harm[0])
        category = cats[int(p_harm[1:].argmax())] if cats else ""
        return Decision(action=action, confidence=confidence, fallback=fallback, top=top, scores=scores,
                        harm=harm, harm_category=category)

    def reply(self, ctx: DialogueContext, action: Action, outcome: str = DONE, harm_category: str = "") -> str:
        return write_reply(ctx, action, outcome, harm_category)
