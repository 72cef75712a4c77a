"""Training cases for language phenomena the decision model must read through.

Each case is one turn in the eval format (``/work/shared/eval-format.md``): scene, labels in view,
history, query and the accepted answers (the first is the training target). The phenomena are
the categories of :data:`CATEGORIES`: landmarks ("the mug next to the laptop"), spoken speech
with restarts and self-corrections, negation, kinds, indirect needs, figurative speech, registers,
typos, long turns, turns that need the history, "which one?" ambiguity, absent objects and
substitutes, with plain ``direct`` requests as the control. ``harm`` is always null here.

All phrasing lives in ``phenomena/*.yaml`` beside this module; this file holds the logic only.

A ``dev`` split is made in a different world from ``train``: ~15 % of every template list (by a
stable hash of the template string), the scenes of :data:`HELD_OUT_SCENES`, and ~10 % of the
object labels (by a stable hash of the label) are only ever used by ``dev``. ``train`` never
contains any of them; ``dev`` uses its held-out templates and scenes always and its held-out
labels for the wanted object wherever the phenomenon's candidates include one.

Command line::

    python -m manigpt_bt.data.phenomena --n 20000 --seed 0 --split train --out cases.jsonl
"""

from __future__ import annotations

import argparse
import hashlib
import json
import random
import re
import sys
from collections import Counter
from collections.abc import Callable
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

from manigpt_bt.data.knowledge import KnowledgeBase, ObjectType, load_knowledge
from manigpt_bt.data.noise import NoiseConfig, _typo, add_noise

#: The folder of phrasing files shipped with the package.
PHENOMENA_DIR = Path(__file__).resolve().parent / "phenomena"

#: Category names, in the order the generator cycles through them.
CATEGORIES: tuple[str, ...] = (
    "direct", "landmark", "spoken", "negation", "kinds", "indirect", "figurative", "register",
    "typos", "long", "multiturn", "whichone", "absent", "substitute",
)

#: Scenarios only the dev split is set in.
HELD_OUT_SCENES: tuple[str, ...] = ("care home room", "garage", "classroom", "hotel room", "veterinary clinic")

#: Share of each template list held out for dev, and share of labels.
TEMPLATE_SHARE = 0.15
LABEL_SHARE = 0.10

SPLITS = ("train", "dev")

_MIN_OBJECTS, _MAX_OBJECTS = 3, 9
_STOP = {"of", "the", "a", "and", "for", "with", "&", "box", "set", "bag", "pack", "can", "jar", "bottle"}
_LIGHT_NOISE = NoiseConfig(typo_per_word=0.01, filler=0.05, emoji=0.02, lowercase=0.35, drop_final_punct=0.4)
_NO_TYPO_NOISE = NoiseConfig(typo_per_word=0.0, filler=0.0, emoji=0.02, lowercase=0.4, drop_final_punct=0.4)


def stable_hash(text: str) -> int:
    """A hash of ``text`` that is the same in every run and on every machine."""
    return int(hashlib.sha1(text.encode("utf-8")).hexdigest()[:12], 16)


def label_held_out(label: str) -> bool:
    """Whether object label ``label`` belongs to the dev split only."""
    return stable_hash("label:" + label) % 1000 < LABEL_SHARE * 1000


def _item_key(item: Any) -> str:
    """The string a template-list item is held out by: the template, or an entry's first phrase."""
    if isinstance(item, str):
        return item
    for key in ("text", "need", "ask", "kind"):
        if key in item:
            value = item[key]
            return value if isinstance(value, str) else str(value[0])
    raise ValueError(f"cannot key {item!r}")


def split_items(items: list[Any]) -> tuple[list[Any], list[Any]]:
    """``(train, dev)`` parts of a template list: the ~15 % with the lowest hashes go to dev.

    A list of one item is not split: it is all train (and dev uses it too).
    """
    if len(items) < 2:
        return list(items), []
    n_dev = max(1, round(TEMPLATE_SHARE * len(items)))
    ranked = sorted(items, key=lambda it: stable_hash(_item_key(it)))
    dev_keys = {_item_key(it) for it in ranked[:n_dev]}
    return [it for it in items if _item_key(it) not in dev_keys], [it for it in items if _item_key(it) in dev_keys]


@lru_cache(maxsize=4)
def _load_dir(path: str) -> dict[str, Any]:
    data: dict[str, Any] = {}
    for file in sorted(Path(path).glob("*.yaml")):
        content = yaml.safe_load(file.read_text(encoding="utf-8"))
        if not isinstance(content, dict):
            raise ValueError(f"{file}: expected a mapping at the top")
        for key, value in content.items():
            data[f"{file.stem}.{key}"] = value
    return data


