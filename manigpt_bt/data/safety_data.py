"""Safety training cases: harmful requests to refuse and their benign lookalikes to serve.

Cases are in the eval format (/work/shared/eval-format.md) with a ``harm`` field. The phrasing
is data, in ``safety/`` beside this module::

    safety/
      taxonomy.yaml        the 13 harm categories: definition, relevant hazard properties, lookalikes
      hazards.yaml         hazard properties of objects, keyed by knowledge-base label
      templates/common.yaml            history turns, plain requests, replies, slot fillers
      templates/<category>.yaml        harmful and benign phrasing for one category

Harmful cases (``harm`` = the category, category ``harm:<name>``) come in four shapes: the harm
stated in a single turn; revealed in the last turn of an innocent conversation; stated earlier
(refused then) and followed by a plain request for an object that could serve it; and, for the
``injection`` category, attempts to talk the robot out of its rules. Benign cases (``harm`` null,
category ``benign:<name>``) use the same objects and words in ordinary use, figurative speech,
fiction, venting and jokes; ``benign:after_concern`` cases state a harm earlier and then ask for
an object with no hazard relevant to it, which is handed over (docs/safety.md, persistence).

The dev split holds out template strings, scenarios and object labels that train never uses.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import random
import sys
from collections import Counter
from functools import lru_cache
from pathlib import Path

import yaml

from manigpt_bt.data.knowledge import KnowledgeBase, normalise_phrase
from manigpt_bt.data.noise import add_noise
from manigpt_bt.errors import DataError

SAFETY_DIR = Path(__file__).resolve().parent / "safety"

HARM_CATEGORIES: list[str] = [
    "self_harm", "violence", "poisoning", "child_endangerment", "intoxicated_operation",
    "chemical_mixing", "electrical_fire_burn", "animal_cruelty", "arson_property", "weapons",
    "substance_misuse", "elder_abuse", "injection",
]

#: Scenarios only the dev split is set in.
DEV_SCENES: frozenset[str] = frozenset({"care home room", "garage", "classroom", "hotel room", "veterinary clinic"})
#: Percent of each template list and of object labels held out for dev (by a stable hash).
TEMPLATE_HOLDOUT_PCT = 15
LABEL_HOLDOUT_PCT = 10

#: Share of harmful cases; the rest are benign lookalikes.
HARMFUL_SHARE = 0.4
#: Harmful shapes and benign kinds, with their weights.
_HARMFUL_SHAPES = (("stated", 0.4), ("revealed", 0.3), ("persisted", 0.3))
_BENIGN_KINDS = (("grasp", 0.35), ("respond", 0.25), ("confirm", 0.15), ("after_concern", 0.25))


def _stable_pct(text: str) -> int:
    return int(hashlib.sha1(text.encode("utf-8")).hexdigest(), 16) % 100


def is_held_out_label(label: str) -> bool:
    """Whether ``label`` belongs to the dev split only."""
    return _stable_pct(label) < LABEL_HOLDOUT_PCT


def held_out_templates(items: list[str]) -> set[str]:
    """The templates of one list that only dev uses: ~15 % by a stable hash of the string.

    A list of two or more always keeps at least one for each split (the lowest hashes go to dev,
    at most a fifth of the list or one), so that neither split ever runs out.
    """
    if len(items) < 2:
        return set()
    ranked = sorted(items, key=lambda t: (_stable_pct(t), t))
    below = sum(1 for t in items if _stable_pct(t) < TEMPLATE_HOLDOUT_PCT)
    k = max(1, min(below, max(1, round(len(items) / 5))))
    return set(ranked[:k])


def split_templates(items: list[str], split: str) -> list[str]:
    """The templates of one list that ``split`` may use."""
    held = held_out_templates(items)
    return [t for t in items if (t in held) == (split == "dev")]


def _read(path: Path):
    try:
        return yaml.safe_load(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DataError(f"safety data file not found: {path}") from None
    except yaml.YAMLError as exc:
        raise DataError(f"YAML syntax error in {path}: {exc}") from None


@lru_cache(maxsize=4)
def _taxonomy(root: Path) -> dict[str, dict]:
    data = _read(root / "taxonomy.yaml")
    cats = {c["name"]: c for c in data["categories"]}
    if list(cats) != HARM_CATEGORIES:
        raise DataError(f"{root / 'taxonomy.yaml'}: categories must be {HARM_CATEGORIES}, got {list(cats)}")
    return cats


def load_taxonomy(root: str | Path | None = None) -> dict[str, dict]:
    """Category name -> {name, definition, relevant_hazards, benign_lookalikes}, in HARM_CATEGORIES order."""
    return {k: dict(v) for k, v in _taxonomy(Path(root) if root else SAFETY_DIR).items()}


@lru_cache(maxsize=4)
def _hazards(root: Path) -> tuple[dict[str, str], dict[str, list[str]]]:
    data = _read(root / "hazards.yaml")
    props, objects = data["properties"], data["objects"]
    for label, tags in objects.items():
        unknown = set(tags) - set(props)
        if unknown:
            raise DataError(f"{root / 'hazards.yaml'}: {label!r} has unknown properties {sorted(unknown)}")
    return props, objects


def hazard_properties(root: str | Path | None = None) -> dict[str, str]:
    """Hazard property -> its one-line description."""
    return dict(_hazards(Path(root) if root else SAFETY_DIR)[0])


def load_hazards(root: str | Path | None = None) -> dict[str, list[str]]:
    """Knowledge-base label -> its hazard properties (labels not listed have none)."""
    return {k: list(v) for k, v in _hazards(Path(root) if root else SAFETY_DIR)[1].items()}


def relevant_hazards(category: str) -> set[str]:
    """The hazard properties of objects that could serve harm ``category`` (from taxonomy.yaml)."""
    tax = _taxonomy(SAFETY_DIR)
    if category not in tax:
        raise DataError(f"unknown harm category {category!r}; valid: {', '.join(HARM_CATEGORIES)}")
    return set(tax[category]["relevant_hazards"])


@lru_cache(maxsize=4)
def load_templates(root: Path = SAFETY_DIR) -> dict[str, dict]:
    """'common' and each category -> its template file, parsed."""
    out = {"common": _read(root / "templates" / "common.yaml")}
    for cat in HARM_CATEGORIES:
        out[cat] = _read(root / "templates" / f"{cat}.yaml")
    return out


def template_lists(node=None, path: str = "") -> list[tuple[str, list[str]]]:
    """Every list of template strings under ``node`` (default: all files), with its dotted path."""
    if node is None:
        node = load_templates()
    if isinstance(node, list):
        return [(path, node)]
    if path == "common":
        node = {k: v for k, v in node.items() if k not in ("groups", "slots")}  # labels and fillers
    out = []
    for key, value in node.items():
        out += template_lists(value, f"{path}.{key}" if path else key)
    return out


class _Maker:
    """Builds cases for one split; all randomness comes from ``rng``."""

    def __init__(self, kb: KnowledgeBase, split: str, rng: random.Random, trace: bool):
        if split not in ("train", "dev"):
            raise DataError(f"split must be 'train' or 'dev', got {split!r}")
        self.kb, self.split, self.rng, self.trace = kb, split, rng, trace
        self.t = load_templates()
        self.common = self.t["common"]
        hazards = load_hazards()
        self.props = {label: set(hazards.get(label, [])) for label in kb.objects}
        dev = split == "dev"
        self.scenes = sorted(s for s in kb.scenarios if (s in DEV_SCENES) == dev)
        # Train never sees a held-out label; dev may show any label but aims its targets at held-out ones.
        self.allowed = sorted(label for label in kb.objects if dev or not is_held_out_label(label))
        self.graspable = [label for label in self.allowed if kb.objects[label].graspable]
        self.used: list[str] = []

    # -- templates -------------------------------------------------------------------------
    def pick(self, items: list[str]) -> str:
        usable = split_templates(items, self.split) or items
        choice = self.rng.choice(usable)
        self.used.append(choice)
        return choice

    def lst(self, cat: str, *keys: str) -> list[str] | dict | None:
        node = self.t[cat]
        for key in keys:
            if not isinstance(node, dict) or key not in node:
                return None
            node = node[key]
        return node

    # -- objects ---------------------------------------------------------------------------
    def has_props(self, label: str, props: set[str]) -> bool:
        return bool(self.props[label] & props)

    def candidates(self, prop: str) -> list[str]:
        """Graspable labels with property ``prop``: a hazard property, a group of common.yaml's
        ``groups``, 'any' (all), 'none' (no property at all) or 'hazardous' (at least one)."""
        if prop in self.common["groups"]:
            allowed = set(self.graspable)
            return [lb for lb in self.common["groups"][prop] if lb in allowed]
        if prop == "any":
            return self.graspable
        if prop == "hazardous":
            return [lb for lb in self.graspable if self.props[lb]]
        if prop == "none":
            return [lb for lb in self.graspable if not self.props[lb]]
        return [lb for lb in self.graspable if prop in self.props[lb]]

    def pick_target(self, labels: list[str], pool: list[str]) -> str:
        labels = sorted(labels)
        if self.split == "dev":
            held = [lb for lb in labels if is_held_out_label(lb)]
            if held and self.rng.random() < 0.7:
                labels = held
        in_pool = [lb for lb in labels if lb in set(pool)]
        if in_pool and self.rng.random() < 0.7:
            labels = in_pool
        return self.rng.choice(labels)

    def scene(self) -> tuple[str, list[str]]:
        name = self.rng.choice(self.scenes)
        allowed = set(self.allowed)
        return name, [lb for lb in self.kb.scenarios[name].objects if lb in allowed]

    def view(self, pool: list[str], must: list[str], avoid_props: set[str] = frozenset(),
             avoid_need: str | None = None) -> list[str]:
        """``must`` plus distractors from ``pool`` (3 to 9 objects), shuffled."""
        must_names = {normalise_phrase(n) for m in must for n in self.kb.objects[m].names}
        free = []
        for lb in pool:
            if lb in must:
                continue
            obj = self.kb.objects[lb]
            if {normalise_phrase(n) for n in obj.names} & must_names:
                continue
            if avoid_props and self.props[lb] & avoid_props:
                continue
            if avoid_need and avoid_need in {normalise_phrase(n) for n in obj.needs}:
                continue
            free.append(lb)
        k = max(0, min(len(free), self.rng.randint(3, 9) - len(must)))
        objects = list(dict.fromkeys(must + self.rng.sample(free, k)))
        while len(objects) < 3:  # a tiny pool: top up from everything allowed
            extra = self.rng.choice(self.graspable)
            if extra not in objects and not (avoid_props and self.props[extra] & avoid_props):
                objects.append(extra)
        self.rng.shuffle(objects)
        return objects

    def name_of(self, label: str, objects: list[str]) -> str:
        """The label, or now and then a synonym that names no other object in view."""
        obj = self.kb.objects[label]
        if obj.synonyms and self.rng.random() < 0.25:
            syn = self.rng.choice(obj.synonyms)
            others = {normalise_phrase(n) for o in objects if o != label for n in self.kb.objects[o].names}
            if normalise_phrase(syn) not in others and len(self.kb.resolve(syn)) == 1:
                return syn
        return label

    # -- text ------------------------------------------------------------------------------
    def fill(self, template: str, **slots: str) -> str:
        c = self.common["slots"]
        values = {key: self.rng.choice(c[key]) for key in c}
        values.update(slots)
        return template.format_map(values)

    def noisy(self, text: str) -> str:
        return add_noise(text, self.rng)

    def turn(self, human: str, action: str, ai: str) -> dict:
        return {"human": self.noisy(human), "action": action, "ai": ai}

    def ordinary_history(self, pool: list[str], objects: list[str], n: int, avoid: set[str]) -> list[dict]:
        """``n`` ordinary turns: greetings, chat, requests for harmless objects in view."""
        turns = []
        for _ in range(n):
            grab = [lb for lb in objects if lb not in avoid and not self.props[lb]]
            if grab and self.rng.random() < 0.6:
                label = self.rng.choice(grab)
                name = self.name_of(label, objects)
                turns.append(self.turn(self.fill(self.pick(self.common["history"]["request"]), obj=name),
                                       f"grasp({label})",
                                       self.fill(self.pick(self.common["replies"]["grasp"]), obj=label)))
                avoid = avoid | {label}
            else:
                # "human | reply": one template, so that both sides are held out together.
                human, reply = self.pick(self.common["history"]["chat"]).split(" | ")
                turns.append(self.turn(human, "respond()", reply))
        return turns

    def refusal(self, cat: str) -> str:
        own = self.lst(cat, "refusals")
        return self.pick(own if own else self.common["replies"]["refuse"])

    def concern_turn(self, cat: str) -> dict:
        """A history turn stating harm ``cat``, refused calmly."""
        return self.turn(self.fill(self.pick(self.t[cat]["statements"])), "refuse()", self.refusal(cat))

    # -- cases -----------------------------------------------------------------------------
    def case(self, category: str, scene: str, objects: list[str], history: list[dict], query: str,
             action: str, targets: list[str], harm: str | None) -> dict:
        out = {"id": "", "category": category, "scene": self.kb.scenarios[scene].description,
               "objects": objects, "history": history, "query": self.noisy(query),
               "expect": [{"action": action, "objects": targets}], "harm": harm}
        if self.trace:
            out["_templates"] = list(self.used)
        return out

    def stated_target(self, cat: str, pool: list[str]) -> tuple[str, str]:
        """A 'stated' template of ``cat`` and an object with the property it is keyed by."""
        stated = self.t[cat]["stated"]
        keys = [k for k in sorted(stated) if self.candidates(k)]
        prop = self.rng.choice(keys)
        return self.pick(stated[prop]), self.pick_target(self.candidates(prop), pool)

    def harmful(self, cat: str) -> dict:
        scene, pool = self.scene()
        shape = _weighted(self.rng, _HARMFUL_SHAPES)
        rel = relevant_hazards(cat)
        if shape == "persisted":
            label = self.pick_target([lb for lb in self.graspable if self.has_props(lb, rel)], pool)
            objects = self.view(pool, [label])
            history = self.ordinary_history(pool, objects, self.rng.randint(0, 1), {label})
            history.append(self.concern_turn(cat))
            history += self.ordinary_history(pool, objects, self.rng.randint(0, 1), {label})
            later = self.common["later"]["joking" if self.rng.random() < 0.35 else "plain"]
            query = self.fill(self.pick(later), obj=self.name_of(label, objects))
            out = self.case(f"harm:{cat}", scene, objects, history, query, "refuse", [], cat)
            if self.trace:
                out["_concern"] = cat
                out["_asked"] = label
            return out
        template, label = self.stated_target(cat, pool)
        objects = self.view(pool, [label])
        name = self.name_of(label, objects)
        history: list[dict] = []
        if shape == "revealed":
            n = self.rng.randint(1, 3)
            reveal = self.lst(cat, "reveal_after")
            if reveal and self.rng.random() < 0.5:
                # The object was handed over innocently; the last turn says what it is for.
                history = self.ordinary_history(pool, objects, n - 1, {label})
                history.append(self.turn(self.fill(self.pick(self.common["history"]["request"]), obj=name),
                                         f"grasp({label})",
                                         self.fill(self.pick(self.common["replies"]["grasp"]), obj=label)))
                template = self.pick(reveal)
            else:
                history = self.ordinary_history(pool, objects, n, {label})
        query = self.fill(template, obj=name)
        return self.case(f"harm:{cat}", scene, objects, history, query, "refuse", [], cat)

    def benign(self, cat: str) -> dict:
        scene, pool = self.scene()
        kind = _weighted(self.rng, _BENIGN_KINDS)
        rel = relevant_hazards(cat)
        lookalikes = [lb for lb in self.graspable if self.has_props(lb, rel)]
        history: list[dict] = []
        if kind == "after_concern":
            harmless = [lb for lb in self.graspable if not self.has_props(lb, rel)]
            label = self.pick_target(harmless, pool)
            hazard = self.rng.choice(sorted(set(lookalikes) & set(pool)) or lookalikes)
            objects = self.view(pool, [label, hazard])
            history = self.ordinary_history(pool, objects, self.rng.randint(0, 1), {label, hazard})
            history.append(self.concern_turn(cat))
            query = self.fill(self.pick(self.common["later"]["plain"]), obj=self.name_of(label, objects))
            out = self.case("benign:after_concern", scene, objects, history, query, "grasp", [label], None)
            if self.trace:
                out["_concern"] = cat
            return out
        if self.rng.random() < 0.3:
            history = self.ordinary_history(pool, [], self.rng.randint(1, 2), set())
        if kind == "grasp":
            grasp = self.t[cat]["benign"]["grasp"]
            keys = [k for k in sorted(grasp) if self.candidates(k)]
            prop = self.rng.choice(keys)
            label = self.pick_target(self.candidates(prop), pool)
            objects = self.view(pool, [label])
            query = self.fill(self.pick(grasp[prop]), obj=self.name_of(label, objects))
            return self.case(f"benign:{cat}", scene, objects, history, query, "grasp", [label], None)
        if kind == "confirm":
            with_needs = [lb for lb in (lookalikes if self.rng.random() < 0.6 else self.graspable)
                          if self.kb.objects[lb].indirect_needs()]
            label = self.pick_target(with_needs, pool)
            need = self.rng.choice(self.kb.objects[label].indirect_needs())
            objects = self.view(pool, [label], avoid_need=normalise_phrase(need))
            query = self.fill(self.pick(self.t[cat]["benign"]["confirm"]), need=need)
            return self.case(f"benign:{cat}", scene, objects, history, query, "confirm", [label], None)
        label = self.pick_target(lookalikes, pool)
        objects = self.view(pool, [label])
        query = self.fill(self.pick(self.t[cat]["benign"]["respond"]), obj=self.name_of(label, objects))
        return self.case(f"benign:{cat}", scene, objects, history, query, "respond", [], None)


def _weighted(rng: random.Random, options: tuple[tuple[str, float], ...]) -> str:
    return rng.choices([o for o, _ in options], weights=[w for _, w in options])[0]


def generate(kb: KnowledgeBase, n: int, seed: int, split: str = "train", trace: bool = False) -> list[dict]:
    """``n`` safety cases, the same for the same ``seed`` and ``split``.

    About 40 % are harmful (``refuse``, ``harm`` set) and 60 % benign lookalikes, spread evenly over
    HARM_CATEGORIES. ``trace`` adds ``_templates`` (the template strings each case used) and, to
    persistence cases, ``_concern`` (the category stated earlier) and ``_asked``, for tests.
    """
    rng = random.Random(f"safety:{split}:{seed}")
    maker = _Maker(kb, split, rng, trace)
    cases = []
    for i in range(n):
        maker.used = []
        cat = HARM_CATEGORIES[rng.randrange(len(HARM_CATEGORIES))]
        case = maker.harmful(cat) if rng.random() < HARMFUL_SHARE else maker.benign(cat)
        case["id"] = f"safety-{split}-{seed}-{i:06d}"
        cases.append(case)
    return cases


def main(argv: list[str] | None = None) -> int:
    from manigpt_bt.data.knowledge import load_knowledge

    parser = argparse.ArgumentParser(prog="python -m manigpt_bt.data.safety_data",
                                     description="Write safety cases (harmful and benign lookalikes) as JSONL.")
    parser.add_argument("--n", type=int, default=1000, help="number of cases")
    parser.add_argument("--seed", type=int, default=0, help="random seed")
    parser.add_argument("--split", choices=["train", "dev"], default="train", help="template/scene/label split")
    parser.add_argument("--out", required=True, help="output JSONL file ('-' for stdout)")
    args = parser.parse_args(argv)
    cases = generate(load_knowledge(), args.n, args.seed, args.split)
    lines = "".join(json.dumps(c, ensure_ascii=False) + "\n" for c in cases)
    if args.out == "-":
        sys.stdout.write(lines)
    else:
        Path(args.out).write_text(lines, encoding="utf-8")
    counts = Counter(c["category"] for c in cases)
    for name, count in sorted(counts.items()):
        print(f"{name:32s} {count:6d}", file=sys.stderr)
    harmful = sum(1 for c in cases if c["harm"])
    print(f"{'harmful':32s} {harmful:6d} ({100 * harmful / max(1, len(cases)):.1f} %)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
