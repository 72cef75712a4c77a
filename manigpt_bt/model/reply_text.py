"""Replies as decoder steps and back: label mentions become whole-label copies.

A reply "Here's the water bottle." over labels [apple, water bottle] becomes the steps
``here ' s the <label 1> .``: labels in view are copied whole (so the reply spells them
exactly as the detector does), other words are WordPieces the decoder writes from its
vocabulary or copies from the query.
"""

from __future__ import annotations

import re
from collections import Counter

import torch

from manigpt_bt.model.modeling_manigpt import (
    BOS,
    EOS,
    KIND_LABEL,
    KIND_QUERY,
    KIND_VOCAB,
    N_SPECIAL,
    UNK,
    ReplyTargets,
)

Step = tuple[str, int]  # ("L", label index) or ("W", WordPiece id)


def label_pattern(labels: list[str]) -> re.Pattern | None:
    if not labels:
        return None
    alts = sorted({re.escape(lab.lower()) for lab in labels}, key=len, reverse=True)
    return re.compile(r"\b(" + "|".join(alts) + r")(?:e?s)?\b", re.IGNORECASE)


def reply_steps(reply: str, labels: list[str], tokenizer) -> list[Step]:
    """Steps of ``reply``: ``("L", i)`` for a mention of label ``i``, ``("W", id)`` for other WordPieces."""
    index = {lab.lower(): i for i, lab in enumerate(labels)}
    pattern = label_pattern(labels)
    steps: list[Step] = []
    pos = 0
    for m in (pattern.finditer(reply) if pattern else []):
        steps += [("W", t) for t in tokenizer.encode(reply[pos:m.start()], add_special_tokens=False)]
        steps.append(("L", index[m.group(1).lower()]))
        pos = m.end()
    steps += [("W", t) for t in tokenizer.encode(reply[pos:], add_special_tokens=False)]
    return steps


def build_reply_vocab(all_steps: list[list[Step]], min_count: int = 2, max_size: int = 6000) -> list[int]:
    """WordPiece ids the decoder writes itself: those common in training replies."""
    counts = Counter(t for steps in all_steps for kind, t in steps if kind == "W")
    return [t for t, c in counts.most_common(max_size) if c >= min_count]


def make_targets(batch_steps: list[list[Step]], q_ids: torch.Tensor, q_mask: torch.Tensor, n_labels: int,
                 vocab_index: dict[int, int], vocab_size: int, max_steps: int) -> ReplyTargets:
    """Teacher-forcing inputs and the set of correct outputs at each step (B, T, V + N + L)."""
    B, L = q_ids.shape
    T = min(max(len(s) for s in batch_steps) + 1, max_steps + 1)
    in_kind = torch.zeros(B, T, dtype=torch.long)
    in_index = torch.zeros(B, T, dtype=torch.long)
    gold = torch.zeros(B, T, vocab_size + n_labels + L, dtype=torch.bool)
    mask = torch.zeros(B, T)
    for b, steps in enumerate(batch_steps):
        steps = steps[: T - 1]
        in_kind[b, 0], in_index[b, 0] = KIND_VOCAB, BOS
        q = [int(x) for x in q_ids[b][q_mask[b]]]
        for t, (kind, value) in enumerate(steps):
            if kind == "L":
                gold[b, t, vocab_size + value] = True
                nxt = (KIND_LABEL, value)
            else:
                vid = vocab_index.get(value)
                if vid is not None:
                    gold[b, t, vid] = True
                for j, qid in enumerate(q):
                    if qid == value:
                        gold[b, t, vocab_size + n_labels + j] = True
                if vid is None and value not in q:
                    gold[b, t, UNK] = True
                nxt = (KIND_VOCAB, vid) if vid is not None else ((KIND_QUERY, q.index(value)) if value in q else (KIND_VOCAB, UNK))
            mask[b, t] = 1
            if t + 1 < T:
                in_kind[b, t + 1], in_index[b, t + 1] = nxt
        end = len(steps)
        if end < T:
            gold[b, end, EOS] = True
            mask[b, end] = 1
    return ReplyTargets(in_kind, in_index, gold, mask)


_NO_SPACE_BEFORE = re.compile(r"\s+([.,!?;:%)\]])")
_APOSTROPHE = re.compile(r"(\w) ' (s|t|re|ll|ve|d|m)\b")
_SENTENCE_START = re.compile(r"(^|[.!?]\s+)([a-z])")
_PRONOUN_I = re.compile(r"\bi\b(?=$|[\s'’.,!?])")


def detokenize(pieces: list[str]) -> str:
    """Join WordPieces and copied labels into a readable sentence."""
    words: list[str] = []
    for p in pieces:
        if p.startswith("##") and words:
            words[-1] += p[2:]
        else:
            words.append(p)
    text = " ".join(words)
    text = _APOSTROPHE.sub(r"\1'\2", text)
    text = _NO_SPACE_BEFORE.sub(r"\1", text)
    text = re.sub(r"([(\[])\s+", r"\1", text)
    text = re.sub(r"\s+-\s+", " - ", text)
    text = _SENTENCE_START.sub(lambda m: m.group(1) + m.group(2).upper(), text)
    text = _PRONOUN_I.sub("I", text)  # the encoder's WordPiece vocabulary is lowercase
    return text.strip()


__all__ = ["Step", "reply_steps", "build_reply_vocab", "make_targets", "detokenize", "N_SPECIAL"]
