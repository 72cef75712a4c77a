"""Turning a dialogue context into the embedded model's inputs.

The frozen encoder gives token states of the query and sentence embeddings of the query,
the scene, every visible label and every earlier turn. Lexical and history features per
label (does the query name it, with a typo; does it name it to rule it out; was it in the last
action; did the last reply offer it) are computed from the strings: they let the head ground
references exactly and carry the dialogue state (a "yes" after ``confirm(x)`` means ``x``).
"""

from __future__ import annotations

import difflib
import os
import pickle
import random
import re
from collections.abc import Collection
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import torch

from manigpt_bt.actions import ACTION_NAMES, parse_action
from manigpt_bt.dialogue import DONE, DialogueContext
from manigpt_bt.errors import DataError
from manigpt_bt.model.lexical import lexical_features, mention_score, words
from manigpt_bt.model.lexical import stem as _stem
from manigpt_bt.model.prompt import clean_utterance

if TYPE_CHECKING:
    from manigpt_bt.model.knowledge_index import KnowledgeIndex

HISTORY_TURNS = 4  # turns of history the head sees, most recent first
MAX_QUERY_TOKENS = 48
MAX_LABELS = 24
_PER_TURN = 3  # in_action, in_ai, in_human
LABEL_FEATURES = 6 + _PER_TURN * HISTORY_TURNS

#: A word or two that rules out what follows ("the mug, not the fork", "leave the plant mister",
#: "rather than the bucket", "I don't want the apple"), then at most one determiner and the words
#: named (up to the next punctuation). A sentence embedding barely tells "not the fork" from "the
#: fork"; this column does.
_DET = r"(?:the|my|your|a|an|that|this|those|these|any|some)"
_EXCLUDING = re.compile(
    r"(?<![a-z0-9'])(?P<cue>not|leave|forget|skip|except|excluding|without|besides|rather than|instead of|"
    r"other than|apart from|never mind|anything but|everything but|no need for|don'?t (?:want|need)|"
    r"do not (?:want|need)|already (?:got|have|has))\s+(?:" + _DET + r"\s+)?(?P<named>[a-z0-9][a-z0-9' -]*)")
#: The name first, then words that leave it where it is ("the kettle's fine where it is", "the
#: towel can stay there").
_LEFT_BE = re.compile(
    r"(?<![a-z0-9'])" + _DET + r"\s+(?P<named>[a-z0-9][a-z0-9 -]*?)(?:'s|\s+is|\s+are|\s+can|\s+could)\s+"
    r"(?:stay|fine|ok|okay|good)\s+(?:where|there|put)")
#: Before a cue, these undo it: "don't forget the keys" asks for the keys.
_UNDOING = re.compile(r"(?:\bdon'?t|\bdo not|\bnever)\s+$")
#: Where a request that states two needs splits ("it's cold in here and the desk is too shiny for
#: the mouse"): punctuation, a dash, and the words that join one need to the next.
_CLAUSE_BREAK = re.compile(
    r"[,.;:!?&()\u2014\u2013]+|\s-+\s|\b(?:and|plus|also|meanwhile|besides|first(?:ly)?|second(?:ly)?|"
    r"at the same time|as well as|on top of that|(?:one more|another) thing)\b")
MAX_CLAUSES = 6


def shorten(text: str, head: int = 16, tail: int = 32) -> str:
    """Long rambles keep their first and last words: requests sit at either end."""
    text = clean_utterance(text)
    parts = text.split()
    if len(parts) <= head + tail:
        return text
    return " ".join(parts[:head] + ["…"] + parts[-tail:])


def _same_word(a: str, b: str) -> bool:
    if _stem(a) == _stem(b):
        return True
    return len(a) >= 4 and a[:1] == b[:1] and difflib.SequenceMatcher(None, a, b).ratio() >= 0.8


def _names(lw: list[str], named: list[str], at_end: bool) -> bool:
    """Whether ``named`` (words) names the label of words ``lw``: the label, or its last words,
    starting it (one adjective may come first) or, ``at_end``, ending it."""
    for j in range(len(lw), 0, -1):
        spans = [named[-j:]] if at_end else [named[skip:skip + j] for skip in (0, 1)]  # "not the blue mug"
        if any(len(span) == j and all(_same_word(a, b) for a, b in zip(lw[-j:], span, strict=True)) for span in spans):
            return True
    return False


