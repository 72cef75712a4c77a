"""The text prompt the Hugging Face causal family reads."""

from __future__ import annotations

from manigpt_bt.data.records import make_instruction
from manigpt_bt.dialogue import DialogueContext, Turn
from manigpt_bt.model.prompt import dialogue_prompt, scene_prompt, window_history


def test_the_scene_is_worded_as_the_training_data_words_it():
    labels = ["apple", "scissors", "vinegar", "cup"]
    assert scene_prompt("a kitchen", labels) == make_instruction("a kitchen", labels)
    assert scene_prompt("a kitchen", labels) == "You are in a kitchen. You can see an apple, scissors, some vinegar and a cup."
    assert scene_prompt("  ", []) == "You are in a room. You can see nothing on the table."


def test_the_prompt_ends_where_the_action_is_written():
    ctx = DialogueContext(scene="a den", objects=["lamp"], query="pass me the lamp\x07",
                          history=[Turn("hi", "respond()", "Hello!")])
    lines = dialogue_prompt(ctx).split("\n")
    assert lines == ["You are in a den. You can see a lamp.", "Human: hi", "Action: respond()", "AI: Hello!",
                     "Human: pass me the lamp", "Action:"]


def test_windowing_drops_the_oldest_turns_first():
    turns = [Turn(f"q{i}", "respond()", f"a{i}") for i in range(5)]
    assert window_history(turns, lambda kept: len(kept) <= 2) == turns[-2:]
    assert window_history(turns, lambda kept: True, max_turns=0) == []


def test_a_blank_label_still_gives_a_prompt():
    # (hypothesis found it: the data's article rule read the last word of an empty label)
    assert scene_prompt("", ["", "cup"]).endswith(" and a cup.")
