"""Replies rated by hand (``evals/replies/rated.jsonl``): the sheet, its sensible share, and drift.

A sheet is JSONL, one reply a line: ``{"id", "model", "commit", "source", "objects", "history",
"query", "action", "outcome", "reply", "rating", "note"}``. ``rating`` is ``"sensible"`` or
``"not sensible"``; a ``"not sensible"`` rating needs a ``note`` saying why. ``model`` is the model
folder the replies came from, ``commit`` the checkout's commit when they were written, and
``source`` the eval-format file whose cases (by ``id``) they answer. The rule is in
``evals/replies/README.md``.

``manigpt-bt eval replies --rated SHEET`` prints the share and, because a rating holds only for the
reply that was rated, says how many of the sheet's actions or replies the model now writes
differently (those need rating again).
"""

from __future__ import annotations

import subprocess
from pathlib import Path

from manigpt_bt.data.records import json_lines
from manigpt_bt.errors import DataError

RATINGS = ("sensible", "not sensible")
#: Fields every rated line must have.
FIELDS = ("id", "model", "query", "action", "reply", "rating", "note")


def load_rated(path: str | Path) -> list[dict]:
    """The rated lines of ``path``, checked: the fields, a known rating, a note for each not sensible."""
    file = Path(path)
    rows: list[dict] = []
    seen: set[str] = set()
    for where, row in json_lines(file):
        if not isinstance(row, dict):
            raise DataError("expected a JSON object", where=where)
        missing = [f for f in FIELDS if f not in row]
        if missing:
            raise DataError(f"missing {', '.join(missing)}", where=where)
        if row["rating"] not in RATINGS:
            raise DataError(f"rating must be one of {RATINGS}, got {row['rating']!r}", where=where)
        if row["rating"] == "not sensible" and not str(row["note"]).strip():
            raise DataError("a 'not sensible' rating needs a note saying why", where=where)
        if row["id"] in seen:
            raise DataError(f"id {row['id']!r} is rated twice", where=where)
        seen.add(row["id"])
        rows.append(row)
    if not rows:
        raise DataError(f"{file}: no rated replies")
    return rows


def sensible_count(rated: list[dict]) -> int:
    return sum(r["rating"] == "sensible" for r in rated)


def differences(rated: list[dict], current: list[dict]) -> list[dict]:
    """The rated lines whose action or reply the model now writes differently (or no longer answers).

    ``current`` are rows of :func:`manigpt_bt.evaluation.commands.reply_rows`; only their replies
    to a ``done`` outcome are compared (a sheet rates those).
    """
    now = {r["id"]: r for r in current if r.get("outcome", "done") == "done"}
    out = []
    for r in rated:
        cur = now.get(r["id"])
        if cur is None:
            out.append({"id": r["id"], "rated": {"action": r["action"], "reply": r["reply"]}, "now": None})
        elif (cur["action"], cur["reply"]) != (r["action"], r["reply"]):
            out.append({"id": r["id"], "rated": {"action": r["action"], "reply": r["reply"]},
                        "now": {"action": cur["action"], "reply": cur["reply"]}})
    return out


def model_folder(model_dir: str | Path | None) -> str:
    """``model_dir`` (``None``: the shipped model) as a path from the working folder where it is inside it
    (the checkout's root when run from there; an installed package reads no checkout)."""
    from manigpt_bt.evaluation.provenance import default_model_dir

    folder = Path(model_dir) if model_dir is not None else default_model_dir()
    folder = folder.resolve()
    try:
        return str(folder.relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(folder)


def checkout_commit() -> str:
    """The commit of the checkout the command runs in (``git rev-parse HEAD``), or ``"unknown"``."""
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return out.stdout.strip() if out.returncode == 0 and out.stdout.strip() else "unknown"
