"""Noise, templates and need phrases: the pieces that make the language varied."""

from __future__ import annotations

import random

import pytest

from manigpt_bt.data.needs import classify, need_forms, reason_from_need
from manigpt_bt.data.noise import NoiseConfig, add_noise
from manigpt_bt.data.phrasing import human_bank
from manigpt_bt.data.replies import REPLY_TEMPLATES
from manigpt_bt.data.templating import Template, TemplateBank, tidy
from manigpt_bt.errors import DataError

QUIET = NoiseConfig(lowercase=0, drop_final_punct=0, contraction_flip=0, drop_apostrophes=0, textspeak=0,
                    typo_per_word=0, filler=0, emoji=0, shout=0, double_space=0)


def test_noise_is_deterministic_and_off_when_configured_off():
    text = "Could you pass me the scissors, please?"
    assert add_noise(text, random.Random(1)) == add_noise(text, random.Random(1))
    assert add_noise(text, random.Random(1), QUIET) == text


def test_noise_makes_typos_and_lowercase():
    text = "Would you mind handing me the kitchen knife? I am slicing bread."
    outs = {add_noise(text, random.Random(i), NoiseConfig(typo_per_word=0.3)) for i in range(200)}
    assert len(outs) > 100
    assert any(o == o.lower() for o in outs)
    assert any("I'm" in o or "im " in o.lower() for o in outs)
    typo_words = {w for o in outs for w in o.lower().split()} - set(text.lower().split())
    assert {"kichen", "kitchhen", "knfie", "scissors"} & typo_words or len(typo_words) > 50


def test_templates_expand_alternations_and_fill_slots():
    t = Template("direct.000", "direct", "[could|can] you [pass|hand] me {obj}[ please|]?")
    forms = {t.render(random.Random(i), obj="the cup") for i in range(100)}
    assert len(forms) == 8
    assert all(f.endswith("?") and "the cup" in f and "  " not in f for f in forms)
    with pytest.raises(DataError, match="needs slot 'obj'"):
        t.render(random.Random(0))


def test_template_groups_are_broad_and_ids_unique():
    bank = human_bank()
    assert len(bank.ids()) == len(set(bank.ids())) > 260
    assert len(bank.get("direct", added=0)) >= 50
    assert all(len(v) >= 4 for v in REPLY_TEMPLATES.values())


def test_bank_never_picks_held_out_templates_for_training():
    bank = TemplateBank({"g": ["a", "b", "c", "d"]})
    held = frozenset({"g.000", "g.001"})
    rng = random.Random(0)
    assert {bank.pick("g", rng, held).id for _ in range(200)} == {"g.002", "g.003"}
    assert {bank.pick("g", rng, held, prefer_held_out=0.9).id for _ in range(200)} >= held


def test_tidy_removes_the_gaps_empty_alternations_leave():
    assert tidy("pass me  the cup , please .") == "pass me the cup, please."


@pytest.mark.parametrize("phrase, kind", [
    ("my throat is parched", "state"), ("I'm thirsty", "state"), ("make guacamole", "verb"),
    ("something crunchy to eat", "thing"), ("a piece of fruit", "noun"), ("milk for my tea", "noun"),
    ("pulling an all-nighter", "activity"), ("it's freezing in here", "state"),
])
def test_need_phrases_are_classified(phrase, kind):
    assert classify(phrase) == kind


def test_need_forms_read_as_english():
    assert "I want to make guacamole" in need_forms("make guacamole").clauses
    assert need_forms("make guacamole").purpose == "to make guacamole"
    assert need_forms("something crunchy to eat").purpose == "crunchy to eat"
    assert need_forms("my throat is parched").state == "my throat is parched"
    assert need_forms("slice it for the sandwich").purpose is None  # "something to slice it" would dangle
    assert reason_from_need(need_forms("slice the bread"), random.Random(0)).endswith("slice the bread")
