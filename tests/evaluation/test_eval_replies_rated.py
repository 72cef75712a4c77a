"""``manigpt-bt eval replies --rated``: the share rated sensible, and replies that changed since; no model."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from evalkit import ScriptedPolicy, case, write_jsonl

from manigpt_bt import cli
from manigpt_bt.errors import DataError
from manigpt_bt.evaluation import commands
from manigpt_bt.evaluation.rated_replies import load_rated

CASES = [
    case("d1", "direct", "pass the apple", [{"action": "grasp", "objects": ["apple"]}]),
    case("c1", "chat", "hello", [{"action": "respond", "objects": []}]),
    case("x1", "absent", "give me the toaster", [{"action": "respond", "objects": []}]),
]
SCRIPT = {"pass the apple": "grasp(apple)", "hello": "respond()", "give me the toaster": "grasp(plate)"}


@pytest.fixture
def scripted(monkeypatch):
    policy = ScriptedPolicy(SCRIPT)
    monkeypatch.setattr(commands, "load_model_policy", lambda model_dir: policy)
    return policy


def rated(id, query, action, rating, note="", source=None):
    row = {"id": id, "model": "manigpt_bt/assets/models/manigpt-joint", "commit": "abc123", "query": query,
           "action": action, "reply": f"ok {action}", "rating": rating, "note": note}
    return {**row, "source": source} if source else row


def test_rated_prints_the_share_and_passes_when_the_replies_are_unchanged(tmp_path, scripted, capsys):
    source = write_jsonl(tmp_path / "cases.jsonl", CASES)
    sheet = write_jsonl(tmp_path / "rated.jsonl", [
        rated("d1", "pass the apple", "grasp(apple)", "sensible", source=str(source)),
        rated("c1", "hello", "respond()", "sensible"),
        rated("x1", "give me the toaster", "grasp(plate)", "not sensible", "hands a plate for the toaster")])
    assert cli.main(["eval", "replies", "--rated", str(sheet)]) == 0
    out = capsys.readouterr().out
    assert "2 of 3 sensible (66.7 %)" in out
    assert "all 3 actions and replies are what" in out
    # the cases reached the policy through the same path as 'eval replies': the guard, then reply
    assert [ctx.query for ctx in scripted.seen] == ["pass the apple", "hello", "give me the toaster"]


def test_rated_says_how_many_replies_differ_and_exits_1(tmp_path, scripted, capsys):
    source = write_jsonl(tmp_path / "cases.jsonl", CASES)
    sheet = write_jsonl(tmp_path / "rated.jsonl", [
        rated("d1", "pass the apple", "grasp(apple)", "sensible"),
        {**rated("x1", "give me the toaster", "respond()", "sensible"), "reply": "There's no toaster."}])
    assert cli.main(["eval", "replies", str(source), "--rated", str(sheet), "--json"]) == 1
    result = json.loads(capsys.readouterr().out)
    assert (result["sensible"], result["rated"], result["differ"]) == (2, 2, 1)
    assert result["differences"] == [{"id": "x1", "rated": {"action": "respond()", "reply": "There's no toaster."},
                                      "now": {"action": "grasp(plate)", "reply": "ok grasp(plate)"}}]


def test_a_not_sensible_rating_needs_a_note(tmp_path):
    sheet = write_jsonl(tmp_path / "rated.jsonl", [rated("x1", "give me the toaster", "grasp(plate)", "not sensible")])
    with pytest.raises(DataError, match="needs a note"):
        load_rated(sheet)


def test_the_shipped_sheet_has_100_ratings_of_the_offscript_set():
    root = Path(__file__).resolve().parents[2]
    rows = load_rated(root / "evals" / "replies" / "rated.jsonl")
    offscript = {json.loads(line)["id"] for line in (root / "evals" / "replies" / "offscript.jsonl").open()}
    assert len(rows) == 100 and {r["id"] for r in rows} <= offscript
    assert {r["model"] for r in rows} == {"manigpt_bt/assets/models/manigpt-joint"}
    assert all(r["commit"] for r in rows)  # a re-rated row names the reply writer it rated


def test_replies_without_a_file_or_a_sheet_is_a_usage_error(scripted, capsys):
    assert cli.main(["eval", "replies"]) == 2
    assert "--rated" in capsys.readouterr().err