def excluded_labels(labels: list[str], query: str) -> np.ndarray:
    """Per label, 1.0 when ``query`` names it to rule it out: right after a cue ("not the fork" for a
    hand fork) or right before words that leave it where it is; typos allowed. The query is parsed
    once for all the labels."""
    text = query.lower()
    after_cue = [words(m.group("named")) for m in _EXCLUDING.finditer(text) if not _UNDOING.search(text[:m.start()])]
    before_verb = [words(m.group("named")) for m in _LEFT_BE.finditer(text)]
    out = np.zeros(len(labels), dtype=np.float32)
    for i, label in enumerate(labels):
        lw = words(label)
        if any(_names(lw, n, at_end=False) for n in after_cue) or any(_names(lw, n, at_end=True) for n in before_verb):
            out[i] = 1.0
    return out


def need_clauses(query: str) -> list[str]:
    """The parts of ``query`` that may each state a need, in order (at most :data:`MAX_CLAUSES`, each
    of two words or more); none when it does not split. A sentence embedding of "it's cold in here
    and the desk is too shiny for the mouse" sits between the two needs and near neither, so the
    knowledge columns also compare each part on its own (:meth:`Embedder.collate`)."""
    parts = [" ".join(p.split()) for p in _CLAUSE_BREAK.split(query.lower())]
    parts = [p for p in parts if len(words(p)) >= 2]
    return parts[:MAX_CLAUSES] if len(parts) >= 2 else []


def excluded(label: str, query: str) -> float:
    """:func:`excluded_labels` of one label."""
    return float(excluded_labels([label], query)[0])


@dataclass
class Features:
    """Inputs of one decision, encoder outputs still as texts to embed.

    ``texts`` are embedded by the caller: index 0 is the query, 1 the scene, then the labels,
    then the history (human, ai) pairs.
    """

    query: str
    scene: str
    labels: list[str]
    hist_human: list[str]  # most recent first, len ≤ HISTORY_TURNS
    hist_ai: list[str]
    hist_action: list[int]  # action index, most recent first
    hist_failed: list[float]
    label_feats: np.ndarray  # (N, LABEL_FEATURES) without the cosine column filled
    excluded: np.ndarray  # (N,) the query rules the label out (the batch's last label column)
    # Filled by :func:`annotate` when the model uses the knowledge index:
    owners: list[int] = field(default_factory=list)  # knowledge-base entry of each label, -1 unknown
    kb_feats: np.ndarray | None = None  # (N, KB_LABEL_FEATURES), string columns only
    named_absent: float = 0.0  # the query names an object type that is not in view
    clauses: list[str] = field(default_factory=list)  # :func:`need_clauses` of the query


def annotate(f: Features, index: KnowledgeIndex, rng: random.Random | None = None) -> Features:
    """Add the knowledge-base string features to ``f``; ``rng`` (training) forgets random labels."""
    from manigpt_bt.model.knowledge_index import forget_some

    owners = [index.owner_of(label) for label in f.labels]
    if rng is not None:
        owners = forget_some(owners, rng)
    f.owners = owners
    f.kb_feats, f.named_absent = index.string_features(f.query, f.labels, owners)
    return f


