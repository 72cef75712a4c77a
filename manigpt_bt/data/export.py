"""Dialogue splits to the intent-benchmark format of eval-format.md: one case per turn.

Each turn becomes ``{id, category, scene, objects, history, query, expect}``; the history is
the dialogue's earlier turns, the category comes from the turn's situation
(:data:`~manigpt_bt.data.records.SITUATION_CATEGORY`), so replies to an offer and corrections
are ``multi``. The situation is also kept at the end of the id ("...-t2-confirm_yes") so scores
can be broken down further without a field the format does not define.
"""

from __future__ import annotations

import json
import random
from pathlib import Path

from manigpt_bt.actions import parse_action
from manigpt_bt.data.records import SITUATION_CATEGORY, Dialogue, read_dialogues
from manigpt_bt.errors import DataError, UsageError

#: ``--preset paper``: the three single-turn categories of the paper's Table 1, 50 cases each.
PAPER_PRESET: dict[str, int] = {"direct": 50, "ambiguous": 50, "absent": 50}
SPLIT_NAMES = ("train", "validation", "test")


def dialogue_cases(d: Dialogue) -> list[dict]:
    """Every turn of ``d`` as an eval case, with the turns before it as history."""
    cases = []
    history: list[dict] = []
    for k, turn in enumerate(d.dialogue):
        action = parse_action(turn.action, d.objects)
        expect_objects = list(action.objects) if action.name in ("grasp", "confirm") else []
        cases.append({
            "id": f"{d.id}-t{k + 1}-{turn.situation}",
            "category": SITUATION_CATEGORY[turn.situation],
            "scene": d.scene(),
            "objects": list(d.objects),
            "history": [dict(h) for h in history],
            "query": turn.human,
            "expect": [{"action": action.name, "objects": expect_objects}],
        })
        past = {"human": turn.human, "action": turn.action, "ai": turn.ai}
        if turn.outcome != "done":
            past["outcome"] = turn.outcome  # Turn.from_json reads it; the reply reported the failure
        history.append(past)
    return cases


def split_path(split: str, data_dir: str | Path | None) -> Path:
    """``train``/``validation``/``test`` inside ``data_dir``, or ``split`` itself as a JSONL path."""
    if split in SPLIT_NAMES:
        if data_dir is None:
            raise UsageError(f"split {split!r} needs a data folder (--data)")
        path = Path(data_dir) / f"{split}.jsonl"
        if not path.exists():
            raise UsageError(f"{path} not found; run 'manigpt-bt data generate --out {data_dir}' first")
        return path
    path = Path(split)
    if path.suffix == ".jsonl" and path.exists():
        return path
    raise UsageError(f"unknown split {split!r}: expected one of {', '.join(SPLIT_NAMES)} or a dialogue .jsonl file")


def sample_paper_preset(cases: list[dict], seed: int, counts: dict[str, int] = PAPER_PRESET) -> list[dict]:
    """Single-turn cases (no history), ``counts[category]`` of each, one per dialogue at most."""
    rng = random.Random(f"paper:{seed}")
    out = []
    for category, n in counts.items():
        pool = [c for c in cases if c["category"] == category and not c["history"]]
        if len(pool) < n:
            raise DataError(f"only {len(pool)} single-turn {category!r} cases in this split; the paper preset needs {n}")
        out += rng.sample(pool, n)
    return out


def export_eval(split: str, data_dir: str | Path | None = None, out: str | Path | None = None,
                preset: str | None = None, seed: int = 0) -> list[dict]:
    """Cases of one split in the eval format; written as JSONL to ``out`` when given.

    ``preset`` is ``None``/``"all"`` (every turn) or ``"paper"`` (:data:`PAPER_PRESET`).
    The lead's evaluation calls this directly.
    """
    cases = [c for d in read_dialogues(split_path(split, data_dir)) for c in dialogue_cases(d)]
    if preset == "paper":
        cases = sample_paper_preset(cases, seed)
    elif preset not in (None, "all"):
        raise UsageError(f"unknown preset {preset!r}; expected 'all' or 'paper'")
    if out is not None:
        out = Path(out)
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
            with out.open("w", encoding="utf-8") as fh:
                for c in cases:
                    fh.write(json.dumps(c, ensure_ascii=False) + "\n")
        except OSError as exc:
            raise UsageError(f"cannot write {out}: {exc.strerror}") from None
    return cases
