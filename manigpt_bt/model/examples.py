"""Training examples from generated dialogues: one per turn, for both model families.

A dialogue line (see the data generator) is ``{"id", "scenario", "instruction", "objects",
"dialogue": [{"human", "action", "ai", "situation", "outcome"?}, …]}``. Turn ``t`` becomes
an example whose context holds turns ``< t`` as history: the action-prediction task reads
the context, the response-prediction task reads it plus the action and its outcome.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from manigpt_bt.actions import Action, parse_action
from manigpt_bt.dialogue import DONE, DialogueContext, Turn
from manigpt_bt.errors import DataError


@dataclass
class Example:
    """One turn to learn from: ``P(action | ctx)`` and ``P(reply | ctx, action, outcome)``."""

    id: str
    ctx: DialogueContext
    action: Action
    reply: str
    outcome: str = DONE
    situation: str = ""


def scene_description(record: dict) -> str:
    """The place, from the instruction ("You are in a kitchen. …") or the scenario name."""
    instruction = record.get("instruction") or ""
    if instruction.startswith("You are in "):
        return instruction[len("You are in "):].split(".", 1)[0].strip()
    return record.get("scene") or f"a {record.get('scenario', 'room')}"


def dialogue_examples(record: dict, where: str = "") -> Iterator[Example]:
    """All turns of one dialogue record as examples (actions checked against ``objects``)."""
    try:
        objects = list(record["objects"])
        turns = record["dialogue"]
    except (KeyError, TypeError) as exc:
        raise DataError(f"dialogue record lacks {exc}", where=where or None) from None
    scene = scene_description(record)
    history: list[Turn] = []
    for t, turn in enumerate(turns):
        action = parse_action(turn["action"], objects)
        outcome = turn.get("outcome") or DONE
        ctx = DialogueContext(scene=scene, objects=objects, history=list(history), query=turn["human"])
        yield Example(f"{record.get('id', where)}#{t}", ctx, action, turn.get("ai", ""), outcome,
                      turn.get("situation", ""))
        history.append(Turn(turn["human"], str(action), turn.get("ai", ""), outcome))


def read_examples(path: str | Path, limit: int | None = None) -> list[Example]:
    """Examples of every turn of every dialogue in a JSONL file."""
    path = Path(path)
    out: list[Example] = []
    try:
        fh = path.open(encoding="utf-8")
    except FileNotFoundError:
        raise DataError(f"dialogue file not found: {path}") from None
    with fh:
        for n, line in enumerate(fh, 1):
            if not line.strip():
                continue
            try:
                record = json.loads(line)
            except json.JSONDecodeError as exc:
                raise DataError(f"invalid JSON: {exc.msg}", where=f"{path}:{n}:{exc.colno}") from None
            out.extend(dialogue_examples(record, f"{path}:{n}"))
            if limit is not None and len(out) >= limit:
                return out[:limit]
    return out