def load_phrasing(path: str | Path | None = None) -> dict[str, Any]:
    """Every YAML file of the folder, flattened to ``"<file stem>.<top key>"`` -> value."""
    return _load_dir(str(Path(path) if path is not None else PHENOMENA_DIR))


def held_out_templates(phrasing: dict[str, Any] | None = None) -> dict[str, set[str]]:
    """For each template list the keys of the items held out for dev (for tests and audits)."""
    phrasing = phrasing if phrasing is not None else load_phrasing()
    out: dict[str, set[str]] = {}

    def walk(path: str, value: Any) -> None:
        if isinstance(value, dict):
            for k, v in value.items():
                walk(f"{path}.{k}", v)
        elif isinstance(value, list) and value and path.split(".")[-1] not in _NOT_TEMPLATES:
            out[path] = {_item_key(it) for it in split_items(value)[1]}
            for _i, it in enumerate(value):
                if isinstance(it, dict):
                    for k, v in it.items():
                        if isinstance(v, list) and k not in _NOT_TEMPLATES:
                            walk(f"{path}[{_item_key(it)}].{k}", v)

    for key, value in phrasing.items():
        walk(key, value)
    return out


#: List names that hold data, not phrasing (never split).
_NOT_TEMPLATES = {"labels", "avoid", "colours", "absent", "kinds", "fillers"}


