"""What the robot knows about object types, as features for the embedded model.

The knowledge base (``manigpt_bt/data/knowledge``) lists, for each object type, the needs it
serves ("my throat is dry"), the other names people use for it and its colours, materials and
size. The frozen encoder alone rarely links "I want to take off my make-up" to "cotton pads";
the knowledge base does, if the request is compared with what each object is *for*.

The index holds the sentence embeddings of every need phrase and every name, computed once at
training time and shipped with the model (``knowledge_index.safetensors`` + ``.json``), so the
robot never re-encodes the knowledge base at start-up, and the model always sees the knowledge
it was trained with. Per visible label it gives :data:`KB_LABEL_FEATURES` numbers; per turn
:data:`GLOBAL_FEATURES` numbers about objects *not* in view (is what was asked for, by name or
by need, something that is not on the table?).

A label the knowledge base does not know (a detector's own vocabulary) gets zeros and
``known = 0``; training drops the knowledge of random labels so the model handles that.
"""

from __future__ import annotations

import json
import random
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from manigpt_bt.data.knowledge import KnowledgeBase, load_knowledge, normalise_phrase
from manigpt_bt.data.tables import MATERIAL_WORDS
from manigpt_bt.errors import ModelError
from manigpt_bt.model.lexical import lexical_features, words

#: Per-label columns: known; softmax over the labels in view of the best need cosine; gap of the
#: best need cosine to the best label's; the same gap for the best name cosine; another name of
#: the object said exactly; share of its words said; colour said; material said; size said.
KB_LABEL_FEATURES = 9
#: Per-turn columns: best need cosine of a visible object; how much better an object not in view
#: serves the request; an object not in view named exactly; how much better an object not in view
#: matches by name; best name cosine of a visible object.
GLOBAL_FEATURES = 5
#: Per-label columns of a request that splits into parts (:meth:`KnowledgeIndex.clause_features`).
CLAUSE_FEATURES = 4
#: Softmax temperature of the need column: cosines of different objects differ by a few hundredths.
NEED_TEMPERATURE = 0.05

INDEX_FILE = "knowledge_index.safetensors"
META_FILE = "knowledge_index.json"

_LARGE_WORDS = frozenset({"big", "biggest", "large", "largest", "huge", "bigger", "larger"})
_SMALL_WORDS = frozenset({"little", "small", "smallest", "tiny", "smaller", "littlest", "tiniest"})
_MAX_NGRAM = 4


@dataclass
class ObjectEntry:
    """What the string features need of one object type."""

    label: str
    synonyms: list[str]
    colours: list[str]
    materials: list[str]  # as adjectives people say ("wooden")
    size: str


def _ngrams(ws: list[str]) -> set[str]:
    return {" ".join(ws[i:i + n]) for n in range(1, _MAX_NGRAM + 1) for i in range(len(ws) - n + 1)}


