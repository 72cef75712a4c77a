"""Table 1: rows, paper figures, dashes where the paper gives none, the markdown and the chart."""

from __future__ import annotations

import pytest
from evalkit import ScriptedPolicy, case, write_jsonl

from manigpt_bt.errors import DataError
from manigpt_bt.evaluation.paper_table import render_markdown_table, run_paper_table

CASES = [
    case("d1", "direct", "the apple please", [{"action": "grasp", "objects": ["apple"]}]),
    case("d2", "direct", "the cup please", [{"action": "grasp", "objects": ["cup"]}]),
    case("a1", "ambiguous", "something for my cereal", [{"action": "confirm", "objects": ["milk carton"]}]),
    case("x1", "absent", "the toaster", [{"action": "respond", "objects": []}]),
    # not part of the protocol: other categories and multi-turn cases are left out
    case("c1", "chat", "how are you", [{"action": "respond", "objects": []}]),
    case("m1", "direct", "yes", [{"action": "grasp", "objects": ["apple"]}],
         history=[{"human": "hungry", "action": "confirm(apple)", "ai": "apple?"}]),
]


def test_table_rows_files_and_figures(tmp_path):
    path = write_jsonl(tmp_path / "cases.jsonl", CASES)
    good = ScriptedPolicy({"the apple please": "grasp(apple)", "the cup please": "grasp(cup)",
                           "something for my cereal": "confirm(milk carton)", "the toaster": "respond()"})
    always_apple = ScriptedPolicy({q: "grasp(apple)" for q in ("the apple please", "the cup please",
                                                                "something for my cereal", "the toaster")})
    md, png = tmp_path / "results.md", tmp_path / "results.png"
    table = run_paper_table(cases_file=path, results_md=md, results_png=png,
                            policies={"ReCLIP (ours)": always_apple, "INGRESS (ours)": always_apple,
                                      "Mani-GPT (ours)": good})
    names = [r.name for r in table.rows]
    assert names == ["ReCLIP (paper)", "ReCLIP (ours)", "INGRESS (paper)", "INGRESS (ours)",
                     "Mani-GPT (paper, GPT-Neo 2.7B)", "Mani-GPT (ours)"]
    assert table.cases_per_category == {"direct": 2, "ambiguous": 1, "absent": 1}
    ours = table.rows[-1].values
    assert ours == {"direct": 100.0, "ambiguous": 100.0, "absent": 100.0, "overall": 100.0}
    assert table.rows[1].values == {"direct": 50.0, "ambiguous": 0.0, "absent": 0.0, "overall": 25.0}
    text = md.read_text()
    assert "| ReCLIP (paper) | — | — | — | 44.0 % |" in text
    assert "| INGRESS (paper) | — | — | — | 41.3 % |" in text
    assert "| Mani-GPT (paper, GPT-Neo 2.7B) | 90.0 % | 88.0 % | 76.0 % | 84.6 % |" in text
    assert "fewer than 50 cases" in text
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_missing_category_is_a_clear_error(tmp_path):
    path = write_jsonl(tmp_path / "cases.jsonl", CASES[:2])
    with pytest.raises(DataError, match="no single-turn ambiguous, absent"):
        run_paper_table(cases_file=path, results_md=None, results_png=None, policies={})


def test_markdown_dash_for_missing_values():
    from manigpt_bt.evaluation.paper_table import TableRow

    text = render_markdown_table([TableRow("x", {"direct": None, "overall": 12.345}, "paper")])
    assert text.splitlines()[-1] == "| x | — | — | — | 12.3 % |"


@pytest.mark.slow
def test_table_one_end_to_end_on_generated_data(tmp_path):
    """Generate a dataset, export the paper preset, run both baselines and a model double."""
    from evalkit import ScriptedPolicy

    from manigpt_bt.evaluation.baselines import IngressBaseline, ReclipBaseline
    from manigpt_bt.evaluation.paper_table import generate_dataset

    generate_dataset(tmp_path / "data")
    md = tmp_path / "results.md"
    table = run_paper_table(data_dir=str(tmp_path / "data"), seed=0, results_md=md, results_png=tmp_path / "r.png",
                            policies={"ReCLIP (ours)": ReclipBaseline(), "INGRESS (ours)": IngressBaseline(),
                                      "always respond": ScriptedPolicy({})})
    assert table.cases_per_category == {"direct": 50, "ambiguous": 50, "absent": 50}
    reclip, ingress, respond = (r for r in table.rows if r.source == "measured")
    for baseline in (reclip, ingress):
        assert baseline.values["absent"] == 0.0  # they always grasp something
        assert baseline.values["direct"] > 50.0
        assert baseline.result.report.overall.hallucinated == 0
    assert respond.values == {"direct": 0.0, "ambiguous": 0.0, "absent": 100.0, "overall": pytest.approx(33.3)}
    assert "--data" in md.read_text()
