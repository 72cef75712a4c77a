"""``manigpt-bt eval intents``: predictions file, tables, JSON, errors without tracebacks."""

from __future__ import annotations

import json

import pytest
from evalkit import ScriptedPolicy, case, write_jsonl

from manigpt_bt import cli
from manigpt_bt.evaluation import commands
from manigpt_bt.evaluation.intents import percentile

CASES = [
    case("d1", "direct", "Could you pass me the apple?", [{"action": "grasp", "objects": ["apple"]}]),
    case("a1", "ambiguous", "something for my cereal", [{"action": "confirm", "objects": ["milk carton"]}]),
    case("x1", "absent", "Give me the toaster", [{"action": "respond", "objects": []}]),
    case("m1", "multi", "yes please", [{"action": "grasp", "objects": ["apple"]}],
         history=[{"human": "I'm peckish", "action": "confirm(apple)", "ai": "The apple?"}]),
]
SCRIPT = {"Could you pass me the apple?": "grasp(apple)", "something for my cereal": "grasp(milk carton)",
          "Give me the toaster": "grasp(plate)", "yes please": "grasp(apple)"}


@pytest.fixture
def scripted(monkeypatch):
    policy = ScriptedPolicy(SCRIPT)
    monkeypatch.setattr(commands, "load_model_policy", lambda model_dir: policy)
    return policy


def test_intents_writes_predictions_and_prints_a_table(tmp_path, scripted, capsys):
    path = write_jsonl(tmp_path / "cases.jsonl", CASES)
    out = tmp_path / "pred.jsonl"
    assert cli.main(["eval", "intents", str(path), "--out", str(out)]) == 0
    text = capsys.readouterr().out
    for row in ("direct", "ambiguous", "absent", "multi", "overall", "p50", "p95"):
        assert row in text
    lines = [json.loads(line) for line in out.read_text().splitlines()]
    assert [p["id"] for p in lines] == ["d1", "a1", "x1", "m1"]
    assert set(lines[0]) == {"id", "action", "objects", "response", "latency_ms"}
    assert lines[1] == {**lines[1], "action": "grasp", "objects": ["milk carton"], "response": "ok grasp(milk carton)"}
    assert all(p["latency_ms"] >= 0 for p in lines)
    # the history reached the policy as turns
    assert scripted.seen[3].history[0].action == "confirm(apple)"


def test_intents_json(tmp_path, scripted, capsys):
    path = write_jsonl(tmp_path / "cases.jsonl", CASES)
    assert cli.main(["eval", "intents", str(path), "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["overall"] == {"n": 4, "strict": 0.5, "intent": 0.75, "hallucinated": 0}
    assert result["categories"]["ambiguous"]["intent"] == 1.0
    assert set(result["latency_ms"]) == {"p50", "p95", "mean"}
    # always sure (1.0), right half the time: calibration is off by 0.5
    assert result["ece"] == 0.5


def test_bad_file_is_an_error_message_with_file_and_line(tmp_path, scripted, capsys):
    path = tmp_path / "bad.jsonl"
    path.write_text(json.dumps(CASES[0]) + "\n{not json\n")
    assert cli.main(["eval", "intents", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"{path}:2" in err and "bad JSON" in err and "Traceback" not in err


def test_baseline_option(tmp_path, tiny_kb, monkeypatch, capsys):
    monkeypatch.setattr("manigpt_bt.evaluation.baselines.load_knowledge", lambda: tiny_kb)
    path = write_jsonl(tmp_path / "cases.jsonl", CASES)
    out = tmp_path / "pred.jsonl"
    assert cli.main(["eval", "intents", str(path), "--baseline", "ingress", "--out", str(out), "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["policy"] == "INGRESS"
    preds = [json.loads(line) for line in out.read_text().splitlines()]
    assert all(p["action"] == "grasp" for p in preds)  # it cannot do anything else
    assert result["categories"]["absent"]["intent"] == 0.0 and result["overall"]["hallucinated"] == 0


def test_percentile():
    assert percentile([], 50) == 0.0
    assert percentile([3.0, 1.0, 2.0], 50) == 2.0
    assert percentile([0.0, 10.0], 95) == pytest.approx(9.5)


class ForgetfulScripted(ScriptedPolicy):
    """A scripted test double that records which objects it was told to forget."""

    forgotten: set[str] = set()

    def forget(self, labels: set[str]) -> int:
        self.forgotten = set(labels)
        return 0


def test_forget_objects_from_a_manifest_or_a_label_file(tmp_path, monkeypatch, capsys):
    policy = ForgetfulScripted(SCRIPT)
    monkeypatch.setattr(commands, "load_model_policy", lambda model_dir: policy)
    path = write_jsonl(tmp_path / "cases.jsonl", CASES)
    data = tmp_path / "data"
    data.mkdir()
    (data / "manifest.json").write_text(json.dumps({"held_out_objects": ["Apple", "toaster"]}))
    assert cli.main(["eval", "intents", str(path), "--forget-objects", str(data)]) == 0
    assert policy.forgotten == {"apple", "toaster"}
    assert "knowing nothing of 2 objects" in capsys.readouterr().out
    labels = tmp_path / "labels.txt"
    labels.write_text("# objects\nmilk carton\n\n")
    assert cli.main(["eval", "intents", str(path), "--forget-objects", str(labels)]) == 0
    assert policy.forgotten == {"milk carton"}


def test_forget_objects_needs_a_model_that_can_forget(tmp_path, scripted, capsys):
    path = write_jsonl(tmp_path / "cases.jsonl", CASES)
    labels = tmp_path / "labels.txt"
    labels.write_text("apple\n")
    assert cli.main(["eval", "intents", str(path), "--forget-objects", str(labels)]) != 0
    assert "knowledge index" in capsys.readouterr().err
