"""docs/results.md sections: each command rewrites its own and keeps the other."""

from __future__ import annotations

from manigpt_bt.evaluation.results_page import update_section


def test_sections_are_replaced_independently(tmp_path):
    page = tmp_path / "docs" / "results.md"
    update_section(page, "dialogue", "## dialogue v1")
    update_section(page, "table1", "## table v1")
    text = page.read_text()
    assert text.startswith("# Results") and text.index("table v1") < text.index("dialogue v1")
    update_section(page, "table1", "## table v2")
    text = page.read_text()
    assert "table v1" not in text and "table v2" in text and "dialogue v1" in text
    assert text.count("<!-- table1:begin -->") == 1
