"""``docs/results.md`` is written by more than one command: each owns a marked section.

``eval paper-table`` writes the Table 1 section and ``eval dialogue --results-md`` the
closed-loop section; rewriting one keeps the other. A section is the text between
``<!-- NAME:begin -->`` and ``<!-- NAME:end -->``.
"""

from __future__ import annotations

import re
from pathlib import Path

from manigpt_bt.errors import UsageError

#: Sections in the order they appear on a new page.
SECTIONS: tuple[str, ...] = ("table1", "dialogue")
TITLE = "# Results"


def _markers(name: str) -> tuple[str, str]:
    return f"<!-- {name}:begin -->", f"<!-- {name}:end -->"


def update_section(path: str | Path, name: str, body: str) -> None:
    """Replace section ``name`` of the page at ``path`` with ``body`` (the page is made if missing)."""
    if name not in SECTIONS:
        raise ValueError(f"unknown results section {name!r}")
    path = Path(path)
    begin, end = _markers(name)
    block = f"{begin}\n{body.strip()}\n{end}"
    text = path.read_text(encoding="utf-8") if path.exists() else ""
    pattern = re.compile(re.escape(begin) + r".*?" + re.escape(end), re.DOTALL)
    if pattern.search(text):
        text = pattern.sub(lambda _: block, text)
    else:
        blocks = {n: m.group(0) for n in SECTIONS
                  if (m := re.search(re.escape(_markers(n)[0]) + r".*?" + re.escape(_markers(n)[1]), text, re.DOTALL))}
        blocks[name] = block
        text = TITLE + "\n\n" + "\n\n".join(blocks[n] for n in SECTIONS if n in blocks)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text.rstrip() + "\n", encoding="utf-8")
    except OSError as exc:
        raise UsageError(f"cannot write {path}: {exc.strerror}") from None