def featurize(ctx: DialogueContext) -> Features:
    """Strings and hand-computed features of a context (no encoder call)."""
    labels = list(ctx.objects)[:MAX_LABELS]
    query = shorten(ctx.query)
    turns = list(reversed(ctx.history[-HISTORY_TURNS:]))
    feats = np.zeros((len(labels), LABEL_FEATURES), dtype=np.float32)
    acts, failed, hh, ha = [], [], [], []
    turn_sets = []
    for turn in turns:
        try:
            action = parse_action(turn.action)
            act_idx, objs = ACTION_NAMES.index(action.name), {o.lower() for o in action.objects}
        except DataError:
            act_idx, objs = ACTION_NAMES.index("respond"), set()
        acts.append(act_idx)
        failed.append(0.0 if (turn.outcome or DONE) == DONE else 1.0)
        hh.append(shorten(turn.human))
        ha.append(shorten(turn.ai))
        turn_sets.append((objs, {_stem(w) for w in words(turn.ai)}, {_stem(w) for w in words(turn.human)}))
    for i, label in enumerate(labels):
        feats[i, 1:5] = lexical_features(label, query)
        feats[i, 5] = 1.0  # bias column: a real label (padding rows stay 0)
        for k, (objs, ai_words, human_words) in enumerate(turn_sets):
            base = 6 + _PER_TURN * k
            feats[i, base] = 1.0 if label.lower() in objs else 0.0
            feats[i, base + 1] = mention_score(label, ai_words)
            feats[i, base + 2] = mention_score(label, human_words)
    return Features(query, ctx.scene or "a room", labels, hh, ha, acts, failed, feats, excluded_labels(labels, query),
                    clauses=need_clauses(query))


@dataclass
class Batch:
    """Padded model inputs. B batch, L query tokens, N labels, K history turns, D=384.

    q_tokens (B, L, D), q_mask (B, L), q_ids (B, L), q_sent (B, D), scene (B, D),
    labels (B, N, D), label_mask (B, N), label_feats (B, N, F), hist_human/hist_ai (B, K, D),
    hist_action (B, K) long, hist_failed (B, K), hist_mask (B, K).
    """

    q_tokens: torch.Tensor
    q_mask: torch.Tensor
    q_ids: torch.Tensor
    q_sent: torch.Tensor
    scene: torch.Tensor
    labels: torch.Tensor
    label_mask: torch.Tensor
    label_feats: torch.Tensor
    hist_human: torch.Tensor
    hist_ai: torch.Tensor
    hist_action: torch.Tensor
    hist_failed: torch.Tensor
    hist_mask: torch.Tensor
    global_feats: torch.Tensor | None = None  # (B, GLOBAL_FEATURES) when the knowledge index is used
    q_below: torch.Tensor | None = None  # (B, L, D) query states entering the encoder's top layer (tuned copy)
    clause_feats: torch.Tensor | None = None  # (B, N, CLAUSE_FEATURES) when the embedder computes them


def _flat(rows: list[torch.Tensor], dtype: torch.dtype, width: int = 0) -> tuple[torch.Tensor, torch.Tensor]:
    """Row lengths and the rows concatenated (how a cache is stored)."""
    lengths = torch.tensor([len(r) for r in rows], dtype=torch.long)
    if not rows:
        return lengths, torch.zeros((0, width) if width else (0,), dtype=dtype)
    return lengths, torch.cat(rows)


