"""The later template sets (``added``, ``extra`` in ``manigpt_bt/data/phrasing/*.yaml``): well formed,
used only when asked for, and leaving every earlier hold-out as it was."""

from __future__ import annotations

import itertools
import random
import re

import pytest

from manigpt_bt.data import wording
from manigpt_bt.data.build import DatasetBuilder, GenerateConfig
from manigpt_bt.data.generator import WriterConfig
from manigpt_bt.data.knowledge import load_knowledge
from manigpt_bt.data.splits import HoldOutConfig, choose_hold_out
from manigpt_bt.errors import ConfigError

_ALT = re.compile(r"\[([^\[\]]*)\]")
_SLOT = re.compile(r"\{([A-Za-z_0-9]+)\}")


def surface_forms(text: str) -> set[str]:
    """Every way a template can be said, lower-cased, slots as X, punctuation dropped."""
    parts = _ALT.split(text)
    choices = [[p] if i % 2 == 0 else p.split("|") for i, p in enumerate(parts)]
    out = set()
    for combo in itertools.product(*choices):
        s = _SLOT.sub(" X ", "".join(combo)).lower()
        out.add(" ".join(re.sub(r"[^a-z0-9x' ]", " ", s).split()))
    return out


def test_surface_forms_expands_every_alternation():
    assert surface_forms("[could|can] you pass {obj}[ please|]?") == {
        "could you pass x please", "could you pass x", "can you pass x please", "can you pass x"}


def _added_by_group():
    for bank in wording.BANKS:
        added = set(bank.later_ids(0))
        for group, templates in bank.groups.items():
            first = [t for t in templates if t.id not in added]
            yield group, first, [t for t in templates if t.id in added]


def test_every_added_template_has_its_groups_slots_and_renders():
    n = 0
    for group, first, added in _added_by_group():
        slots = {frozenset(t.slots()) for t in first}
        assert len(slots) == 1, group
        for t in added:
            assert t.slots() == set(next(iter(slots))), t.id
            assert "[" not in _ALT.sub("", t.text) and "]" not in _ALT.sub("", t.text), t.id
            text = t.render(random.Random(0), **{s: "the mug" for s in t.slots()})
            assert text and "{" not in text and "[" not in text, t.id
            n += 1
    assert n > 500


def assert_later_set_leaves_the_hold_out(kb, earlier: list[str], with_later: list[str], later: set[str]) -> None:
    """Holding out from ``with_later`` (the earlier ids and then ``later``) holds out the same earlier ids."""
    assert later and not later & set(earlier)
    for seed in (0, 1, 7):
        before = choose_hold_out(kb, earlier, HoldOutConfig(), seed).templates
        after = choose_hold_out(kb, with_later, HoldOutConfig(), seed).templates
        assert after - later == before
        assert after & later  # the later set's groups are held out from too


def test_added_templates_leave_the_first_sets_hold_out_as_it_was(kb):
    assert_later_set_leaves_the_hold_out(kb, wording.held_out_candidates(0),
                                         wording.held_out_candidates(1),
                                         {i for bank in wording.BANKS for i in bank.later_ids(0)})


@pytest.mark.parametrize("more", [False, True])
def test_the_added_set_is_used_only_when_asked_for(kb, more):
    builder = DatasetBuilder(kb, GenerateConfig(n=400, seed=3, seed_file=None, writer=WriterConfig(more_templates=more)))
    for _ in builder.dialogues():
        pass
    used = {i for writer, _ in builder.writers["train"] for i in writer.used_templates}
    assert bool({i for i in used if ".b." in i}) == more


def test_no_added_template_says_what_a_held_out_one_of_the_shipped_data_says():
    # data-v9 (seed 0), the shipped model's data: its test split must stay unseen by anything trained now.
    held = DatasetBuilder(load_knowledge(), GenerateConfig(seed=0)).hold.templates
    for _group, first, added in _added_by_group():
        held_forms = set().union(*(surface_forms(t.text) for t in first if t.id in held))
        for t in added:
            assert not surface_forms(t.text) & held_forms, t.id


# --------------------------------------------------------------- the extra set (round 20)


def _extra_by_group():
    for bank in wording.BANKS:
        extra = set(bank.later_ids(1))
        for group, templates in bank.groups.items():
            yield group, bank.get(group, added=1), [t for t in templates if t.id in extra]


def test_every_extra_template_has_its_groups_slots_and_renders():
    n = 0
    for group, earlier, extra in _extra_by_group():
        for t in extra:
            assert t.id.startswith(f"{group}.c."), t.id
            assert t.slots() == earlier[0].slots(), t.id
            text = t.render(random.Random(0), **{s: "the mug" for s in t.slots()})
            assert text and "{" not in text and "[" not in text and "]" not in text, t.id
            n += 1
    assert n > 200


def test_the_extra_set_leaves_the_earlier_sets_hold_out_as_it_was(kb):
    assert_later_set_leaves_the_hold_out(kb, wording.held_out_candidates(1),
                                         wording.held_out_candidates(2),
                                         {i for bank in wording.BANKS for i in bank.later_ids(1)})


@pytest.mark.parametrize("extra", [False, True])
def test_the_extra_set_is_used_only_when_asked_for(kb, extra):
    cfg = GenerateConfig(n=400, seed=3, seed_file=None, writer=WriterConfig(more_templates=True, extra_templates=extra))
    builder = DatasetBuilder(kb, cfg)
    for _ in builder.dialogues():
        pass
    used = {i for writer, _ in builder.writers["train"] for i in writer.used_templates}
    assert bool({i for i in used if ".c." in i}) == extra
    assert {i for i in used if ".b." in i}


def test_the_extra_set_needs_the_added_one():
    with pytest.raises(ConfigError, match="--more-templates"):
        WriterConfig(extra_templates=True)


def test_no_extra_template_says_what_a_held_out_one_of_the_earlier_data_says():
    # data-v9 and data-v12 (seed 0): the test splits the shipped model is measured on.
    kb = load_knowledge()
    held = (DatasetBuilder(kb, GenerateConfig(seed=0)).hold.templates
            | DatasetBuilder(kb, GenerateConfig(seed=0, writer=WriterConfig(more_templates=True))).hold.templates)
    for _group, earlier, extra in _extra_by_group():
        held_forms = set().union(*(surface_forms(t.text) for t in earlier if t.id in held))
        for t in extra:
            assert not surface_forms(t.text) & held_forms, t.id
