"""Dialogue records: schema checks with file:line, and the prompt's wording."""

from __future__ import annotations

import json
import re

import pytest

from manigpt_bt.data.records import article, dialogue_from_json, make_instruction, read_dialogues
from manigpt_bt.errors import DataError

GOOD = {"id": "x-1", "scenario": "kitchen", "instruction": "You are in a kitchen. You can see an apple and a cup.",
        "objects": ["apple", "cup"],
        "dialogue": [{"human": "I'm peckish", "action": "confirm(apple)", "ai": "Would you like the apple?",
                      "situation": "need"},
                     {"human": "yes", "action": "grasp(apple)", "ai": "Sorry, I couldn't reach the apple.",
                      "situation": "confirm_yes", "outcome": "I couldn't reach the apple"}]}


def with_turn(**changes):
    d = json.loads(json.dumps(GOOD))
    d["dialogue"][0].update(changes)
    return d


def test_good_record_round_trips():
    d = dialogue_from_json(GOOD)
    assert d.to_json() == GOOD
    assert d.scene() == "a kitchen"
    assert d.dialogue[1].as_turn().outcome == "I couldn't reach the apple"


@pytest.mark.parametrize("record, message", [
    (with_turn(action="grasp(banana)"), "names 'banana', which is not in view"),
    (with_turn(action="fetch(apple)"), "unknown action 'fetch'"),
    (with_turn(action="grasp apple"), "malformed action"),
    (with_turn(action="grasp(Apple)"), "should be written 'grasp(apple)'"),
    (with_turn(situation="chitchat"), "unknown situation 'chitchat'"),
    (with_turn(outcome="it slipped"), "only a grasp turn can have a failure outcome"),
    (with_turn(human=""), "field 'human' must be a non-empty str"),
    ({**GOOD, "objects": ["apple", "apple"]}, "lists a label twice"),
    ({**GOOD, "dialogue": []}, "'dialogue' is empty"),
    ({**GOOD, "colour": "red"}, "unknown field"),
    ({k: v for k, v in GOOD.items() if k != "instruction"}, "missing field 'instruction'"),
])
def test_bad_records_say_what_is_wrong(record, message):
    with pytest.raises(DataError, match=re.escape(message)):
        dialogue_from_json(record, where="f.jsonl:3")


def test_file_errors_give_file_and_line(tmp_path):
    path = tmp_path / "d.jsonl"
    path.write_text(json.dumps(GOOD) + "\n{not json\n", encoding="utf-8")
    with pytest.raises(DataError, match=r"invalid JSON.* at .*d\.jsonl:2:2"):
        list(read_dialogues(path))
    path.write_text(json.dumps(GOOD) + "\n" + json.dumps(with_turn(action="grasp(pear)")) + "\n", encoding="utf-8")
    with pytest.raises(DataError, match=r"d\.jsonl:2 \(turn 1\)"):
        list(read_dialogues(path))
    with pytest.raises(DataError, match="dialogue file not found"):
        list(read_dialogues(tmp_path / "missing.jsonl"))


@pytest.mark.parametrize("label, expected", [
    ("apple", "an apple"), ("cup", "a cup"), ("scissors", "scissors"), ("glass", "a glass"),
    ("usb cable", "a usb cable"), ("olive oil", "some olive oil"), ("thermos", "a thermos"),
    ("utility knife", "a utility knife"), ("umbrella", "an umbrella"),
])
def test_articles(label, expected):
    assert article(label) == expected


def test_instruction_lists_objects_with_articles():
    assert make_instruction("an office", ["pen", "scissors", "apple"]) == \
        "You are in an office. You can see a pen, scissors and an apple."
