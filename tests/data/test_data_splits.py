"""The held-out split really holds out: no test scenario, held-out object or template in training."""

from __future__ import annotations

import re

import pytest

from manigpt_bt.data.build import DatasetBuilder, GenerateConfig
from manigpt_bt.data.splits import HoldOutConfig, choose_hold_out
from manigpt_bt.data.wording import HELD_OUT_CANDIDATES
from manigpt_bt.errors import UsageError


@pytest.fixture(scope="module")
def built(kb):
    builder = DatasetBuilder(kb, GenerateConfig(n=1500, seed=7, seed_file=None))
    by_split: dict[str, list] = {"train": [], "validation": [], "test": []}
    for split, d in builder.dialogues():
        by_split[split].append(d)
    return builder, by_split


def mentions(text: str, names: set[str]) -> set[str]:
    return {n for n in names if re.search(rf"\b{re.escape(n)}\b", text.lower())}


def test_no_held_out_scenario_or_object_in_train_or_validation(built, kb):
    builder, by_split = built
    hold = builder.hold
    held_names = {n.lower() for lb in hold.objects for n in [lb, *kb.objects[lb].synonyms]}
    # A name shared with an object that is not held out (a synonym such as "fruit") may be said in training.
    shared = {n.lower() for lb in kb.objects if lb not in hold.objects for n in [lb, *kb.objects[lb].synonyms]}
    for split in ("train", "validation"):
        for d in by_split[split]:
            assert d.scenario not in hold.scenarios
            assert not set(d.objects) & hold.objects
            for t in d.dialogue:
                assert not (mentions(t.human, held_names) - shared), (t.human, hold.objects)


def test_test_split_uses_what_was_held_out(built):
    builder, by_split = built
    test = by_split["test"]
    assert {d.scenario for d in test} & builder.hold.scenarios
    assert any(set(d.objects) & builder.hold.objects for d in test)
    # Every test dialogue is new in some way: a held-out place or a held-out object on its table.
    assert all(d.scenario in builder.hold.scenarios or set(d.objects) & builder.hold.objects for d in test)


def test_held_out_templates_are_used_only_by_the_test_split(built):
    builder, _ = built
    train_writer = builder.writers["train"][0][0]
    assert train_writer.used_templates and not set(train_writer.used_templates) & builder.hold.templates
    test_used = set().union(*(set(w.used_templates) for w, _ in builder.writers["test"]))
    assert test_used & builder.hold.templates


def test_hold_out_is_deterministic_and_keeps_every_group(kb):
    cfg = HoldOutConfig()
    a = choose_hold_out(kb, HELD_OUT_CANDIDATES, cfg, seed=1)
    assert a == choose_hold_out(kb, HELD_OUT_CANDIDATES, cfg, seed=1)
    assert a != choose_hold_out(kb, HELD_OUT_CANDIDATES, cfg, seed=2)
    groups = {t.rsplit(".", 1)[0] for t in HELD_OUT_CANDIDATES}
    for g in groups:
        ids = [t for t in HELD_OUT_CANDIDATES if t.startswith(g + ".")]
        assert [t for t in ids if t not in a.templates], g
    assert 0.05 < len(a.templates) / len(HELD_OUT_CANDIDATES) < 0.15


def test_too_many_held_out_scenarios_is_a_usage_error(kb):
    with pytest.raises(UsageError, match="hold-out-scenarios must be between 0 and 7"):
        choose_hold_out(kb, HELD_OUT_CANDIDATES, HoldOutConfig(scenarios=8), seed=0)


def test_without_held_out_scenarios_the_test_split_still_holds_out_objects(kb):
    builder = DatasetBuilder(kb, GenerateConfig(n=200, seed=0, seed_file=None,
                                                hold_out=HoldOutConfig(scenarios=0)))
    test = [d for s, d in builder.dialogues() if s == "test"]
    assert test and all(set(d.objects) & builder.hold.objects for d in test)
