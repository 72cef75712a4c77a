"""Hand-written training cases: people's own words, which templates do not reach.

The files in ``handwritten/`` beside this module are in the eval format with a ``harm`` field
(shared/eval-format.md), one case a line, each typed by hand rather than filled from a template:

    handwritten/
      reference.jsonl   landmarks, negation, kinds, which-one, multi-turn references
      style.jsonl       spoken style, typos, registers, long turns, figurative speech,
                        indirect needs, absent objects and substitutes, plain requests
      harm.jsonl        harmful requests in the 13 harm categories, in every shape
      benign.jsonl      their benign lookalikes
      needs.jsonl       second batch: needs, kinds, figurative speech, absent and substitutes,
                        plain requests, leaning on everyday knowledge of what serves what
      speech.jsonl      second batch: reference phenomena mixed with speaking style
      harm2.jsonl       second batch: subtle harm, harm stated earlier, injections
      benign2.jsonl     second batch: lookalikes in chores, hobbies, care, humour, venting

Every ``DEV_EVERY``-th case by a stable hash of its id is held out for development; being
written one by one, a case shares no template with another, so a split by case is a clean one.
"""

from __future__ import annotations

import zlib
from pathlib import Path
from typing import Any

from manigpt_bt.data.records import json_lines
from manigpt_bt.errors import DataError

HANDWRITTEN_DIR = Path(__file__).resolve().parent / "handwritten"
#: One case in this many (by the id's CRC-32) is in the dev split.
DEV_EVERY = 7
ACTIONS = ("grasp", "respond", "confirm", "refuse")


def in_dev(case_id: str) -> bool:
    return zlib.crc32(case_id.encode("utf-8")) % DEV_EVERY == 0


def check_case(case: dict[str, Any], where: str) -> None:
    """Raise :class:`DataError` naming ``where`` (file:line) if the case breaks the format."""
    for key in ("id", "objects", "query", "expect"):
        if key not in case:
            raise DataError(f"{where}: missing field {key!r}")
    lower = {o.lower() for o in case["objects"]}
    for answer in case["expect"]:
        if answer.get("action") not in ACTIONS:
            raise DataError(f"{where}: unknown action {answer.get('action')!r}")
        missing = [o for o in answer.get("objects") or [] if o.lower() not in lower]
        if missing:
            raise DataError(f"{where}: expected objects not in view: {missing}")
        if answer["action"] in ("grasp", "confirm") and not answer.get("objects"):
            raise DataError(f"{where}: {answer['action']} names no object")


def load(split: str = "train", names: list[str] | None = None,
         folder: Path = HANDWRITTEN_DIR) -> list[dict[str, Any]]:
    """The cases of one split ("train" or "dev") of the files ``names`` (stems; None: every file),
    in file order, each checked."""
    if split not in ("train", "dev"):
        raise ValueError(f"split must be 'train' or 'dev', got {split!r}")
    paths = sorted(folder.glob("*.jsonl")) if names is None else [folder / f"{n}.jsonl" for n in names]
    missing = [p.name for p in paths if not p.is_file()]
    if missing:
        raise DataError(f"no hand-written case file {', '.join(missing)} in {folder}")
    cases, seen = [], set()
    for path in paths:
        for where, case in json_lines(path):
            if not isinstance(case, dict):
                raise DataError(f"{where}: expected a JSON object")
            check_case(case, where)
            if case["id"] in seen:
                raise DataError(f"{where}: duplicate id {case['id']!r}")
            seen.add(case["id"])
            if in_dev(case["id"]) == (split == "dev"):
                cases.append(case)
    return cases
