"""The third template set: well formed, opt-in, and leaving every earlier hold-out as it was."""

from __future__ import annotations

import random

import pytest

from manigpt_bt.data import generator
from manigpt_bt.data.build import DatasetBuilder, GenerateConfig
from manigpt_bt.data.generator import WriterConfig
from manigpt_bt.data.knowledge import load_knowledge
from manigpt_bt.errors import ConfigError
from tests.data.test_phrasing_more import assert_later_set_leaves_the_hold_out, surface_forms


def _extra_by_group():
    for bank in generator._BANKS:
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
    assert_later_set_leaves_the_hold_out(kb, generator.held_out_candidates(1),
                                         generator.held_out_candidates(2),
                                         {i for bank in generator._BANKS for i in bank.later_ids(1)})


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
