"""Export to the eval format (eval-format.md) and the stats of a data folder."""

from __future__ import annotations

import json

import pytest

from manigpt_bt.data.build import GenerateConfig, generate_dataset
from manigpt_bt.data.export import export_eval
from manigpt_bt.data.records import read_dialogues
from manigpt_bt.data.stats import dataset_stats, distinct_n, format_stats, frame
from manigpt_bt.errors import DataError, UsageError

CATEGORIES = {"direct", "ambiguous", "absent", "danger", "chat", "multi"}


@pytest.fixture(scope="module")
def data_dir(kb, tmp_path_factory):
    out = tmp_path_factory.mktemp("data")
    generate_dataset(kb, GenerateConfig(n=3000, seed=1, seed_file=None, test_share=0.2), out)
    return out


def test_every_turn_becomes_a_case_with_its_history(data_dir, tmp_path):
    out = tmp_path / "test_eval.jsonl"
    cases = export_eval("test", data_dir, out=out)
    dialogues = list(read_dialogues(data_dir / "test.jsonl"))
    assert len(cases) == sum(len(d.dialogue) for d in dialogues)
    lines = [json.loads(x) for x in out.read_text().splitlines()]
    assert lines == cases
    for c in cases:
        assert set(c) == {"id", "category", "scene", "objects", "history", "query", "expect"}
        assert c["category"] in CATEGORIES
        (exp,) = c["expect"]
        assert set(exp["objects"]) <= set(c["objects"])
        assert all({"human", "action", "ai"} <= set(h) for h in c["history"])
    by_id = {c["id"]: c for c in cases}
    assert len(by_id) == len(cases)
    yes = [c for c in cases if c["id"].endswith("-confirm_yes")]
    assert yes and all(c["category"] == "multi" and c["history"] and c["expect"][0]["action"] == "grasp" for c in yes)
    needs = [c for c in cases if c["id"].endswith("-need")]
    assert needs and all(c["category"] == "ambiguous" and c["expect"][0]["action"] == "confirm" for c in needs)


def test_paper_preset_is_50_50_50_single_turn(data_dir):
    cases = export_eval("test", data_dir, preset="paper", seed=4)
    counts = {c: sum(x["category"] == c for x in cases) for c in ("direct", "ambiguous", "absent")}
    assert counts == {"direct": 50, "ambiguous": 50, "absent": 50}
    assert all(not c["history"] for c in cases)
    assert cases == export_eval("test", data_dir, preset="paper", seed=4)
    assert cases != export_eval("test", data_dir, preset="paper", seed=5)


def test_export_errors_are_clear(data_dir, tmp_path):
    with pytest.raises(UsageError, match="unknown split 'dev'"):
        export_eval("dev", data_dir)
    with pytest.raises(UsageError, match="not found; run 'manigpt-bt data generate"):
        export_eval("test", tmp_path)
    with pytest.raises(UsageError, match="unknown preset"):
        export_eval("test", data_dir, preset="tiny")
    small = tmp_path / "small.jsonl"
    small.write_text((data_dir / "test.jsonl").read_text().splitlines()[0] + "\n")
    with pytest.raises(DataError, match="the paper preset needs 50"):
        export_eval(str(small), None, preset="paper")


def test_distinct_n_and_frames():
    assert distinct_n(["a b c", "a b c"], 2) == 0.5
    assert distinct_n(["a b c d"], 3) == 1.0
    assert distinct_n([], 2) == 0.0
    assert frame("Pass me the Coffee Mug please", ["coffee mug", "mug"]) == "pass me the <obj> please"


def test_stats_count_what_is_there(data_dir):
    stats = dataset_stats(data_dir)
    train = stats["splits"]["train"]
    assert train["dialogues"] == sum(int(v) for v in train["turns_per_dialogue"].values())
    assert sum(train["situations"].values()) == train["turns"] == sum(train["actions"].values())
    assert set(train["actions"]) == {"grasp", "confirm", "respond", "refuse"}
    assert 0 < train["distinct_2"] < train["distinct_3"] <= 1
    novelty = stats["novelty"]
    # The test split uses held-out templates, places and objects, so much of its phrasing is new.
    assert novelty["turns_unseen_frame"] > stats["validation_novelty"]["turns_unseen_frame"]
    table = format_stats(stats)
    assert "| distinct_2 |" in table and "| test vs train | share |" in table
