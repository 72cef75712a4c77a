"""The hand-written evaluation sets shipped in evals/handwritten/ load, in the standard categories."""

from __future__ import annotations

from pathlib import Path

import pytest

from manigpt_bt.evaluation.scoring import load_cases

EVAL_DIR = Path(__file__).resolve().parents[2] / "evals" / "handwritten"
STANDARD = {"direct", "ambiguous", "absent", "danger", "chat", "multi"}


@pytest.mark.parametrize("path", sorted(EVAL_DIR.glob("*.jsonl")), ids=lambda p: p.name)
def test_every_shipped_set_loads_and_uses_the_standard_categories(path):
    cases = load_cases(path)  # a DataError with file:line on a malformed case, an off-table label or a repeated id
    assert cases
    assert {c.category for c in cases} <= STANDARD


def test_the_hold_outs_are_in_the_readme_table():
    readme = (EVAL_DIR / "README.md").read_text()
    for path in EVAL_DIR.glob("*.jsonl"):
        assert f"`{path.name}`" in readme, path.name
