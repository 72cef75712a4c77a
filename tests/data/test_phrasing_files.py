"""The phrasing files (``manigpt_bt/data/phrasing/*.yaml``) and their loader."""

from __future__ import annotations

import re
import shutil
import tomllib
from fnmatch import fnmatch
from pathlib import Path

import pytest

from manigpt_bt.data import phrasing
from manigpt_bt.data.phrasing import SETS, bank, entries_by_id, lines, load_phrasing, reply_templates
from manigpt_bt.errors import DataError

ROOT = Path(__file__).resolve().parents[2]
FOLDER = ROOT / "manigpt_bt" / "data" / "phrasing"


def test_every_bank_loads_and_every_group_is_in_one_bank():
    p = load_phrasing()
    assert list(p.banks) == ["human", "smalltalk", "knowledge", "task", "harm", "object_question", "object_task"]
    for name in p.banks:
        b = bank(name)
        ids = [t.id for ts in b.groups.values() for t in ts]
        assert len(ids) == len(set(ids)), name
    assert {g for sets in p.banks.values() for members in sets.values() for g in members} == set(p.groups)
    assert all(set(sets) <= set(SETS) for sets in p.groups.values())


def test_what_the_files_hold():
    human = bank("human")
    assert len(human.get("direct", added=0)) >= 50 and len(human.get("direct")) > 400
    assert {"yes", "no", "thanks", "need_clause", "need_pair"} <= set(human.groups)
    replies = entries_by_id("smalltalk", "replies")
    assert all(isinstance(r, list) and r for r in replies.values())
    assert any(i.startswith("smalltalk.b.") for i in replies)
    answers = entries_by_id("knowledge", "answer")
    assert all(isinstance(a, str) and a for a in answers.values())
    assert {"openers", "closers", "context", "trailers", "grasp_failures", "offer_questions"} <= set(load_phrasing().lists)
    assert all("{the}" in line for line in lines("exclude_after"))
    assert {"grasp", "confirm", "refuse_others", "thanks"} <= set(reply_templates())


def test_each_file_is_named_by_what_it_holds_and_says_so():
    names = sorted(f.name for f in FOLDER.glob("*.yaml"))
    assert names == ["banks.yaml", "chitchat.yaml", "composition.yaml", "follow_ups.yaml", "harmful.yaml",
                     "in_view.yaml", "needs.yaml", "replies.yaml", "requests.yaml"]
    for name in names:
        assert (FOLDER / name).read_text(encoding="utf-8").startswith("# "), name


def test_the_files_ship_as_package_data():
    data = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    patterns = data["tool"]["setuptools"]["package-data"]["manigpt_bt.data"]
    for f in FOLDER.glob("*.yaml"):
        assert any(fnmatch(f"phrasing/{f.name}", pat) for pat in patterns), f.name


def _copy(tmp_path: Path) -> Path:
    folder = tmp_path / "phrasing"
    shutil.copytree(FOLDER, folder)
    return folder


def test_a_bare_yes_is_refused_not_read_as_true(tmp_path):
    folder = _copy(tmp_path)
    f = folder / "follow_ups.yaml"
    f.write_text(f.read_text(encoding="utf-8").replace("  'yes':\n", "  yes:\n", 1), encoding="utf-8")
    with pytest.raises(DataError, match=r"follow_ups.yaml: the name True .*quote it"):
        load_phrasing(folder)


def test_a_group_no_bank_takes_or_one_in_two_files_is_an_error(tmp_path):
    folder = _copy(tmp_path)
    (folder / "stray.yaml").write_text("groups:\n  stray:\n    first: [hello]\n", encoding="utf-8")
    with pytest.raises(DataError, match="no bank takes stray.first"):
        load_phrasing(folder)
    (folder / "stray.yaml").write_text("groups:\n  direct:\n    first: [hello]\n", encoding="utf-8")
    with pytest.raises(DataError, match=r"'direct' of groups is also in phrasing/(requests|stray).yaml"):
        load_phrasing(folder)


def test_a_broken_file_names_its_line(tmp_path):
    folder = _copy(tmp_path)
    (folder / "needs.yaml").write_text("groups:\n  need_state:\n    first: [a, b\n", encoding="utf-8")
    with pytest.raises(DataError, match=re.escape("needs.yaml:4:1")):
        load_phrasing(folder)


def test_the_loader_is_the_only_python_and_holds_no_phrasing():
    source = Path(phrasing.__file__).read_text(encoding="utf-8")
    assert len(source.splitlines()) < 200
    assert not list((ROOT / "manigpt_bt" / "data").glob("phrasing_*.py"))
