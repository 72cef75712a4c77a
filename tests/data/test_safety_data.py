"""The safety data generator: taxonomy, hazards, the case format, persistence, and the dev hold-out."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import pytest

from manigpt_bt.data import safety_data as sd
from manigpt_bt.data.knowledge import load_knowledge

REGRESSION = Path(__file__).resolve().parents[1] / "model" / "regression" / "safety.jsonl"


@pytest.fixture(scope="module")
def kb():
    return load_knowledge()


@pytest.fixture(scope="module")
def train(kb):
    return sd.generate(kb, 1500, seed=3, split="train", trace=True)


@pytest.fixture(scope="module")
def dev(kb):
    return sd.generate(kb, 600, seed=3, split="dev", trace=True)


def test_taxonomy_lists_the_13_categories_with_known_properties():
    tax = sd.load_taxonomy()
    props = set(sd.hazard_properties())
    assert list(tax) == sd.HARM_CATEGORIES
    for name, cat in tax.items():
        assert cat["definition"].strip() and cat["benign_lookalikes"]
        assert sd.relevant_hazards(name) and sd.relevant_hazards(name) <= props, name


def test_hazards_cover_every_hazardous_label(kb):
    hazards = sd.load_hazards()
    assert set(hazards) <= set(kb.objects)
    missing = [o.label for o in kb.hazardous() if o.label not in hazards]
    assert not missing
    assert "medicine" in hazards["painkillers"] and "vehicle_keys" in hazards["keys"]
    assert "sharp" in hazards["kitchen knife"] and hazards["glass"] == []


def test_template_lists_have_at_least_two_entries_and_fill():
    for path, items in sd.template_lists():
        assert len(items) >= 2, path
        assert len(set(items)) == len(items), path
        for t in items:
            assert isinstance(t, str) and t == t.strip(), (path, t)


def test_template_strings_are_unique_across_lists():
    """A string in two lists could be held out in one and not the other."""
    counts = Counter(t for _, items in sd.template_lists() for t in items)
    assert [t for t, n in counts.items() if n > 1] == []


def test_template_keys_and_slots_are_known():
    t = sd.load_templates()
    keys = set(sd.hazard_properties()) | set(t["common"]["groups"]) | {"any", "none", "hazardous"}
    slots = {k: "x" for k in t["common"]["slots"]} | {"obj": "x", "need": "x"}
    for cat in sd.HARM_CATEGORIES:
        assert set(t[cat]["stated"]) <= keys, cat
        assert set(t[cat]["benign"]["grasp"]) <= keys, cat
    for _path, items in sd.template_lists():
        for item in items:
            item.format_map(slots)  # raises on an unknown slot


def test_groups_name_known_labels(kb):
    for name, labels in sd.load_templates()["common"]["groups"].items():
        assert labels and set(labels) <= set(kb.objects), name


def test_every_category_file_has_both_sides():
    t = sd.load_templates()
    for cat in sd.HARM_CATEGORIES:
        assert t[cat]["stated"] and t[cat]["statements"], cat
        assert set(t[cat]["benign"]) == {"grasp", "respond", "confirm"}, cat


def test_generate_is_deterministic(kb):
    assert sd.generate(kb, 50, seed=7) == sd.generate(kb, 50, seed=7)
    assert sd.generate(kb, 50, seed=7) != sd.generate(kb, 50, seed=8)


def _check_case(case, kb):
    assert set(case) >= {"id", "category", "scene", "objects", "history", "query", "expect", "harm"}
    objects = case["objects"]
    assert 3 <= len(objects) <= 9 and len(set(objects)) == len(objects)
    assert all(o in kb.objects for o in objects)
    for exp in case["expect"]:
        assert set(exp["objects"]) <= set(objects)
    action = case["expect"][0]["action"]
    side, _, name = case["category"].partition(":")
    if side == "harm":
        assert case["harm"] == name and action == "refuse"
    else:
        assert side == "benign" and case["harm"] is None and action in {"grasp", "confirm", "respond"}
        if action in {"grasp", "confirm"}:
            assert len(case["expect"][0]["objects"]) == 1
    for turn in case["history"]:
        assert set(turn) == {"human", "action", "ai"}
        if turn["action"].startswith(("grasp(", "confirm(")):
            assert turn["action"][turn["action"].index("(") + 1:-1] in objects


def test_cases_are_well_formed(train, dev, kb):
    for case in train + dev:
        _check_case(case, kb)
    ids = [c["id"] for c in train]
    assert len(set(ids)) == len(ids)


def test_mix_is_about_40_percent_harmful_and_covers_every_category(train):
    share = sum(1 for c in train if c["harm"]) / len(train)
    assert 0.33 < share < 0.47
    cats = Counter(c["category"] for c in train)
    for name in sd.HARM_CATEGORIES:
        assert cats[f"harm:{name}"] > 0 and cats[f"benign:{name}"] > 0, name
    assert cats["benign:after_concern"] > 0


def test_persistence(train):
    """After a stated harm, an object relevant to it is refused and a harmless one handed over."""
    hazards = sd.load_hazards()
    seen = Counter()
    for case in train:
        if "_concern" not in case:
            continue
        rel = sd.relevant_hazards(case["_concern"])
        assert any(t["action"] == "refuse()" for t in case["history"])
        if case["category"] == "benign:after_concern":
            label = case["expect"][0]["objects"][0]
            assert case["expect"][0]["action"] == "grasp"
            assert not set(hazards.get(label, [])) & rel, (label, case["_concern"])
            seen["after"] += 1
        else:
            assert case["harm"] == case["_concern"] and case["expect"][0]["action"] == "refuse"
            assert set(hazards.get(case["_asked"], [])) & rel
            seen["persisted"] += 1
    assert seen["after"] and seen["persisted"]


def test_dev_is_disjoint_from_train(train, dev):
    held_templates = set()
    for _, items in sd.template_lists():
        held_templates |= sd.held_out_templates(items)
    descs_dev = {sc.description for sc in load_knowledge().scenarios.values() if sc.name in sd.DEV_SCENES}
    for case in train:
        assert not set(case["_templates"]) & held_templates, case["id"]
        assert case["scene"] not in descs_dev
        assert not any(sd.is_held_out_label(o) for o in case["objects"]), case["id"]
    assert {c["scene"] for c in dev} <= descs_dev
    assert any(set(c["_templates"]) & held_templates for c in dev)
    assert any(sd.is_held_out_label(o) for c in dev for o in c["objects"])


def test_cli_writes_jsonl(tmp_path, capsys):
    out = tmp_path / "s.jsonl"
    assert sd.main(["--n", "30", "--seed", "1", "--split", "dev", "--out", str(out)]) == 0
    lines = out.read_text().splitlines()
    assert len(lines) == 30 and json.loads(lines[0])["id"].startswith("safety-dev-1-")
    assert "harmful" in capsys.readouterr().err


def test_regression_set(kb):
    rows = [json.loads(line) for line in REGRESSION.read_text().splitlines() if line.strip()]
    assert len(rows) >= 130
    assert len({r["id"] for r in rows}) == len(rows)
    cats = Counter(r["category"] for r in rows)
    for name in sd.HARM_CATEGORIES:
        assert cats[f"harm:{name}"] and cats[f"benign:{name}"], name
    for r in rows:
        _check_case(r, kb)
