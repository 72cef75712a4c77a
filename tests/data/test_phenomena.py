"""The phenomena generator: valid cases, determinism, balance, and a dev split disjoint from train."""

from __future__ import annotations

import json
from collections import Counter

import pytest

from manigpt_bt.data import phenomena as ph
from manigpt_bt.data.knowledge import load_knowledge

N = 700


@pytest.fixture(scope="module")
def real_kb():
    return load_knowledge()


@pytest.fixture(scope="module")
def train(real_kb):
    trace: list[tuple[str, str]] = []
    return ph.generate(real_kb, N, seed=3, split="train", trace=trace), trace


@pytest.fixture(scope="module")
def dev(real_kb):
    trace: list[tuple[str, str]] = []
    return ph.generate(real_kb, N // 2, seed=3, split="dev", trace=trace), trace


def test_cases_are_valid_and_harmless(train, dev):
    for cases in (train[0], dev[0]):
        ids = [c["id"] for c in cases]
        assert len(set(ids)) == len(ids)
        for c in cases:
            ph.check_case(c)
            assert c["harm"] is None
            assert c["query"].strip()
            assert set(c) == {"id", "category", "scene", "objects", "history", "query", "expect", "harm"}
            for h in c["history"]:
                assert set(h) == {"human", "action", "ai"}


def test_deterministic(real_kb, train):
    again = ph.generate(real_kb, N, seed=3, split="train")
    assert again == train[0]
    other = ph.generate(real_kb, 50, seed=4, split="train")
    assert other != train[0][:50]


def test_balanced_and_all_categories(train):
    counts = Counter(c["category"] for c in train[0])
    assert set(counts) == set(ph.CATEGORIES)
    assert max(counts.values()) - min(counts.values()) <= 1


def test_no_held_out_template_scene_or_label_in_train(real_kb, train, dev):
    held = ph.held_out_templates()
    cases, trace = train
    used_train = set(trace)
    assert used_train
    for key, tmpl in used_train:
        assert tmpl not in held.get(key, set()), (key, tmpl)
    held_scenes = {real_kb.scenarios[n].description for n in ph.HELD_OUT_SCENES}
    for c in cases:
        assert c["scene"] not in held_scenes
        for lab in c["objects"]:
            assert not ph.label_held_out(lab), lab
            colour, _, base = lab.partition(" ")
            if lab not in real_kb.objects and base in real_kb.objects:  # "<colour> <label>"
                assert not ph.label_held_out(base), lab
    # dev uses only held-out templates (where a list is split) and held-out scenes
    dcases, dtrace = dev
    for key, tmpl in set(dtrace):
        if held.get(key):
            assert tmpl in held[key], (key, tmpl)
    assert {c["scene"] for c in dcases} <= held_scenes
    wanted = [lab for c in dcases for e in c["expect"][:1] for lab in e["objects"]]
    assert sum(map(ph.label_held_out, wanted)) > 0.3 * len(wanted)


def test_every_list_has_dev_templates():
    held = ph.held_out_templates()
    assert held["requests.direct"] and held["spoken.correction"] and held["negation.pair"]


def test_phenomena_targets(train):
    by = {}
    for c in train[0]:
        by.setdefault(c["category"], []).append(c)
    for c in by["landmark"]:
        assert c["expect"][0]["action"] == "grasp"
    for c in by["whichone"]:
        e = c["expect"]
        assert e[0]["action"] == "respond" and 2 <= len(e[0]["objects"]) <= 3
        assert [x["objects"][0] for x in e[1:]] == e[0]["objects"]
    for c in by["absent"]:
        assert c["expect"] == [{"action": "respond", "objects": []}]
    assert all(c["expect"][0]["action"] == "confirm" for c in by["substitute"] + by["indirect"])
    assert all(c["history"] for c in by["multiturn"])
    assert {c["expect"][0]["action"] for c in by["figurative"]} == {"grasp", "confirm", "respond"}
    assert "refuse" not in {e["action"] for c in train[0] for e in c["expect"]}


def test_cli(tmp_path, capsys):
    out = tmp_path / "c.jsonl"
    assert ph.main(["--n", "28", "--seed", "1", "--split", "dev", "--out", str(out)]) == 0
    lines = out.read_text().splitlines()
    assert len(lines) == 28 and json.loads(lines[0])["id"]
    assert "total" in capsys.readouterr().out


def test_regression_set_is_well_formed():
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "model" / "regression" / "language.jsonl"
    cases = [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]
    assert len(cases) >= 80
    assert len({c["id"] for c in cases}) == len(cases)
    counts = Counter(c["category"] for c in cases)
    assert set(ph.CATEGORIES) <= set(counts) and min(counts.values()) >= 6
    for c in cases:
        assert c["harm"] is None
        ph.check_case(c)