class KnowledgeIndex:
    """Need and name embeddings of every object type, and their owners."""

    n_label_features = KB_LABEL_FEATURES

    def __init__(self, entries: list[ObjectEntry], need_emb: torch.Tensor, need_owner: torch.Tensor,
                 name_emb: torch.Tensor, name_owner: torch.Tensor):
        self.entries = entries
        self.need_emb = need_emb.float()  # (P, 384), L2-normalised
        self.need_owner = need_owner.long()  # (P,) entry index
        self.name_emb = name_emb.float()  # (M, 384)
        self.name_owner = name_owner.long()
        self.by_label = {e.label: i for i, e in enumerate(entries)}
        self.by_name: dict[str, list[int]] = {}
        for i, e in enumerate(entries):
            for name in [e.label, *e.synonyms]:
                key = " ".join(words(name))
                if key:
                    self.by_name.setdefault(key, []).append(i)
        self.n_objects = len(entries)

    # ---- building and files -------------------------------------------------------------
    @classmethod
    def build(cls, encoder, kb: KnowledgeBase | None = None, batch_size: int = 256) -> KnowledgeIndex:
        """Encode the knowledge base's needs and names with ``encoder`` (a SentenceEncoder)."""
        kb = kb or load_knowledge()
        entries, needs, need_owner, names, name_owner = [], [], [], [], []
        for i, obj in enumerate(kb.objects.values()):
            mats = sorted({MATERIAL_WORDS[m.lower()] for m in obj.attributes.material if m.lower() in MATERIAL_WORDS})
            entries.append(ObjectEntry(obj.label, list(obj.synonyms), [c.lower() for c in obj.attributes.colour],
                                       mats, obj.attributes.size))
            for need in obj.needs:
                needs.append(need)
                need_owner.append(i)
            for name in obj.names:
                names.append(name)
                name_owner.append(i)

        def embed(texts: list[str]) -> torch.Tensor:
            out = [encoder.encode(texts[s:s + batch_size]).sentence for s in range(0, len(texts), batch_size)]
            return torch.cat(out).to(torch.float16)

        return cls(entries, embed(needs), torch.tensor(need_owner), embed(names), torch.tensor(name_owner))

    def save(self, folder: str | Path) -> None:
        from safetensors.torch import save_file

        folder = Path(folder)
        save_file({"need_emb": self.need_emb.to(torch.float16).contiguous(),
                   "need_owner": self.need_owner.to(torch.int32).contiguous(),
                   "name_emb": self.name_emb.to(torch.float16).contiguous(),
                   "name_owner": self.name_owner.to(torch.int32).contiguous()}, str(folder / INDEX_FILE))
        meta = [{"label": e.label, "synonyms": e.synonyms, "colours": e.colours, "materials": e.materials,
                 "size": e.size} for e in self.entries]
        (folder / META_FILE).write_text(json.dumps({"version": 1, "objects": meta}, indent=0))

    @classmethod
    def load(cls, folder: str | Path) -> KnowledgeIndex:
        from safetensors.torch import load_file

        folder = Path(folder)
        try:
            tensors = load_file(str(folder / INDEX_FILE))
            meta = json.loads((folder / META_FILE).read_text())
            entries = [ObjectEntry(**m) for m in meta["objects"]]
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise ModelError(f"cannot read the knowledge index in {folder}: {exc} "
                             f"(expected {INDEX_FILE} and {META_FILE} beside the model)") from None
        return cls(entries, tensors["need_emb"], tensors["need_owner"], tensors["name_emb"], tensors["name_owner"])

    def without(self, labels: set[str]) -> KnowledgeIndex:
        """A copy that does not know ``labels`` (to measure the model on objects it has no knowledge of)."""
        keep = [i for i, e in enumerate(self.entries) if e.label not in labels]
        remap = torch.full((self.n_objects,), -1, dtype=torch.long)
        remap[keep] = torch.arange(len(keep))
        nk = remap[self.need_owner] >= 0
        mk = remap[self.name_owner] >= 0
        return KnowledgeIndex([self.entries[i] for i in keep], self.need_emb[nk], remap[self.need_owner[nk]],
                              self.name_emb[mk], remap[self.name_owner[mk]])

    # ---- features -----------------------------------------------------------------------
    def owner_of(self, label: str) -> int:
        """Entry index of a visible label; -1 if unknown.

        Its own entry, else the object it is a synonym of, else (a detector's longer name, "wool
        blanket") the object its longest known ending names.
        """
        i = self.by_label.get(normalise_phrase(label))
        if i is not None:
            return i
        ws = words(label)
        for start in range(len(ws)):
            owners = self.by_name.get(" ".join(ws[start:]), [])
            if owners:
                return owners[0]
        return -1

    def string_features(self, query: str, labels: list[str], owners: list[int]) -> tuple[np.ndarray, float]:
        """The per-label string columns (4..8) and "an object not in view is named exactly"."""
        q_words = words(query)
        q_set = set(q_words)
        out = np.zeros((len(labels), KB_LABEL_FEATURES), dtype=np.float32)
        for r, owner in enumerate(owners):
            if owner < 0:
                continue
            e = self.entries[owner]
            for syn in [e.label, *e.synonyms]:
                if normalise_phrase(syn) == normalise_phrase(labels[r]):
                    continue  # the visible label itself has its own lexical columns
                exact, overlap, _, fuzzy = lexical_features(syn, query)
                out[r, 4] = max(out[r, 4], exact, fuzzy if len(words(syn)) == 1 else 0.0)
                out[r, 5] = max(out[r, 5], overlap)
            out[r, 6] = 1.0 if q_set & set(e.colours) else 0.0
            out[r, 7] = 1.0 if q_set & set(e.materials) else 0.0
            out[r, 8] = 1.0 if (e.size == "large" and q_set & _LARGE_WORDS) or (
                e.size == "small" and q_set & _SMALL_WORDS) else 0.0
        visible = {o for o in owners if o >= 0}
        visible_names = {" ".join(words(lab)) for lab in labels}
        named_absent = 0.0
        for gram in _ngrams(q_words):
            hits = self.by_name.get(gram)
            if hits and gram not in visible_names and not (set(hits) & visible):
                named_absent = 1.0
                break
        return out, named_absent

    def _best_per_object(self, sent: torch.Tensor, hide_closest: int) -> tuple[torch.Tensor, torch.Tensor]:
        """Per sentence (rows of ``sent``) and object type, the best need cosine and the best name
        cosine (R, n_objects); ``hide_closest`` as in :meth:`embedding_features`."""
        R = sent.shape[0]
        need_sim = sent @ self.need_emb.T  # (R, P)
        if hide_closest > 0:
            k = min(hide_closest, need_sim.shape[1])
            need_sim.scatter_(1, need_sim.topk(k, dim=-1).indices, -1.0)
        need_max = torch.full((R, self.n_objects), -1.0).scatter_reduce(
            1, self.need_owner.unsqueeze(0).expand(R, -1), need_sim, "amax", include_self=True)
        name_max = torch.full((R, self.n_objects), -1.0).scatter_reduce(
            1, self.name_owner.unsqueeze(0).expand(R, -1), sent @ self.name_emb.T, "amax", include_self=True)
        return need_max, name_max

    def clause_features(self, clause_sent: torch.Tensor, n_parts: list[int], owners: list[list[int]],
                        hide_closest: int = 0) -> list[torch.Tensor]:
        """Per request of a batch, per label (N, :data:`CLAUSE_FEATURES`): over the request's parts
        (``n_parts[b]`` consecutive rows of ``clause_sent``, from
        :func:`~manigpt_bt.model.features.need_clauses`), the best share of the need softmax over the
        labels in view, the best need cosine and the best share of the name softmax, and a 1 that
        says the request split. The whole request's columns favour one need; these let each part
        pick its own object. Unknown labels and requests without parts get zeros."""
        need_max, name_max = self._best_per_object(clause_sent, hide_closest)  # one product for the batch
        out, start = [], 0
        for n, own_b in zip(n_parts, owners, strict=True):
            cols = torch.zeros(len(own_b), CLAUSE_FEATURES)
            known, own = _in_view(own_b)
            if n and len(own):
                need, name = need_max[start:start + n, own], name_max[start:start + n, own]  # (parts, known labels)
                cols[known] = torch.stack([(need / NEED_TEMPERATURE).softmax(-1).amax(0), need.amax(0),
                                           (name / NEED_TEMPERATURE).softmax(-1).amax(0),
                                           torch.ones(len(own))], dim=-1)
            out.append(cols)
            start += n
        return out

    def embedding_features(self, q_sent: torch.Tensor, owners: list[list[int]], hide_closest: int = 0
                           ) -> tuple[list[torch.Tensor], torch.Tensor]:
        """Cosine columns (1..3 per label) and global columns 0, 1, 3, 4, for a batch.

        ``q_sent`` (B, 384); ``owners[b]`` the entry of each label (-1 unknown). ``hide_closest``
        (training) hides the need phrases closest to each request: the request was generated
        from one of them, while a stranger's phrasing is in no knowledge base.

        The per-label columns are relative to the other labels in view (a softmax over them,
        and the gap to the best): which visible object serves the request best survives new
        phrasings, while the absolute cosine of a hand-written request is lower than that of a
        generated one, and some object out of view always matches it a little better.
        """
        B = q_sent.shape[0]
        n_obj = self.n_objects
        need_max, name_max = self._best_per_object(q_sent, hide_closest)
        per_label, glob = [], torch.zeros(B, GLOBAL_FEATURES)
        for b in range(B):
            known, own = _in_view(owners[b])
            cols = torch.zeros(len(owners[b]), 3)
            absent = torch.ones(n_obj, dtype=torch.bool)
            absent[own] = False
            if absent.any():
                best_need_else, best_name_else = need_max[b, absent].max(), name_max[b, absent].max()
            else:  # every type in view (a small index): nothing out of view, so the floor cosine
                best_need_else = best_name_else = torch.tensor(-1.0)
            if len(own):
                need, name = need_max[b, own], name_max[b, own]
                cols[known] = torch.stack([(need / NEED_TEMPERATURE).softmax(-1), need - need.max(),
                                           name - name.max()], dim=-1)
                glob[b, 0], glob[b, 1] = need.max(), best_need_else - need.max()
                glob[b, 3], glob[b, 4] = best_name_else - name.max(), name.max()
            per_label.append(cols)
        return per_label, glob


def _in_view(owners: list[int]) -> tuple[torch.Tensor, torch.Tensor]:
    """Which labels in view the index knows (bool mask) and their entries (the known ones, in order)."""
    return (torch.tensor([o >= 0 for o in owners], dtype=torch.bool),
            torch.tensor([o for o in owners if o >= 0], dtype=torch.long))


def forget_some(owners: list[int], rng: random.Random, p_label: float = 0.1, p_all: float = 0.05) -> list[int]:
    """Training noise: labels the robot knows nothing about (detector vocabulary outside the base)."""
    if rng.random() < p_all:
        return [-1] * len(owners)
    return [-1 if rng.random() < p_label else o for o in owners]