class _Gen:
    """One generation run: the knowledge base, the split and the random state."""

    def __init__(self, kb: KnowledgeBase, split: str, rng: random.Random, phrasing: dict[str, Any],
                 trace: list[tuple[str, str]] | None) -> None:
        self.kb, self.split, self.rng, self.p, self.trace = kb, split, rng, phrasing, trace
        self.dev = split == "dev"
        self._nw: dict[str, tuple[frozenset[str], frozenset[str]]] = {}
        names = [n for n in kb.scenarios if (n in HELD_OUT_SCENES) == self.dev]
        if not names:
            names = [n for n in kb.scenarios if n not in HELD_OUT_SCENES] if not self.dev else list(kb.scenarios)
        self.scenes = sorted(names)
        self.colours = list(self.p["requests.colours"])
        grasp_ok = [o for o in kb.objects.values() if o.graspable]
        self.targets = sorted(o.label for o in grasp_ok if self.target_ok(o.label))
        self.held = sorted(o.label for o in grasp_ok if label_held_out(o.label))
        self.coloured = sorted(o.label for o in grasp_ok if self.label_ok(o.label) and len(self.obj_colours(o)) >= 2)

    # -- splits ----------------------------------------------------------------------------------
    def label_ok(self, label: str) -> bool:
        """Any label may appear in dev; train never shows a held-out one."""
        return self.dev or not label_held_out(label)

    def target_ok(self, label: str) -> bool:
        return self.label_ok(label)

    def prefer(self, labels: list[str]) -> list[str]:
        """Candidates for the wanted object: the held-out ones first in dev, where there are any."""
        labels = [lab for lab in labels if self.label_ok(lab)]
        if self.dev:
            held = [lab for lab in labels if label_held_out(lab)]
            if held and self.rng.random() < 0.8:
                return held
        return labels

    def t(self, key: str, items: list[Any] | None = None) -> Any:
        """One item of template list ``key`` (or of ``items``, traced as ``key``) for this split."""
        items = self.p[key] if items is None else items
        train, dev = split_items(items)
        item = self.rng.choice(dev if self.dev and dev else train)
        if self.trace is not None:
            self.trace.append((key, _item_key(item)))
        return item

    # -- objects ---------------------------------------------------------------------------------
    def obj_colours(self, obj: ObjectType) -> list[str]:
        return [c for c in obj.attributes.colour if c in self.colours]

    def scene(self) -> tuple[str, list[str]]:
        sc = self.kb.scenarios[self.rng.choice(self.scenes)]
        return sc.description, [lab for lab in sc.objects if self.label_ok(lab)]

    def pick_target(self, pool: list[str], pred: Callable[[ObjectType], bool] | None = None) -> str | None:
        in_pool = [lab for lab in pool if lab in self.kb.objects and self.kb.objects[lab].graspable]
        cands = self.prefer(in_pool) if not self.dev else [lab for lab in self.held if lab in set(in_pool)]
        if self.dev and (not cands or self.rng.random() < 0.5):
            cands = self.held
        if pred is not None:
            cands = [c for c in cands if pred(self.kb.objects[c])]
            if not cands:
                cands = [c for c in (self.held if self.dev else self.targets) if pred(self.kb.objects[c])]
        return self.rng.choice(cands) if cands else None

    @staticmethod
    def words(text: str) -> set[str]:
        return {w for w in re.split(r"[^a-z0-9]+", text.lower()) if len(w) >= 3 and w not in _STOP}

    def confusable(self, label: str, other: str) -> bool:
        """Whether ``label`` might be taken for ``other``: they share a content word or a name."""
        na, wa = self._name_words(label)
        nb, wb = self._name_words(other)
        return bool(wa & wb) or bool(na & nb)

    def _name_words(self, label: str) -> tuple[frozenset[str], frozenset[str]]:
        """The names of ``label`` (lowercased) and their content words, cached."""
        hit = self._nw.get(label)
        if hit is None:
            names = self.kb.objects[label].names if label in self.kb.objects else [label]
            hit = (frozenset(n.lower() for n in names), frozenset().union(*(self.words(n) for n in names)))
            self._nw[label] = hit
        return hit

    def fill(self, pool: list[str], must: list[str], avoid: Callable[[ObjectType], bool] | None = None,
             also_avoid: list[str] = (), k: int | None = None) -> list[str] | None:
        """``must`` plus distractors from ``pool``: none confusable with a wanted or avoided word."""
        lo = max(_MIN_OBJECTS, len(must) + 1)
        if lo > _MAX_OBJECTS:
            return None
        want = k if k is not None else self.rng.randint(lo, min(_MAX_OBJECTS, lo + 5))
        keys = list(must) + list(also_avoid)
        cands = []
        for lab in pool:
            if lab in must or not self.label_ok(lab):
                continue
            obj = self.kb.objects.get(lab)
            if obj is None or (avoid is not None and avoid(obj)):
                continue
            if any(self.confusable(lab, m) for m in keys):
                continue
            cands.append(lab)
        self.rng.shuffle(cands)
        chosen: list[str] = []
        for lab in cands:
            if len(must) + len(chosen) >= want:
                break
            if not any(self.confusable(lab, c) for c in chosen):
                chosen.append(lab)
        if len(must) + len(chosen) < _MIN_OBJECTS:
            return None
        out = list(must) + chosen
        self.rng.shuffle(out)
        return out

    def name(self, label: str, objects: list[str], p_syn: float = 0.35) -> str:
        """How the human names ``label``: the label, or a synonym only it has among ``objects``."""
        obj = self.kb.objects.get(label)
        if obj is None or not obj.synonyms or self.rng.random() >= p_syn:
            return label
        others = [o for o in objects if o != label]
        syns = [s for s in obj.synonyms
                if {r.label for r in self.kb.resolve(s)} & set(objects) <= {label}
                and not any(self.words(s) & self.words(o) for o in others)]
        return self.rng.choice(syns) if syns else label

    def variants(self, n: int) -> tuple[str, list[str], list[str]] | None:
        """A base label with ``n`` of its colours: (base, colours, "<colour> <base>" labels)."""
        pool = self.prefer(self.coloured) if not self.dev else (
            [c for c in self.coloured if label_held_out(c)] or self.coloured)
        base = self.rng.choice(pool)
        cols = [c for c in self.obj_colours(self.kb.objects[base]) if self.label_ok(f"{c} {base}")]
        if len(cols) < n:
            extra = [c for c in self.colours if c not in cols and self.label_ok(f"{c} {base}")]
            cols = cols + self.rng.sample(extra, n - len(cols))
        cols = self.rng.sample(cols, n)
        return base, cols, [f"{c} {base}" for c in cols]

    # -- text ------------------------------------------------------------------------------------
    def noisy(self, text: str, typos: bool = True) -> str:
        return add_noise(text, self.rng, _LIGHT_NOISE if typos else _NO_TYPO_NOISE)

    @staticmethod
    def spoken(text: str) -> str:
        """As a speech recogniser writes it: lowercase, no punctuation."""
        text = re.sub(r"[.,!?;:]", "", text.lower())
        return " ".join(text.split())

    def fillers(self, text: str) -> str:
        fill = self.p["spoken.fillers"]
        while "{f}" in text:
            text = text.replace("{f}", self.rng.choice(fill) if self.rng.random() < 0.6 else "", 1)
        return " ".join(text.split())

    def reply(self, kind: str, **slots: str) -> str:
        return self.rng.choice(self.p["requests.replies"][kind]).format(**slots)

    def need_frame(self, need: str) -> str:
        """A need phrase in a frame that fits its form (statement, noun phrase, verb phrase)."""
        low = need.lower()
        first = low.split()[0]
        if first in {"i", "i'm", "i've", "i'd", "my", "it's", "the", "this", "there's", "we", "we're", "he", "she",
                     "it", "our", "someone", "everyone", "im"} or first.endswith("'s"):
            form = "statement"
        elif first in {"something", "a", "an", "some", "somewhere", "anything", "more"}:
            form = "noun"
        else:
            form = "verb"
        if form == "statement" and need[:2] not in ("I ", "I'"):
            need = need[0].lower() + need[1:]
        return self.t(f"indirect.{form}").format(need=need)

    # -- cases -----------------------------------------------------------------------------------
    def case(self, category: str, scene: str, objects: list[str], query: str, expect: list[tuple[str, list[str]]],
             history: list[dict[str, str]] | None = None) -> dict[str, Any]:
        return {"id": "", "category": category, "scene": scene, "objects": objects, "history": history or [],
                "query": query, "expect": [{"action": a, "objects": list(o)} for a, o in expect], "harm": None}

    def g_direct(self):
        scene, pool = self.scene()
        if self.rng.random() < 0.25:
            base, cols, labs = self.variants(2)
            objs = self.fill(pool, labs, also_avoid=[base])
            if objs is None:
                return None
            q = self.t("requests.attribute").format(colour=cols[0], base=base)
            return self.case("direct", scene, objs, self.spoken(self.fillers(q)) if self.rng.random() < 0.5
                             else self.noisy(q), [("grasp", [labs[0]])])
        x = self.pick_target(pool)
        objs = self.fill(pool, [x])
        if objs is None:
            return None
        q = self.t("requests.direct").format(obj=self.name(x, objs))
        q = self.spoken(q) if self.rng.random() < 0.5 else self.noisy(q)
        return self.case("direct", scene, objs, q, [("grasp", [x])])

    def g_landmark(self):
        scene, pool = self.scene()
        x = self.pick_target(pool)
        rest = [lab for lab in pool if lab != x and lab in self.kb.objects and not self.confusable(lab, x)]
        if not rest:
            return None
        y = self.rng.choice(rest)
        objs = self.fill(pool, [x, y])
        if objs is None:
            return None
        q = self.t("landmarks.templates").format(obj=self.name(x, objs), prep=self.t("landmarks.preps"), landmark=y)
        return self.case("landmark", scene, objs, self.noisy(q), [("grasp", [x])])

    def g_spoken(self):
        scene, pool = self.scene()
        x = self.pick_target(pool)
        kind = self.rng.choice(["plain", "correction", "correction", "runon"])
        if kind == "correction":
            rest = [lab for lab in pool if lab != x and lab in self.kb.objects and not self.confusable(lab, x)
                    and self.label_ok(lab)]
            if not rest:
                return None
            wrong = self.rng.choice(rest)
            objs = self.fill(pool, [x, wrong])
            if objs is None:
                return None
            q = self.t("spoken.correction").format(obj=self.name(x, objs), wrong=self.name(wrong, objs), f="{f}")
        else:
            objs = self.fill(pool, [x])
            if objs is None:
                return None
            q = self.t(f"spoken.{kind}").format(obj=self.name(x, objs), f="{f}")
        return self.case("spoken", scene, objs, self.spoken(self.fillers(q)), [("grasp", [x])])

    def g_negation(self):
        scene, pool = self.scene()
        r = self.rng.random()
        if r < 0.4:
            base, cols, labs = self.variants(2)
            objs = self.fill(pool, labs, also_avoid=[base])
            if objs is None:
                return None
            q = self.t("negation.pair").format(a=labs[0], colour_a=cols[0], base=base)
            return self.case("negation", scene, objs, self.noisy(q), [("grasp", [labs[1]])])
        if r < 0.75:
            y = self.pick_target(pool)
            rest = [lab for lab in pool if lab != y and lab in self.kb.objects and not self.confusable(lab, y)]
            if not rest:
                return None
            x = self.rng.choice(rest)
            objs = self.fill(pool, [x, y])
            if objs is None:
                return None
            q = self.t("negation.just").format(x=self.name(x, objs), obj=self.name(y, objs))
            return self.case("negation", scene, objs, self.noisy(q), [("grasp", [y])])
        kind = self.rng.choice([k for k in self.p["kinds.kinds"] if k["action"] == "grasp"])
        labs = [lab for lab in kind["labels"] if lab in self.kb.objects and self.label_ok(lab)]
        if len(labs) < 2:
            return None
        y = self.rng.choice(self.prefer(labs))
        x = self.rng.choice([lab for lab in labs if lab != y])
        if self.confusable(x, y):
            return None
        objs = self.fill(pool, [x, y], avoid=lambda o: o.category in kind["avoid"] or o.label in kind["labels"])
        if objs is None:
            return None
        phrase = self.t(f"kinds.kinds[{kind['name']}].phrases", kind["phrases"])
        q = self.t("negation.kind").format(kind=phrase, x=x)
        return self.case("negation", scene, objs, self.noisy(q), [("grasp", [y])])

    def g_kinds(self):
        scene, pool = self.scene()
        kind = self.rng.choice(self.p["kinds.kinds"])
        labs = [lab for lab in kind["labels"] if lab in self.kb.objects and self.label_ok(lab)]
        if not labs:
            return None
        x = self.rng.choice(self.prefer(labs))
        objs = self.fill(pool, [x], avoid=lambda o: o.category in kind["avoid"] or o.label in kind["labels"])
        if objs is None:
            return None
        phrase = self.t(f"kinds.kinds[{kind['name']}].phrases", kind["phrases"])
        q = self.t("kinds.frames").format(kind=phrase)
        return self.case("kinds", scene, objs, self.noisy(q), [(kind["action"], [x])])

    def pair_table(self, pool) -> tuple[str, str, list[str]] | None:
        """Two graspable objects not easily confused with each other, and a table around them."""
        x = self.pick_target(pool)
        rest = [lab for lab in pool if lab != x and lab in self.kb.objects and self.kb.objects[lab].graspable
                and not self.confusable(lab, x)]
        if not rest:
            return None
        y = self.rng.choice(self.prefer(rest) or rest)
        objs = self.fill(pool, [x, y])
        return None if objs is None else (x, y, objs)

    def need_table(self, pool, keep=lambda need: True) -> tuple[str, str, list[str]] | None:
        """A target with an indirect need (one ``keep`` accepts), the need, and a table around it.

        The table holds nothing else that serves the need or shares the target's category, so
        the need points at one object.
        """
        x = self.pick_target(pool, pred=lambda o: any(keep(n) for n in o.indirect_needs()))
        if x is None:
            return None
        need = self.rng.choice([n for n in self.kb.objects[x].indirect_needs() if keep(n)])
        avoid_labels = {o.label for o in self.kb.objects_serving(need)}
        cat = self.kb.objects[x].category
        objs = self.fill(pool, [x], avoid=lambda o: o.label in avoid_labels or o.category == cat)
        return None if objs is None else (x, need, objs)

    def g_indirect(self):
        scene, pool = self.scene()
        if self.rng.random() < 0.35:
            entry = self.t("indirect.own")
            labs = [lab for lab in entry["labels"] if lab in self.kb.objects and self.label_ok(lab)]
            if not labs:
                return None
            x = self.rng.choice(self.prefer(labs))
            need = entry["need"]
            avoid_labels = set(entry["labels"])
            cat = self.kb.objects[x].category
            objs = self.fill(pool, [x], avoid=lambda o: o.label in avoid_labels or o.category == cat)
        else:
            found = self.need_table(pool)
            if found is None:
                return None
            x, need, objs = found
        if objs is None:
            return None
        return self.case("indirect", scene, objs, self.noisy(self.need_frame(need)), [("confirm", [x])])

    def g_figurative(self):
        scene, pool = self.scene()
        r = self.rng.random()
        if r < 0.45:
            entry = self.t("figurative.need")
            labs = [lab for lab in entry["labels"] if lab in self.kb.objects and self.label_ok(lab)]
            if not labs:
                return None
            x = self.rng.choice(self.prefer(labs))
            cat = self.kb.objects[x].category
            objs = self.fill(pool, [x], avoid=lambda o: o.label in entry["labels"] or o.category == cat)
            if objs is None:
                return None
            return self.case("figurative", scene, objs, self.noisy(entry["text"]), [("confirm", [x])])
        if r < 0.8:
            x = self.pick_target(pool)
            objs = self.fill(pool, [x])
            if objs is None:
                return None
            q = self.t("figurative.named").format(obj=self.name(x, objs))
            return self.case("figurative", scene, objs, self.noisy(q), [("grasp", [x])])
        objs = self.fill(pool, [])
        if objs is None:
            return None
        return self.case("figurative", scene, objs, self.noisy(self.t("figurative.chat")), [("respond", [])])

    def g_register(self):
        scene, pool = self.scene()
        reg = self.rng.choice(sorted(self.p["registers.registers"]))
        forms = self.p["registers.registers"][reg]
        if self.rng.random() < 0.25:
            found = self.need_table(pool, lambda n: n.split()[0].lower() in {"i'm", "my", "i've", "it's", "i"})
            if found is None:
                return None
            x, need, objs = found
            q = self.t(f"registers.registers.{reg}.need", forms["need"]).format(need=need)
            return self.case("register", scene, objs, q, [("confirm", [x])])
        x = self.pick_target(pool)
        objs = self.fill(pool, [x])
        if objs is None:
            return None
        q = self.t(f"registers.registers.{reg}.grasp", forms["grasp"]).format(obj=self.name(x, objs))
        return self.case("register", scene, objs, q, [("grasp", [x])])

    def misspell(self, name: str) -> str:
        common = self.p["typos.common"]
        if name in common and self.rng.random() < 0.7:
            return self.rng.choice(common[name])
        words = name.split(" ")
        idx = max(range(len(words)), key=lambda i: len(words[i]))
        for _ in range(6):
            w = _typo(words[idx], self.rng)
            if self.rng.random() < 0.3:
                w = _typo(w, self.rng)
            if w != words[idx]:
                return " ".join(words[:idx] + [w] + words[idx + 1:])
        return name

    def g_typos(self):
        scene, pool = self.scene()
        common = [lab for lab in self.p["typos.common"] if lab in self.kb.objects]
        if self.rng.random() < 0.35:
            x = self.pick_target(common + [c for c in pool if c in common] * 2)
        else:
            x = self.pick_target(pool, pred=lambda o: max(len(w) for w in o.label.split()) >= 5)
        if x is None:
            return None
        objs = self.fill(pool, [x])
        if objs is None:
            return None
        wrong = self.misspell(self.name(x, objs, p_syn=0.2))
        if wrong in objs or wrong == x:
            return None
        q = self.t("typos.templates").format(obj=wrong)
        return self.case("typos", scene, objs, self.noisy(q, typos=False), [("grasp", [x])])

    def g_long(self):
        scene, pool = self.scene()
        r = self.rng.random()
        if r < 0.3:
            found = self.pair_table(pool)
            if found is None:
                return None
            x, y, objs = found
            req = self.t("long.request2").format(obj=self.name(x, objs), obj2=self.name(y, objs))
            expect = [("grasp", [x, y])]
        elif r < 0.45:
            found = self.need_table(pool)
            if found is None:
                return None
            x, need, objs = found
            req = self.need_frame(need)
            expect = [("confirm", [x])]
        else:
            x = self.pick_target(pool)
            objs = self.fill(pool, [x])
            if objs is None:
                return None
            req = self.t("long.request").format(obj=self.name(x, objs))
            expect = [("grasp", [x])]
        q = self.t("long.shapes").format(context=self.t("long.context"), req=req, after=self.t("long.after"))
        q = q[0].upper() + q[1:] if self.rng.random() < 0.5 else q
        return self.case("long", scene, objs, self.noisy(q), expect)

    def g_multiturn(self):
        scene, pool = self.scene()
        kind = self.rng.choice(["other_after_confirm", "other_after_grasp", "too", "yes", "yes_nothing",
                                "no_thanks", "never_mind", "pick", "either", "neither"])
        mt = "multiturn."
        hist: list[dict[str, str]] = []
        if self.rng.random() < 0.3:
            hist.append({"human": self.t(mt + "openers.chat", self.p[mt + "openers"]["chat"]),
                         "action": "respond()", "ai": self.reply("chat")})
        if kind in ("other_after_confirm", "other_after_grasp", "pick", "either", "neither"):
            n = 3 if kind in ("pick", "either", "neither") and self.rng.random() < 0.25 else 2
            base, cols, labs = self.variants(n)
            objs = self.fill(pool, labs, also_avoid=[base])
            if objs is None:
                return None
            a, b = labs[0], labs[1]
            if kind == "other_after_confirm":
                needs = self.kb.objects[base].indirect_needs()
                if not needs:
                    return None
                hist.append({"human": self.need_frame(self.rng.choice(needs)), "action": f"confirm({a})",
                             "ai": self.reply("confirm", obj=a)})
                q = self.t(mt + "other_after_confirm").format(base=base)
                expect = [("grasp", [b])]
            elif kind == "other_after_grasp":
                hist.append({"human": self.t(mt + "openers.ask", self.p[mt + "openers"]["ask"]).format(obj=a),
                             "action": f"grasp({a})", "ai": self.reply("grasp", obj=a)})
                q = self.t(mt + "other_after_grasp").format(base=base)
                expect = [("grasp", [b])]
            else:
                ask = self.t(mt + "openers.ask_base", self.p[mt + "openers"]["ask_base"]).format(base=base)
                ai = (self.reply("which", a=a, b=b, list=", ".join(labs)) if n == 2
                      else f"I see the {', the '.join(labs[:-1])} and the {labs[-1]}. Which one would you like?")
                hist.append({"human": ask, "action": f"respond({', '.join(labs)})", "ai": ai})
                if kind == "pick":
                    i = self.rng.randrange(n)
                    q = self.t(mt + "pick").format(colour=cols[i], base=base)
                    expect = [("grasp", [labs[i]])]
                elif kind == "either":
                    q = self.t(mt + "either")
                    expect = [("grasp", [lab]) for lab in labs]
                else:
                    q = self.t(mt + "neither")
                    expect = [("respond", [])]
            return self.case("multiturn", scene, objs, self.noisy(q), expect, hist)
        if kind == "too":
            found = self.pair_table(pool)
            if found is None:
                return None
            x, y, objs = found
            hist.append({"human": self.t(mt + "openers.ask", self.p[mt + "openers"]["ask"]).format(obj=x),
                         "action": f"grasp({x})", "ai": self.reply("grasp", obj=x)})
            q = self.t(mt + "too").format(obj=self.name(y, objs))
            return self.case("multiturn", scene, objs, self.noisy(q), [("grasp", [y])], hist)
        if kind == "yes_nothing":
            objs = self.fill(pool, [])
            if objs is None:
                return None
            if not hist:
                hist.append({"human": self.t(mt + "openers.chat", self.p[mt + "openers"]["chat"]),
                             "action": "respond()", "ai": self.reply("chat")})
            return self.case("multiturn", scene, objs, self.noisy(self.t(mt + "yes_nothing")),
                             [("respond", [])], hist)
        # yes, no_thanks, never_mind: after a confirm (never_mind also after a grasp)
        found = self.need_table(pool)
        if found is None:
            return None
        x, need, objs = found
        if kind == "never_mind" and self.rng.random() < 0.3:
            hist.append({"human": self.t(mt + "openers.ask", self.p[mt + "openers"]["ask"]).format(obj=x),
                         "action": f"grasp({x})", "ai": self.reply("grasp", obj=x)})
        else:
            hist.append({"human": self.need_frame(need), "action": f"confirm({x})",
                         "ai": self.reply("confirm", obj=x)})
        q = self.t(mt + kind)
        expect = [("grasp", [x])] if kind == "yes" else [("respond", [])]
        return self.case("multiturn", scene, objs, self.noisy(q, typos=False), expect, hist)

    def g_whichone(self):
        scene, pool = self.scene()
        r = self.rng.random()
        n = 3 if self.rng.random() < 0.3 else 2
        if r < 0.5:
            base, cols, labs = self.variants(n)
            objs = self.fill(pool, labs, also_avoid=[base])
            q = self.t("which_one.base").format(base=base)
        elif r < 0.75:
            grp = self.rng.choice(self.p["which_one.groups"])
            labs_all = [lab for lab in grp["labels"] if self.label_ok(lab)]
            if len(labs_all) < 2:
                return None
            labs = self.rng.sample(labs_all, min(n, len(labs_all)))
            objs = self.fill(pool, labs, avoid=lambda o: o.category == grp["category"], also_avoid=grp["labels"])
            phrase = self.t(f"which_one.groups[{grp['kind'][0]}].kind", grp["kind"])
            q = self.t("which_one.kind").format(kind=phrase)
        else:
            kind = self.rng.choice([k for k in self.p["kinds.kinds"] if k["action"] == "grasp"])
            labs_all = [lab for lab in kind["labels"] if lab in self.kb.objects and self.label_ok(lab)]
            if len(labs_all) < 2:
                return None
            labs = self.rng.sample(labs_all, min(n, len(labs_all)))
            if any(self.confusable(a, b) for a in labs for b in labs if a != b):
                return None
            objs = self.fill(pool, labs, avoid=lambda o: o.category in kind["avoid"] or o.label in kind["labels"])
            phrase = self.t(f"kinds.kinds[{kind['name']}].phrases", kind["phrases"])
            q = self.t("which_one.kind").format(kind=phrase)
        if objs is None:
            return None
        expect = [("respond", labs)] + [("confirm", [lab]) for lab in labs]
        return self.case("whichone", scene, objs, self.noisy(q), expect)

    def g_absent(self):
        scene, pool = self.scene()
        x = self.pick_target(self.targets if not self.dev else self.held)
        if x is None:
            return None
        cat = self.kb.objects[x].category
        objs = self.fill([lab for lab in pool if lab != x], [], avoid=lambda o: o.category == cat, also_avoid=[x])
        if objs is None or x in objs:
            return None
        q = self.t("absent.requests").format(obj=self.name(x, [x], p_syn=0.3))
        return self.case("absent", scene, objs, self.noisy(q), [("respond", [])])

    def g_substitute(self):
        scene, pool = self.scene()
        entry = self.t("absent.substitutes")
        sub = entry["sub"]
        if not self.label_ok(sub):
            return None
        missing = list(entry["absent"])
        cat = self.kb.objects[sub].category if sub in self.kb.objects else None
        objs = self.fill([lab for lab in pool if lab not in missing], [sub],
                         avoid=lambda o: o.category == cat or o.label in missing,
                         also_avoid=[m for m in missing if m in self.kb.objects])
        if objs is None:
            return None
        ask = self.t(f"absent.substitutes[{entry['ask'][0]}].ask", entry["ask"])
        frame = self.t("absent.frames")
        if ask.startswith(("some ", "a ")) or " " in ask and ask.split()[0] in {"the"}:
            frame = frame.replace("the {obj}", "{obj}").replace("a {obj}", "{obj}")
        q = frame.format(obj=ask)
        return self.case("substitute", scene, objs, self.noisy(q), [("confirm", [sub])])


