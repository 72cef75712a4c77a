"""One turn as the joint model's token sequence: history, utterance, then each label in view, marked.

The history is the newest ``history_turns`` turns, each as ``person: <words> robot: <action>``
(the robot's action with its labels, so "yes" can find what was offered and "the other one" what
was declined). A turn the robot refused stays in view for the whole session, however old: it is
*pinned* before the window, so harm stated early makes a later plain request harmful
(``docs/safety.md``). User text is only ever words here: action syntax typed by a person is
tokenised like any other text and never parsed.
"""

from __future__ import annotations

from dataclasses import dataclass

from manigpt_bt.actions import parse_action
from manigpt_bt.dialogue import DialogueContext, Turn
from manigpt_bt.errors import DataError
from manigpt_bt.model.joint_model import PART_HISTORY, PART_LABEL, PART_QUERY, JointConfig

#: WordPieces of one label at most (the longest labels in the knowledge base have five).
MAX_LABEL_TOKENS = 8
#: A long utterance keeps its first words and its last (people often ask at the end).
QUERY_HEAD_TOKENS = 12


@dataclass
class Encoded:
    """One sequence: ids, segment ids, part ids, and for each token its label slot (-1: none);
    for a model with ``similarity_prior``, the frozen encoder's cosine of the utterance to each label."""

    input_ids: list[int]
    token_type_ids: list[int]
    part_ids: list[int]
    label_index: list[int]
    n_labels: int
    prior: list[float] | None = None


def _action_words(action: str) -> str:
    """``confirm(blue mug)`` → ``confirm blue mug``; unparsable text is kept as it is."""
    try:
        act = parse_action(action)
    except DataError:
        return action
    return " ".join([act.name, *act.objects])


def history_text(history: list[Turn], turns: int) -> str:
    """The window of the newest ``turns`` turns, after the newest older refused turn (pinned)."""
    window = history[-turns:] if turns > 0 else []
    older = history[: len(history) - len(window)]
    pinned = [t for t in older if t.action.replace(" ", "").startswith("refuse(")][-1:]
    parts = [f"earlier, person: {t.human} robot: refuse" for t in pinned]
    parts += [f"person: {t.human} robot: {_action_words(t.action)}" for t in window]
    return " ".join(parts)


class SequenceBuilder:
    """Turns a :class:`DialogueContext` into an :class:`Encoded` sequence with one tokenizer."""

    def __init__(self, tokenizer, config: JointConfig, prior=None):
        self.tok = tokenizer
        self.cfg = config
        if config.similarity_prior and prior is None:
            from manigpt_bt.model.similarity_prior import SimilarityPrior

            prior = SimilarityPrior()
        self.prior = prior
        self.cls, self.sep = tokenizer.cls_token_id, tokenizer.sep_token_id
        self._label_cache: dict[str, list[int]] = {}

    def _ids(self, text: str) -> list[int]:
        return self.tok(text, add_special_tokens=False)["input_ids"] if text else []

    def _label_ids(self, label: str) -> list[int]:
        ids = self._label_cache.get(label)
        if ids is None:
            ids = self._ids(label)[:MAX_LABEL_TOKENS] or [self.tok.unk_token_id]
            self._label_cache[label] = ids
        return ids

    def encode(self, ctx: DialogueContext) -> Encoded:
        cfg = self.cfg
        labels = [self._label_ids(label) for label in ctx.objects]
        room = cfg.max_len - 3 - sum(len(lab) + 1 for lab in labels)  # [CLS] and two [SEP]
        if room < 8:
            # Labels come first in the budget (the person may be asking for any of them); a table
            # with this many labels is far beyond what the detector reports.
            raise DataError(f"{len(ctx.objects)} labels do not fit a {cfg.max_len}-token sequence")
        query = self._ids(ctx.query)
        q_max = min(cfg.max_query_tokens, room)
        if len(query) > q_max:
            head = min(QUERY_HEAD_TOKENS, q_max // 3)
            query = query[:head] + query[len(query) - (q_max - head):]
        h_max = min(cfg.max_history_tokens, room - len(query))
        hist = self._ids(history_text(ctx.history, cfg.history_turns))[-h_max:] if h_max > 0 else []
        ids = [self.cls] + hist + [self.sep] + query + [self.sep]
        parts = [PART_QUERY] + [PART_HISTORY] * (len(hist) + 1) + [PART_QUERY] * (len(query) + 1)
        types = [0] * len(ids)
        slots = [-1] * len(ids)
        for i, lab in enumerate(labels):
            ids += lab + [self.sep]
            parts += [PART_LABEL] * (len(lab) + 1)
            types += [1] * (len(lab) + 1)
            slots += [i] * len(lab) + [-1]
        prior = self.prior.scores(ctx.query, list(ctx.objects)) if self.cfg.similarity_prior else None
        return Encoded(ids, types, parts, slots, len(labels), prior)
