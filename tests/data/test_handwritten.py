"""The hand-written training cases: well formed, split by case, bad lines named by file and line."""

from __future__ import annotations

import json

import pytest

from manigpt_bt.data import handwritten
from manigpt_bt.errors import DataError


def _case(i: int, **over) -> dict:
    return {"id": f"t-{i}", "category": "plain", "scene": "a kitchen", "objects": ["mug", "apple"],
            "history": [], "query": "the mug please", "expect": [{"action": "grasp", "objects": ["mug"]}],
            "harm": None, **over}


def test_the_shipped_files_load_and_the_splits_are_disjoint():
    train, dev = handwritten.load("train"), handwritten.load("dev")
    assert train and dev
    assert not {c["id"] for c in train} & {c["id"] for c in dev}
    assert len(dev) < len(train) / 3


def test_the_split_is_fixed_by_the_id(tmp_path):
    (tmp_path / "a.jsonl").write_text("".join(json.dumps(_case(i)) + "\n" for i in range(70)))
    dev = handwritten.load("dev", folder=tmp_path)
    assert [c["id"] for c in dev] == [c["id"] for c in handwritten.load("dev", folder=tmp_path)]
    assert all(handwritten.in_dev(c["id"]) for c in dev) and 0 < len(dev) < 70


@pytest.mark.parametrize("bad, says", [
    ({"expect": [{"action": "grasp", "objects": ["knife"]}]}, "not in view"),
    ({"expect": [{"action": "take", "objects": ["mug"]}]}, "unknown action"),
    ({"expect": [{"action": "confirm", "objects": []}]}, "names no object"),
])
def test_a_bad_case_is_named_by_file_and_line(tmp_path, bad, says):
    (tmp_path / "x.jsonl").write_text(json.dumps(_case(1)) + "\n" + json.dumps(_case(2, **bad)) + "\n")
    with pytest.raises(DataError, match=f"x.jsonl:2: .*{says}"):
        handwritten.load("train", folder=tmp_path)


def test_a_duplicate_id_is_an_error(tmp_path):
    (tmp_path / "x.jsonl").write_text(json.dumps(_case(1)) + "\n" + json.dumps(_case(1)) + "\n")
    with pytest.raises(DataError, match="x.jsonl:2: duplicate id"):
        handwritten.load("train", folder=tmp_path)


def test_a_named_file_that_is_missing_is_an_error(tmp_path):
    with pytest.raises(DataError, match="no hand-written case file nope.jsonl"):
        handwritten.load("train", ["nope"], folder=tmp_path)
