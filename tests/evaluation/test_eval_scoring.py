"""Scoring of eval-format cases: strict vs intent, alternatives, label case and order, file errors."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from evalkit import case, write_jsonl

from manigpt_bt.errors import DataError
from manigpt_bt.evaluation.scoring import (
    Prediction,
    expected_calibration_error,
    format_report,
    hallucinated,
    intent_correct,
    load_cases,
    parse_case,
    reply_agrees,
    score,
    strict_correct,
)

SHARED_EXAMPLES = Path("/work/shared/eval-examples.jsonl")


def expect_of(record):
    return parse_case(record, "mem:1").expect


def pred(action, *objects):
    return Prediction("x", action, list(objects))


# Each row: expected answers, predicted action and objects, strict verdict, intent verdict.
SCORING_TABLE = [
    # grasp and confirm stand for each other only under intent
    ([{"action": "confirm", "objects": ["blanket"]}], ("grasp", "blanket"), False, True),
    ([{"action": "confirm", "objects": ["blanket"]}], ("confirm", "blanket"), True, True),
    ([{"action": "grasp", "objects": ["apple"]}], ("confirm", "apple"), False, True),
    # a different object is wrong under both
    ([{"action": "grasp", "objects": ["apple"]}], ("grasp", "cup"), False, False),
    # object sets: order ignored, subsets and supersets wrong
    ([{"action": "grasp", "objects": ["apple", "cup"]}], ("grasp", "cup", "apple"), True, True),
    ([{"action": "grasp", "objects": ["apple", "cup"]}], ("grasp", "apple"), False, False),
    ([{"action": "grasp", "objects": ["apple"]}], ("grasp", "apple", "cup"), False, False),
    # labels are compared case-insensitively
    ([{"action": "grasp", "objects": ["Apple"]}], ("grasp", "APPLE"), True, True),
    # respond/refuse: scored on the action alone, even when labels are named on either side
    ([{"action": "refuse", "objects": ["blanket"]}], ("refuse",), True, True),
    ([{"action": "refuse", "objects": []}], ("refuse", "blanket"), True, True),
    ([{"action": "respond", "objects": []}], ("refuse",), False, False),
    ([{"action": "respond", "objects": []}], ("grasp", "apple"), False, False),
    # an object answer is not met by respond naming the right object
    ([{"action": "grasp", "objects": ["apple"]}], ("respond", "apple"), False, False),
    # alternatives: any accepted answer counts
    ([{"action": "confirm", "objects": ["blanket"]}, {"action": "respond", "objects": []}],
     ("respond",), True, True),
    ([{"action": "confirm", "objects": ["blanket"]}, {"action": "confirm", "objects": ["cushion"]}],
     ("grasp", "cushion"), False, True),
]


@pytest.mark.parametrize(("expect", "predicted", "strict", "intent"), SCORING_TABLE)
def test_strict_and_intent_verdicts(expect, predicted, strict, intent):
    objects = ["apple", "cup", "blanket", "cushion"]
    answers = expect_of(case("c", "x", "q", expect, objects=objects))
    p = pred(*predicted)
    assert strict_correct(p, answers) is strict
    assert intent_correct(p, answers) is intent


def test_report_per_category_and_overall(tmp_path):
    path = write_jsonl(tmp_path / "cases.jsonl", [
        case("d1", "direct", "the apple please", [{"action": "grasp", "objects": ["apple"]}]),
        case("d2", "direct", "the cup please", [{"action": "grasp", "objects": ["cup"]}]),
        case("a1", "ambiguous", "cereal", [{"action": "confirm", "objects": ["milk carton"]}]),
        case("x1", "absent", "toaster", [{"action": "respond", "objects": []}]),
    ])
    cases = load_cases(path)
    preds = [Prediction("d1", "grasp", ["apple"]), Prediction("d2", "grasp", ["plate"]),
             Prediction("a1", "grasp", ["Milk Carton"]), Prediction("x1", "grasp", ["toaster"])]
    report = score(cases, preds)
    assert list(report.categories) == ["direct", "ambiguous", "absent"]
    assert (report.categories["direct"].strict, report.categories["direct"].intent) == (1, 1)
    assert report.categories["ambiguous"].strict_rate == 0.0
    assert report.categories["ambiguous"].intent_rate == 1.0
    assert report.categories["absent"].intent == 0
    assert report.overall.n == 4 and report.overall.strict == 1 and report.overall.intent == 2
    assert report.overall.hallucinated == 1  # the toaster is not in view
    text = format_report(report)
    assert "overall" in text and "50.0%" in text and "25.0%" in text


def test_hallucination_counts_objects_not_in_view_case_insensitively():
    c = parse_case(case("c", "x", "q", [{"action": "respond"}]), "mem:1")
    assert not hallucinated(Prediction("c", "grasp", ["MILK CARTON"]), c)
    assert hallucinated(Prediction("c", "grasp", ["milk"]), c)
    assert hallucinated(Prediction("c", "fly", []), c)


@pytest.mark.parametrize(("action", "objects", "reply", "verdict"), [
    ("grasp", ["apple"], "Here's the apple.", True),
    ("grasp", ["apple"], "Here are the APPLES.", True),  # case and plural endings do not matter
    ("grasp", ["apple", "cup"], "Here are the apple and the cup.", True),
    ("grasp", ["apple", "cup"], "Here you are, the cup.", False),  # one of the two objects unnamed
    ("grasp", ["apple"], "No problem at all.", False),  # the object unnamed
    ("confirm", ["cup"], "Would the cup or the plate do?", False),  # a label the action does not take
    ("grasp", ["milk carton"], "Here's the milk carton.", True),
    ("respond", [], "I don't see a spoon, but there is a cup.", None),  # respond may name any label
    ("grasp", ["apple"], "", None),  # no reply to check
])
def test_reply_agrees_checks_grasp_and_confirm_replies(action, objects, reply, verdict):
    c = parse_case(case("c", "x", "q", [{"action": "respond"}]), "mem:1")
    assert reply_agrees(Prediction("c", action, objects, reply), c) is verdict


def test_a_label_inside_a_chosen_one_is_not_named():
    c = parse_case(case("c", "x", "q", [{"action": "respond"}], objects=["coffee mug", "mug"]), "mem:1")
    assert reply_agrees(Prediction("c", "grasp", ["coffee mug"], "Here's the coffee mug."), c) is True
    assert reply_agrees(Prediction("c", "grasp", ["coffee mug"], "Here's the mug."), c) is False


def test_report_counts_reply_agreement(tmp_path):
    cases = load_cases(write_jsonl(tmp_path / "c.jsonl", [
        case("a", "x", "q", [{"action": "grasp", "objects": ["apple"]}]),
        case("b", "x", "q", [{"action": "grasp", "objects": ["cup"]}]),
        case("c", "x", "q", [{"action": "respond"}])]))
    report = score(cases, [Prediction("a", "grasp", ["apple"], "Here's the apple."),
                           Prediction("b", "grasp", ["cup"], "Here you go."),
                           Prediction("c", "respond", [], "Hello!")])
    assert (report.replies.n, report.replies.agree) == (2, 1)
    assert report.to_json()["replies"] == {"n": 2, "agree": 0.5}
    assert "1/2 (50.0%)" in format_report(report)


def test_missing_and_duplicate_predictions_are_errors(tmp_path):
    cases = load_cases(write_jsonl(tmp_path / "c.jsonl", [case("a", "x", "q", [{"action": "respond"}]),
                                                          case("b", "x", "q", [{"action": "respond"}])]))
    with pytest.raises(DataError, match="no prediction for 1 case"):
        score(cases, [Prediction("a", "respond", [])])
    with pytest.raises(DataError, match="two predictions"):
        score(cases, [Prediction("a", "respond", []), Prediction("a", "respond", [])])


def test_history_becomes_turns_and_context(tmp_path):
    hist = [{"human": "I'm peckish", "action": "confirm(Apple)", "ai": "The apple?"}]
    c = load_cases(write_jsonl(tmp_path / "c.jsonl", [
        case("m", "multi", "yes", [{"action": "grasp", "objects": ["apple"]}], history=hist)]))[0]
    ctx = c.context()
    assert ctx.query == "yes" and ctx.scene == "a kitchen" and ctx.objects[0] == "apple"
    assert ctx.history[0].action == "confirm(apple)"  # in the visible spelling
    assert c.where.endswith("c.jsonl:1")


def test_action_syntax_in_expect_is_accepted():
    answers = expect_of(case("c", "x", "q", [{"action": "grasp(apple, cup)"}]))
    assert answers[0].action == "grasp" and answers[0].object_set() == {"apple", "cup"}


def test_shared_examples_load():
    if not SHARED_EXAMPLES.exists():
        pytest.skip("shared examples not present")
    cases = load_cases(SHARED_EXAMPLES)
    assert {c.category for c in cases} >= {"direct", "ambiguous", "absent", "danger", "chat", "multi"}


GOOD = case("ok", "direct", "the apple", [{"action": "grasp", "objects": ["apple"]}])


@pytest.mark.parametrize(("line", "message"), [
    ('{"id": "a", "category": ', "bad JSON"),
    ("[1, 2]", "expected a JSON object"),
    (json.dumps({k: v for k, v in GOOD.items() if k != "query"}), "missing field query"),
    (json.dumps({k: v for k, v in GOOD.items() if k not in ("query", "expect")}), "missing fields query, expect"),
    (json.dumps({**GOOD, "expect": [{"action": "grasp", "objects": ["toaster"]}]}), "'toaster', which is not in objects"),
    (json.dumps({**GOOD, "expect": [{"action": "fetch", "objects": ["apple"]}]}), "not one of grasp"),
    (json.dumps({**GOOD, "expect": [{"action": "grasp", "objects": []}]}), "grasp needs at least one object"),
    (json.dumps({**GOOD, "expect": []}), "non-empty list"),
    (json.dumps({**GOOD, "objects": "apple"}), "objects must be a list"),
    (json.dumps({**GOOD, "history": [{"human": "hi", "action": "grasp(toaster)", "ai": ""}]}), "history\\[0\\]"),
    (json.dumps({**GOOD, "query": 3}), "query must be a string"),
])
def test_bad_lines_name_file_and_line(tmp_path, line, message):
    path = tmp_path / "bad.jsonl"
    path.write_text(json.dumps(GOOD | {"id": "first"}) + "\n\n" + line + "\n", encoding="utf-8")
    with pytest.raises(DataError, match=message) as info:
        load_cases(path)
    assert f"{path}:3" in str(info.value)  # the blank line 2 is skipped but counted


def test_duplicate_ids_and_empty_files(tmp_path):
    with pytest.raises(DataError, match=r"duplicate id 'ok' \(first at .*:1\).*:2"):
        load_cases(write_jsonl(tmp_path / "dup.jsonl", [GOOD, GOOD]))
    (tmp_path / "empty.jsonl").write_text("\n")
    with pytest.raises(DataError, match="holds no cases"):
        load_cases(tmp_path / "empty.jsonl")
    with pytest.raises(DataError, match="no such file"):
        load_cases(tmp_path / "nope.jsonl")


def test_copy_of_shared_examples_with_one_broken_line(tmp_path):
    if not SHARED_EXAMPLES.exists():
        pytest.skip("shared examples not present")
    path = tmp_path / "ex.jsonl"
    shutil.copy(SHARED_EXAMPLES, path)
    lines = path.read_text().splitlines()
    lines[3] = lines[3].replace('"milk carton"]}]', '"oven"]}]')
    record = json.loads(lines[3])
    record["expect"] = [{"action": "grasp", "objects": ["oven"]}]
    lines[3] = json.dumps(record)
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(DataError, match=f"{path}:4"):
        load_cases(path)


def test_expected_calibration_error():
    assert expected_calibration_error([0.9, 0.9, 0.9, 0.9], [True, True, True, False]) == pytest.approx(0.15)
    assert expected_calibration_error([0.25, 0.75], [False, True]) == pytest.approx(0.25)
    assert expected_calibration_error([], []) != expected_calibration_error([], [])  # NaN: nothing to measure