def _save_atomic(obj: dict, path: str | Path) -> None:
    """Write beside ``path`` and rename over it: two runs sharing a cache (heads trained side by
    side) then read either the old file or the new one, never one half written."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        torch.save(obj, tmp)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


class Embedder:
    """Sentence/token encodings by text, cached; the one path to the encoder for features."""

    def __init__(self, encoder, cache_size: int = 50_000, knowledge: KnowledgeIndex | None = None):
        self.encoder = encoder
        self.knowledge = knowledge
        self.cache: dict[str, tuple[torch.Tensor, torch.Tensor, torch.Tensor]] = {}
        self.cache_size = cache_size
        self.keep_below_top = False  # set when a model tunes its own top layer: queries keep `below`
        self.below: dict[str, torch.Tensor] = {}  # text → (n, 384) states entering the top layer
        self.with_clauses = False  # set when a model reads the clause columns: the parts of each query are encoded

    def add(self, texts: list[str], batch_size: int = 128, progress: bool = False,
            below_top_for: Collection[str] = ()) -> None:
        """Encode every text not yet cached (shortest first, so padding is small), and keep the states
        entering the encoder's top layer for the texts in ``below_top_for`` (a tuned top layer reads
        them). One pass serves both: the states below the top are a by-product of the encoding, and
        a second encoder call per decision costs more than the head that reads them."""
        for t in texts:  # least recently used first: what this call needs is never what it evicts
            if t in self.cache:
                self.cache[t] = self.cache.pop(t)
        want_below = {t for t in below_top_for if t not in self.below}
        todo = sorted({t for t in texts if t not in self.cache} | want_below, key=len)
        it = range(0, len(todo), batch_size)
        if progress:
            from tqdm import tqdm

            it = tqdm(it, desc="encoding texts", unit="batch")
        for start in it:
            chunk = todo[start:start + batch_size]
            below = [t in want_below for t in chunk]
            enc = self.encoder.encode(chunk, max_tokens=MAX_QUERY_TOKENS + 2, below_top=any(below))
            for j, text in enumerate(chunk):
                n = int(enc.mask[j].sum())
                self.cache[text] = (enc.sentence[j].to(torch.float16).clone(),
                                    enc.tokens[j, :n].to(torch.float16).clone(),
                                    enc.ids[j, :n].to(torch.int32).clone())
                if below[j]:
                    self.below[text] = enc.below_top[j, :n].to(torch.float16).clone()
        if len(self.cache) > self.cache_size and not progress:
            # Inference-time bound: drop the oldest entries (dicts keep insertion order).
            for key in list(self.cache)[: len(self.cache) - self.cache_size]:
                del self.cache[key]
                self.below.pop(key, None)

    def save(self, path: str | Path) -> None:
        """Write the cache as a few flat tensors (fast to load; keyed by text)."""
        texts = list(self.cache)
        sent = torch.stack([self.cache[t][0] for t in texts]) if texts else torch.zeros(0, 384, dtype=torch.float16)
        lengths, tokens = _flat([self.cache[t][1] for t in texts], torch.float16, 384)
        _, ids = _flat([self.cache[t][2] for t in texts], torch.int32)
        _save_atomic({"texts": texts, "sentence": sent, "lengths": lengths, "tokens": tokens, "ids": ids}, path)

    def save_below_top(self, path: str | Path) -> None:
        """Write the below-top-layer states (training only: the queries') the same way."""
        texts = [t for t in self.cache if t in self.below]
        lengths, tokens = _flat([self.below[t] for t in texts], torch.float16, 384)
        _save_atomic({"texts": texts, "lengths": lengths, "below_top": tokens}, path)

    def load(self, path: str | Path) -> int:
        """Add a saved cache (either kind); returns the number of texts read."""
        try:
            data = torch.load(path, weights_only=False)
        except (OSError, RuntimeError, EOFError, pickle.UnpicklingError) as e:
            raise DataError(f"unreadable encoding cache ({e}); delete it to encode the texts again", where=str(path)) from e
        offsets = torch.cat([torch.zeros(1, dtype=torch.long), data["lengths"].cumsum(0)])
        below = "below_top" in data
        for i, text in enumerate(data["texts"]):
            a, b = int(offsets[i]), int(offsets[i + 1])
            if below:
                if text in self.cache:  # states without their text's encoding would be unusable
                    self.below[text] = data["below_top"][a:b]
            else:
                self.cache[text] = (data["sentence"][i], data["tokens"][a:b], data["ids"][a:b])
        return len(data["texts"])

    def sentence(self, text: str) -> torch.Tensor:
        return self.cache[text][0].float()

    def collate(self, items: list[Features], hide_closest_needs: int = 0) -> Batch:
        """Pad ``items`` into a batch; ``hide_closest_needs`` is the knowledge-index training noise."""
        needed = []
        for f in items:
            needed += [f.query, f.scene, *f.labels, *f.hist_human, *f.hist_ai]
            if self.with_clauses:
                needed += f.clauses
        self.add(needed, below_top_for=[f.query for f in items] if self.keep_below_top else ())
        B = len(items)
        D = 384
        L = max(min(len(self.cache[f.query][1]), MAX_QUERY_TOKENS + 2) for f in items)
        N = max(max(len(f.labels) for f in items), 1)
        K = HISTORY_TURNS
        q_tokens = torch.zeros(B, L, D)
        q_mask = torch.zeros(B, L, dtype=torch.bool)
        q_ids = torch.zeros(B, L, dtype=torch.long)
        q_sent = torch.zeros(B, D)
        scene = torch.zeros(B, D)
        labels = torch.zeros(B, N, D)
        label_mask = torch.zeros(B, N, dtype=torch.bool)
        kb = self.knowledge
        # The exclusion column comes last, so a head trained before it existed reads the others as it did.
        n_feats = LABEL_FEATURES + (kb.n_label_features if kb is not None else 0) + 1
        label_feats = torch.zeros(B, N, n_feats)
        hist_human = torch.zeros(B, K, D)
        hist_ai = torch.zeros(B, K, D)
        hist_action = torch.zeros(B, K, dtype=torch.long)
        hist_failed = torch.zeros(B, K)
        hist_mask = torch.zeros(B, K, dtype=torch.bool)
        q_below = torch.zeros(B, L, D) if self.keep_below_top else None
        for b, f in enumerate(items):
            sent, toks, ids = self.cache[f.query]
            n = min(len(toks), L)
            q_tokens[b, :n] = toks[:n].float()
            if q_below is not None:
                q_below[b, :n] = self.below[f.query][:n].float()
            q_ids[b, :n] = ids[:n].long()
            q_mask[b, :n] = True
            q_sent[b] = sent.float()
            scene[b] = self.sentence(f.scene)
            nl = len(f.labels)
            if nl:
                labels[b, :nl] = torch.stack([self.sentence(x) for x in f.labels])
                label_mask[b, :nl] = True
                lf = torch.from_numpy(f.label_feats)
                lf[:, 0] = labels[b, :nl] @ q_sent[b]  # frozen-encoder cosine similarity
                label_feats[b, :nl, :LABEL_FEATURES] = lf
                label_feats[b, :nl, -1] = torch.from_numpy(f.excluded)
            for k in range(len(f.hist_human)):
                hist_human[b, k] = self.sentence(f.hist_human[k])
                hist_ai[b, k] = self.sentence(f.hist_ai[k])
                hist_action[b, k] = f.hist_action[k]
                hist_failed[b, k] = f.hist_failed[k]
                hist_mask[b, k] = True
        global_feats = clause_feats = None
        if kb is not None:
            global_feats = self._knowledge_columns(items, q_sent, label_feats, hide_closest_needs)
            if self.with_clauses:
                clause_feats = self._clause_columns(items, N, hide_closest_needs)
        return Batch(q_tokens, q_mask, q_ids, q_sent, scene, labels, label_mask, label_feats,
                     hist_human, hist_ai, hist_action, hist_failed, hist_mask, global_feats, q_below, clause_feats)

    def _clause_columns(self, items: list[Features], n_labels: int, hide_closest_needs: int) -> torch.Tensor:
        """The knowledge index's columns of each query's parts (zeros for a query that does not split)."""
        from manigpt_bt.model.knowledge_index import CLAUSE_FEATURES

        out = torch.zeros(len(items), n_labels, CLAUSE_FEATURES)
        parts = [c for f in items for c in f.clauses]
        if not parts:
            return out
        sent = torch.stack([self.sentence(c) for c in parts])
        cols = self.knowledge.clause_features(sent, [len(f.clauses) for f in items], [f.owners for f in items],
                                              hide_closest_needs)
        for b, f in enumerate(items):
            out[b, :len(f.labels)] = cols[b]
        return out

    def _knowledge_columns(self, items: list[Features], q_sent: torch.Tensor, label_feats: torch.Tensor,
                           hide_closest_needs: int) -> torch.Tensor:
        """Fill the knowledge columns of ``label_feats`` in place; return the per-turn ones."""
        kb = self.knowledge
        for f in items:
            if f.kb_feats is None:
                annotate(f, kb)
        per_label, glob = kb.embedding_features(q_sent, [f.owners for f in items], hide_closest_needs)
        c = LABEL_FEATURES
        for b, f in enumerate(items):
            nl = len(f.labels)
            if not nl:
                continue
            cols = torch.from_numpy(f.kb_feats).clone()
            cols[:, 0] = torch.tensor([1.0 if o >= 0 else 0.0 for o in f.owners])
            cols[:, 1:4] = per_label[b]
            label_feats[b, :nl, c:-1] = cols
            glob[b, 2] = f.named_absent
        return glob