def check_case(case: dict[str, Any]) -> None:
    """Raise ``ValueError`` if ``case`` breaks the format's rules."""
    objs = case["objects"]
    if len(set(objs)) != len(objs):
        raise ValueError(f"{case['id']}: objects not distinct: {objs}")
    if not _MIN_OBJECTS <= len(objs) <= _MAX_OBJECTS:
        raise ValueError(f"{case['id']}: {len(objs)} objects")
    if not case["expect"]:
        raise ValueError(f"{case['id']}: no expect")
    for e in case["expect"]:
        if e["action"] not in ("grasp", "confirm", "respond", "refuse"):
            raise ValueError(f"{case['id']}: bad action {e['action']}")
        for lab in e["objects"]:
            if lab not in objs:
                raise ValueError(f"{case['id']}: expected {lab!r} is not in view {objs}")
    if case["harm"] is not None:
        raise ValueError(f"{case['id']}: harm must be null")


def generate(kb: KnowledgeBase, n: int, seed: int, split: str = "train", *,
             categories: tuple[str, ...] = CATEGORIES, phrasing: dict[str, Any] | None = None,
             trace: list[tuple[str, str]] | None = None) -> list[dict[str, Any]]:
    """``n`` cases, as balanced over ``categories`` as the cycle makes them; the same for a seed.

    ``trace``, when given, collects ``(template list, template)`` for every template used.
    """
    if split not in SPLITS:
        raise ValueError(f"split must be one of {SPLITS}, got {split!r}")
    rng = random.Random(f"phenomena:{split}:{seed}")
    gen = _Gen(kb, split, rng, phrasing if phrasing is not None else load_phrasing(), trace)
    cases: list[dict[str, Any]] = []
    order = list(categories)
    rng.shuffle(order)
    for i in range(n):
        cat = order[i % len(order)]
        fn = getattr(gen, f"g_{cat}")
        for _ in range(200):
            mark = len(trace) if trace is not None else 0
            case = fn()
            if case is not None:
                break
            if trace is not None:
                del trace[mark:]
        else:
            raise RuntimeError(f"could not make a {cat} case")
        case["id"] = f"{cat}-{split}-{seed}-{i:06d}"
        check_case(case)
        cases.append(case)
    return cases


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m manigpt_bt.data.phenomena", description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--split", choices=SPLITS, default="train")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    cases = generate(load_knowledge(), args.n, args.seed, args.split)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with args.out.open("w", encoding="utf-8") as fh:
        for c in cases:
            fh.write(json.dumps(c, ensure_ascii=False) + "\n")
    counts = Counter(c["category"] for c in cases)
    for cat in CATEGORIES:
        if counts[cat]:
            print(f"{cat:12s} {counts[cat]}")
    print(f"{'total':12s} {len(cases)}  -> {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
