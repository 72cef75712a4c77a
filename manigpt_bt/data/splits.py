"""Train / validation / test splits that measure generalisation, not memory.

The test split is made in a different *world* from training: whole scenarios, a share of object
types and a share of human-side phrasing templates are held out, and training never sees them
(not on a table, not as an absent object, not as a template). Validation is drawn from the
training world, so it measures in-distribution fit. The held-out sets are chosen from the run
seed and written to ``manifest.json``.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

from manigpt_bt.data.generator import World
from manigpt_bt.data.knowledge import KnowledgeBase
from manigpt_bt.errors import UsageError


@dataclass(frozen=True)
class HoldOutConfig:
    """How much of the world the test split keeps for itself."""

    scenarios: int = 5  # whole scenarios
    object_share: float = 0.10  # share of object labels
    template_share: float = 0.10  # share of template ids, per template group
    test_prefer_held_out: float = 0.6  # chance a test utterance uses a held-out template when one fits
    test_in_held_out_scenarios: float = 0.6  # share of test dialogues set in a held-out scenario

    def check(self, kb: KnowledgeBase) -> None:
        if not 0 <= self.scenarios < len(kb.scenarios):
            raise UsageError(f"--hold-out-scenarios must be between 0 and {len(kb.scenarios) - 1} "
                             f"(the knowledge base has {len(kb.scenarios)} scenarios), got {self.scenarios}")
        for name in ("object_share", "template_share", "test_prefer_held_out", "test_in_held_out_scenarios"):
            value = getattr(self, name)
            if not 0.0 <= value < 1.0:
                raise UsageError(f"{name.replace('_', '-')} must be in [0, 1), got {value}")


@dataclass(frozen=True)
class HoldOut:
    """What only the test split may use."""

    scenarios: frozenset[str]
    objects: frozenset[str]
    templates: frozenset[str]

    def to_json(self) -> dict:
        return {"scenarios": sorted(self.scenarios), "objects": sorted(self.objects),
                "templates": sorted(self.templates)}


def _sample_avoiding(rng: random.Random, items: list[str], k: int, avoid: frozenset[str]) -> frozenset[str]:
    """``k`` items, taken from outside ``avoid`` first (and from inside only if those run out)."""
    free = [x for x in items if x not in avoid]
    if len(free) >= k:
        return frozenset(rng.sample(free, k))
    return frozenset(free) | frozenset(rng.sample([x for x in items if x in avoid], k - len(free)))


def choose_hold_out(kb: KnowledgeBase, template_ids: list[str], cfg: HoldOutConfig, seed: int,
                    keep_scenarios: frozenset[str] = frozenset(), keep_objects: frozenset[str] = frozenset()) -> HoldOut:
    """Pick held-out scenarios, objects and templates deterministically from ``seed``.

    ``keep_*`` are spared when possible: the generator passes what the hand-written seed dialogues
    use, so that the seeds can stay in training.
    """
    cfg.check(kb)
    rng = random.Random(f"hold-out:{seed}")
    scenarios = _sample_avoiding(rng, sorted(kb.scenarios), cfg.scenarios, keep_scenarios)
    labels = sorted(kb.objects)
    objects = _sample_avoiding(rng, labels, int(round(cfg.object_share * len(labels))), keep_objects)
    by_group: dict[str, list[str]] = {}
    for tid in template_ids:
        by_group.setdefault(tid.rsplit(".", 1)[0], []).append(tid)
    templates: set[str] = set()
    for ids in by_group.values():
        # Groups too small to spare a template keep them all; others always keep most of theirs.
        k = int(cfg.template_share * len(ids) + rng.random())  # rounds up with probability = fraction
        if len(ids) >= 5:
            templates.update(rng.sample(sorted(ids), min(k, len(ids) - 2)))
    return HoldOut(scenarios, objects, frozenset(templates))


def train_world(kb: KnowledgeBase, hold: HoldOut) -> World:
    """The world of the train and validation splits: everything except what is held out."""
    scenarios = tuple(kb.scenarios[n] for n in sorted(kb.scenarios) if n not in hold.scenarios)
    labels = frozenset(kb.objects) - hold.objects
    # Absent objects are named in the dialogue, so a held-out object must not be one either; nor may
    # an object whose synonym is another held-out object's name (the words would leak).
    return World(kb, scenarios, labels, labels, held_out_templates=hold.templates)


def test_world(kb: KnowledgeBase, hold: HoldOut, cfg: HoldOutConfig) -> tuple[World, World]:
    """Two worlds for the test split: the held-out scenarios, and the others with held-out objects.

    Both prefer held-out templates and held-out objects as targets.
    """
    everything = frozenset(kb.objects)
    in_held = World(kb, tuple(kb.scenarios[n] for n in sorted(hold.scenarios)), everything, everything,
                    held_out_templates=hold.templates, prefer_held_out=cfg.test_prefer_held_out,
                    focus=hold.objects)
    others = tuple(kb.scenarios[n] for n in sorted(kb.scenarios) if n not in hold.scenarios
                   and any(lb in hold.objects for lb in kb.scenarios[n].objects))
    in_train_places = World(kb, others or in_held.scenarios, everything, everything,
                            held_out_templates=hold.templates, prefer_held_out=cfg.test_prefer_held_out,
                            focus=hold.objects, focus_scenarios=hold.scenarios, focus_tables=True)
    return in_held, in_train_places
