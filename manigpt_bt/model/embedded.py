"""The embedded default Mani-GPT policy: frozen MiniLM + the trained head, on the CPU.

Action decoding follows the grammar ``grasp(l+) | confirm(l+) | respond() | refuse()`` over
the labels in view: the action is the argmax of four logits, and for grasp/confirm the
objects are the ``k`` likeliest labels, ``k`` the argmax of the count head (those after the
first only above p 0.1). A model without a count head takes the most likely label and any other
whose "in the action" probability passes 0.7. Labels are the model's inputs, never its
vocabulary, so it cannot name an object that is not there.

A model folder may hold more heads in ``members/<name>/``, trained the same way with other
seeds. The decision then averages every head's action and count log-probabilities and object
logits; the reply comes from the main head. The heads share the frozen encoder, so each extra one
costs about a millisecond.
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from pathlib import Path

import torch

from manigpt_bt.actions import ACTION_NAMES, OBJECT_ACTIONS, Action
from manigpt_bt.data.records import article, is_plural
from manigpt_bt.data.replies import agree_singular
from manigpt_bt.dialogue import DONE, DialogueContext
from manigpt_bt.errors import ModelError
from manigpt_bt.model.encoder import shared_encoder
from manigpt_bt.model.features import Embedder, annotate, featurize
from manigpt_bt.model.knowledge_index import INDEX_FILE, KnowledgeIndex
from manigpt_bt.model.modeling_manigpt import (
    EOS,
    KIND_LABEL,
    KIND_QUERY,
    KIND_VOCAB,
    LOAD_ERRORS,
    MAX_OBJECTS,
    N_SPECIAL,
    UNK,
    ManiGptModel,
)
from manigpt_bt.model.policy import Decision
from manigpt_bt.model.reply_text import detokenize

#: Words that cannot end a reply cut short at a repeated object.
_DANGLING = frozenset({"a", "an", "some", "the", ",", "and", "or"})
#: Without a count head: how sure the model must be to add a second (third, ...) object. Above
#: 0.5 because handing over an extra thing nobody asked for is the commonest miss on people's
#: phrasings ("my phone's on 3 %" -> the charger *and* the headphones); on the hand-written
#: development sets 0.7 gained 1-5 points over 0.5 and cost nothing on the generated test split.
EXTRA_OBJECT_P = 0.7
#: With a count head: a label below this probability never fills the count. "The mug and a spoon"
#: with no spoon in view is counted as two, and the likeliest other label then has p ~0.001; 0.1
#: cost 1 of 3,036 validation turns and none of the hand-written development sets.
COUNTED_OBJECT_MIN_P = 0.1
MEMBERS_DIR = "members"  # subfolder of a model folder with the ensemble's other heads
#: Config fields that decide what a head reads: every member must agree with the main head on them.
_INPUT_FIELDS = ("use_tokens", "use_lexical", "use_similarity", "bilinear", "label_features", "global_features",
                 "count_head", "exclusion_feature", "clause_feature")


def decode_action(act_logits: torch.Tensor, obj_logits: torch.Tensor, labels: list[str],
                  count_logits: torch.Tensor | None = None) -> tuple[Action, float, dict]:
    """Grammar-constrained decoding of one example; returns the action and its probability.

    ``act_logits`` (4,), ``obj_logits`` (N,) over ``labels``, ``count_logits`` (MAX_OBJECTS,) for
    1..MAX_OBJECTS objects or None.
    """
    p_act = act_logits.softmax(-1)
    names = list(ACTION_NAMES)
    if not labels:  # nothing in view: only respond/refuse are in the grammar
        allowed = torch.tensor([n not in OBJECT_ACTIONS for n in names])
        p_act = torch.where(allowed, p_act, torch.zeros_like(p_act))
        p_act = p_act / p_act.sum()
    a = int(p_act.argmax())
    name = names[a]
    scores = {n: float(p) for n, p in zip(names, p_act, strict=True)}
    if name not in OBJECT_ACTIONS:
        return Action(name), float(p_act[a]), scores
    p_obj = obj_logits[: len(labels)].sigmoid()
    order = [int(i) for i in torch.argsort(p_obj, descending=True)]
    if count_logits is not None:
        # Only counts the view can hold: "two things" with one label in view hands over that one.
        k = int(count_logits[: min(len(labels), MAX_OBJECTS)].argmax()) + 1
        chosen = order[:1] + [i for i in order[1:k] if p_obj[i] > COUNTED_OBJECT_MIN_P]
        scores[f"count:{k}"] = float(count_logits.softmax(-1)[k - 1])
    else:
        chosen = order[:1] + [i for i in order[1:MAX_OBJECTS] if p_obj[i] > EXTRA_OBJECT_P]
    p_set = 1.0
    for i in range(len(labels)):
        p_set *= float(p_obj[i]) if i in chosen else float(1 - p_obj[i])
    for i in chosen:
        scores[f"object:{labels[i]}"] = float(p_obj[i])
    return Action(name, tuple(labels[i] for i in sorted(chosen))), float(p_act[a]) * p_set, scores


class EmbeddedPolicy:
    """Implements :class:`~manigpt_bt.model.policy.Policy` with a :class:`ManiGptModel`.

    ``fallback_threshold``: below this confidence a ``grasp`` becomes ``confirm`` of the same
    objects (ask before acting, KnowNo-style). ``refuse`` is never overridden.
    ``bf16_encoder``: run the frozen encoder in bfloat16 where the CPU does so natively (most of a
    decision's time is the encoder; the model card gives the speed and the scores with it).
    """

    def __init__(self, model: ManiGptModel, fallback_threshold: float | None = None, threads: int = 1,
                 knowledge: KnowledgeIndex | None = None, members: Sequence[ManiGptModel] = (),
                 bf16_encoder: bool = True):
        # One intra-op thread: the head's matrices are small, and on a two-core robot computer
        # shared with the tick loop and the planner, more threads spin-wait instead of working.
        torch.set_num_threads(threads)
        self.model = model.eval()
        self.encoder = shared_encoder(bf16=bf16_encoder)
        words = self.encoder.word_embeddings  # one float32 copy for every head (a bf16 encoder makes one)
        self.model.attach_word_embeddings(words)
        for i, member in enumerate(members):
            differ = [f for f in _INPUT_FIELDS if getattr(member.config, f) != getattr(model.config, f)]
            if differ:
                raise ModelError(f"ensemble member {i + 1} reads other inputs than the main head "
                                 f"({', '.join(differ)} differ); train it with the same settings")
            member.eval().attach_word_embeddings(words)
        self.members = list(members)
        if model.config.global_features and knowledge is None:
            raise ModelError("this model reads the knowledge index, and none was given "
                             f"(it ships beside the weights as {INDEX_FILE})")
        self.knowledge = knowledge
        self.embedder = Embedder(self.encoder, knowledge=knowledge)
        # A head with its own top layer reads the states below it; the others ignore them.
        self.embedder.keep_below_top = any(m.config.tune_top_layer for m in (model, *members))
        self.embedder.with_clauses = model.config.clause_feature
        self.tokenizer = self.encoder.tokenizer
        self.fallback_threshold = (model.config.fallback_threshold if fallback_threshold is None
                                   else fallback_threshold)
        self._lock = threading.Lock()
        self._last: tuple | None = None  # stage-1 states of the last decision, reused by reply()

    @classmethod
    def from_dir(cls, path: str | Path, fallback_threshold: float | None = None,
                 bf16_encoder: bool = True) -> EmbeddedPolicy:
        path = Path(path)
        if not (path / "config.json").is_file():
            raise ModelError(f"no model at {path}: expected config.json and model.safetensors "
                             "(train one with `manigpt-bt train --config configs/embedded.yaml`)")
        model = cls._load_head(path)
        knowledge = KnowledgeIndex.load(path) if model.config.global_features else None
        members = [cls._load_head(d) for d in sorted((path / MEMBERS_DIR).glob("*")) if d.is_dir()]
        return cls(model, fallback_threshold, knowledge=knowledge, members=members, bf16_encoder=bf16_encoder)

    @staticmethod
    def _load_head(path: Path) -> ManiGptModel:
        try:
            return ManiGptModel.from_pretrained(str(path), local_files_only=True)
        except LOAD_ERRORS as exc:
            raise ModelError(f"cannot load the model at {path}: {exc}") from None

    def forget(self, labels: set[str]) -> int:
        """Drop ``labels`` from the knowledge index (to measure objects the model knows nothing of).

        Returns how many object types the index still knows.
        """
        if self.knowledge is None:
            raise ModelError("this model has no knowledge index to forget objects from")
        with self._lock:
            self.knowledge = self.knowledge.without({label.lower() for label in labels})
            self.embedder.knowledge = self.knowledge
        return self.knowledge.n_objects

    @torch.inference_mode()
    def _stage1(self, ctx: DialogueContext):
        feats = featurize(ctx)
        if self.knowledge is not None:
            annotate(feats, self.knowledge)
        batch = self.embedder.collate([feats])
        main = self.model.decide_logits(batch)
        heads = [main, *(member.decide_logits(batch) for member in self.members)]
        act = torch.stack([s.act.log_softmax(-1) for s in heads]).mean(0)
        obj = torch.stack([s.obj for s in heads]).mean(0)
        count = None if main.count is None else torch.stack([s.count.log_softmax(-1) for s in heads]).mean(0)[0]
        return feats, batch, act[0], obj[0], count, main.h, main.pad

    def decide(self, ctx: DialogueContext) -> Decision:
        with self._lock:
            feats, batch, act, obj, count, h, pad = self._stage1(ctx)
            self._last = (ctx.query, tuple(ctx.objects), len(ctx.history), feats, batch, h, pad)
        action, conf, scores = decode_action(act, obj, feats.labels, count)
        if (action.name == "grasp" and conf < self.fallback_threshold):
            return Decision(Action("confirm", action.objects), conf, fallback=True, top=action, scores=scores)
        return Decision(action, conf, top=action, scores=scores)

    @torch.inference_mode()
    def reply(self, ctx: DialogueContext, action: Action, outcome: str = DONE, harm_category: str = "") -> str:
        with self._lock:
            key = (ctx.query, tuple(ctx.objects), len(ctx.history))
            if self._last is not None and self._last[:3] == key:
                _, _, _, feats, batch, h, pad = self._last
            else:
                feats, batch, _, _, _, h, pad = self._stage1(ctx)
            return self._generate(feats, batch, h, pad, action, outcome or DONE)

    def _generate(self, feats, batch, h, pad, action: Action, outcome: str) -> str:
        m = self.model
        N = len(feats.labels)
        lower = [lab.lower() for lab in feats.labels]
        selected = torch.zeros(1, max(N, 1), dtype=torch.long)
        for o in action.objects:
            if o.lower() in lower:
                selected[0, lower.index(o.lower())] = 1
        self.embedder.add([outcome])
        out_vec = self.embedder.sentence(outcome).unsqueeze(0)
        failed = torch.tensor([0.0 if outcome == DONE else 1.0])
        mem, mem_pad = m.memory(batch, h, pad, torch.tensor([ACTION_NAMES.index(action.name)]), selected,
                                out_vec, failed)
        V = m.vocab_size_reply
        L = batch.q_tokens.shape[1]
        kinds, idxs = [KIND_VOCAB], [1]  # BOS
        pieces: list[str] = []
        piece_kinds: list[int] = []  # where each piece came from (vocabulary, label, query)
        q_ids = batch.q_ids[0]
        n_lab = batch.labels.shape[1]
        vocab_wp = m.vocab_ids.tolist()
        same_word: dict[int, list[int]] = {}
        for j, wp in enumerate(vocab_wp[N_SPECIAL:], start=N_SPECIAL):
            same_word.setdefault(wp, []).append(j)
        for pos, wp in enumerate(q_ids.tolist()):
            if batch.q_mask[0, pos]:
                same_word.setdefault(wp, []).append(V + n_lab + pos)
        last_wp: int | None = None
        used_labels: set[int] = set()
        # A hand-over or an offer names only the objects it takes, as every training reply of
        # grasp and confirm does; other replies may name any label in view ("no spoon, but a fork").
        takes = action.name in ("grasp", "confirm") and action.objects
        nameable = {int(i) for i in selected[0].nonzero()} if takes else set(range(N))
        keys: list[tuple[str, int]] = []  # what was written, step by step: ("W", WordPiece) or ("L", label)
        seen_trigrams: dict[tuple, set[tuple[str, int]]] = {}
        for _ in range(m.config.max_reply_tokens):
            logits = m.reply_logits(batch, mem, mem_pad, h, torch.tensor([kinds]), torch.tensor([idxs]))[0, -1]
            logits[UNK] = float("-inf")  # trained as "a word I cannot write", never said
            if used_labels >= nameable and V <= int(logits.argmax()) < V + n_lab:
                # Every nameable object is named and the reply wants one more: the list is complete, end it.
                while pieces and pieces[-1] in _DANGLING:
                    pieces.pop()
                    piece_kinds.pop()
                pieces.append(".")
                piece_kinds.append(KIND_VOCAB)
                break
            for i in set(range(n_lab)) - (nameable - used_labels):  # and each object once ("a knife, a knife")
                logits[V + i] = float("-inf")
            for key in seen_trigrams.get(tuple(keys[-2:]), ()):  # no word triple said twice
                logits[same_word.get(key[1], []) if key[0] == "W" else [V + key[1]]] = float("-inf")
            if last_wp is not None:
                # Greedy decoding of a small model can stutter ("salt salt"): never write the
                # same word twice in a row, whether from the vocabulary or copied.
                logits[same_word[last_wp]] = float("-inf")
            j = int(logits.argmax())
            if j == EOS:
                break
            if j < V:
                kinds.append(KIND_VOCAB)
                idxs.append(j)
                last_wp = vocab_wp[j]
                pieces.append(self.tokenizer.convert_ids_to_tokens(last_wp))
            elif j < V + n_lab:
                kinds.append(KIND_LABEL)
                idxs.append(j - V)
                used_labels.add(j - V)
                last_wp = None
                pieces.append(feats.labels[j - V])
            else:
                pos = min(j - V - n_lab, L - 1)
                kinds.append(KIND_QUERY)
                idxs.append(pos)
                last_wp = int(q_ids[pos])
                pieces.append(self.tokenizer.convert_ids_to_tokens(last_wp))
            piece_kinds.append(kinds[-1])
            key = ("L", idxs[-1]) if kinds[-1] == KIND_LABEL else ("W", last_wp)
            if len(keys) >= 2:
                seen_trigrams.setdefault(tuple(keys[-2:]), set()).add(key)
            keys.append(key)
            if last_wp is not None and last_wp not in same_word:
                last_wp = None
        text = detokenize(_article_before_copies(pieces, piece_kinds)) or "Okay."
        named = [feats.labels[i] for i in used_labels]
        if takes and len(named) == 1 and not is_plural(named[0]):
            # The verb is planned before the list ("Here are ..." when two things were asked for)
            # and the list may end after one object: make the words agree with what was named.
            text = agree_singular(text)
        return text


def _article_before_copies(pieces: list[str], kinds: list[int]) -> list[str]:
    """Give a copied word the article the training replies give it (``article``).

    The decoder writes "a" or "an" before a copy without knowing what will be copied. A label in
    view gets its own article ("an apple", "some rice", none for "scissors"); a word copied from
    the query names something not in view, after a negation, so "some" reads "any" ("I don't
    see a vinegar" → "any vinegar").
    """
    out: list[str] = []
    i = 0
    while i < len(pieces):
        if (pieces[i] in ("a", "an") and kinds[i] == KIND_VOCAB and i + 1 < len(pieces)
                and kinds[i + 1] in (KIND_QUERY, KIND_LABEL)):
            j = i + 2
            if kinds[i + 1] == KIND_QUERY:  # a query word comes as WordPieces; a label is one piece
                while j < len(pieces) and kinds[j] == KIND_QUERY:
                    j += 1
            word = detokenize(pieces[i + 1:j])
            determiner = article(word)[: -len(word)].strip() if word else pieces[i]
            if determiner == "some" and kinds[i + 1] == KIND_QUERY:
                determiner = "any"
            if determiner:  # none for a plural ("scissors"), as the generator writes it
                out.append(determiner)
            out.extend(pieces[i + 1:j])
            i = j
            continue
        out.append(pieces[i])
        i += 1
    return out


__all__ = ["EmbeddedPolicy", "decode_action", "N_SPECIAL"]
