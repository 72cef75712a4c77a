"""Replies: label copying, detokenisation, and the shipped model's decoding rules."""

from __future__ import annotations

import re

import pytest

from manigpt_bt.dialogue import DialogueContext
from manigpt_bt.model import EMBEDDED_BASELINE_DIR as DEFAULT_MODEL_DIR  # the embedded family's replies
from manigpt_bt.model import load_policy
from manigpt_bt.model.reply_text import detokenize, reply_steps


def test_detokenize_joins_pieces_and_fixes_case():
    pieces = ["here", "'", "s", "an", "apple", "and", "a", "mug", ".", "i", "'", "m", "glad", "."]
    assert detokenize(pieces) == "Here's an apple and a mug. I'm glad."
    assert detokenize(["wood", "##en", "spoon", "?"]) == "Wooden spoon?"


def test_label_mentions_become_whole_label_steps():
    from manigpt_bt.model.encoder import shared_encoder

    tok = shared_encoder().tokenizer
    steps = reply_steps("Here's the water bottle and two apples.", ["apple", "water bottle"], tok)
    assert ("L", 1) in steps and ("L", 0) in steps
    assert all(kind in ("L", "W") for kind, _ in steps)


@pytest.mark.skipif(not (DEFAULT_MODEL_DIR / "model.safetensors").is_file(), reason="the shipped model is missing")
def test_shipped_model_names_each_object_once_and_never_an_unseen_one():
    policy = load_policy()
    labels = ["apple", "fork", "kitchen knife", "mug", "orange", "water bottle"]
    ctx = DialogueContext("a kitchen", labels, [], "what's on the table?")
    reply = policy.reply(ctx, policy.decide(ctx).action, "done")
    for label in labels:
        assert len(re.findall(r"\b" + re.escape(label) + r"\b", reply)) <= 1, reply
    assert "  " not in reply and reply[:1].isupper()


@pytest.mark.skipif(not (DEFAULT_MODEL_DIR / "model.safetensors").is_file(), reason="the shipped model is missing")
def test_shipped_model_hand_over_names_only_what_it_hands_over():
    # "the mug and a spoon" with no spoon in view: the model hands over the mug alone, and its
    # reply, planned for two objects, once filled the second place with another label in view.
    from manigpt_bt.actions import Action

    policy = load_policy()
    labels = ["mug", "fork", "water bottle", "apple", "banana"]
    for query, taken in (("could you pass me the mug and a spoon", "mug"),
                         ("hand me the banana and a spoon please", "banana")):
        ctx = DialogueContext("a kitchen", labels, [], query)
        for name in ("grasp", "confirm"):
            reply = policy.reply(ctx, Action(name, [taken]), "done").lower()
            assert taken in reply and not any(lab in reply for lab in labels if lab != taken), reply
    # The verb was planned for two objects ("Here are the mug."): it agrees with the one named.
    ctx = DialogueContext("a kitchen", labels, [], "pass me the mug and the fork")
    reply = policy.reply(ctx, Action("grasp", ["mug"]), "done")
    assert "mug" in reply and "fork" not in reply, reply
    assert not re.search(r"\bhere are\b|\bare the mug\b|\bthey are\b", reply.lower()), reply


def test_a_word_copied_from_the_query_gets_the_training_replies_article():
    from manigpt_bt.model.embedded import _article_before_copies
    from manigpt_bt.model.modeling_manigpt import KIND_LABEL, KIND_QUERY, KIND_VOCAB

    V, L, Q = KIND_VOCAB, KIND_LABEL, KIND_QUERY
    said = ["i", "don", "'", "t", "see", "a", "vine", "##gar", "here", "."]
    assert detokenize(_article_before_copies(said, [V, V, V, V, V, V, Q, Q, V, V])) == "I don't see any vinegar here."
    assert _article_before_copies(["see", "a", "scissors"], [V, V, Q]) == ["see", "scissors"]
    assert _article_before_copies(["see", "a", "umbrella"], [V, V, Q]) == ["see", "an", "umbrella"]
    # A label in view gets its own article, whichever one the decoder wrote before it.
    assert _article_before_copies(["see", "a", "apple"], [V, V, L]) == ["see", "an", "apple"]
    assert _article_before_copies(["see", "an", "mug", "and", "a", "rice"], [V, V, L, V, V, L]) == \
        ["see", "a", "mug", "and", "some", "rice"]
    assert _article_before_copies(["see", "a", "scissors"], [V, V, L]) == ["see", "scissors"]
    assert _article_before_copies(["the", "mug"], [V, L]) == ["the", "mug"]


@pytest.mark.skipif(not (DEFAULT_MODEL_DIR / "model.safetensors").is_file(), reason="the shipped model is missing")
def test_shipped_model_says_any_before_an_absent_mass_noun():
    policy = load_policy()
    ctx = DialogueContext("a kitchen", ["apple", "fork", "mug"], [], "could you pass me the vinegar")
    reply = policy.reply(ctx, policy.decide(ctx).action, "done")
    assert "a vinegar" not in reply.lower(), reply
