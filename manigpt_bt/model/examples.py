"""Training examples from generated dialogues: one per turn, for both model families.

A dialogue line (see the data generator) is ``{"id", "scenario", "instruction", "objects",
"dialogue": [{"human", "action", "ai", "situation", "outcome"?}, …]}``. Turn ``t`` becomes
an example whose context holds turns ``< t`` as history: the action-prediction task reads
the context, the response-prediction task reads it plus the action and its outcome.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from manigpt_bt.actions import Action, parse_action
from manigpt_bt.data.records import Dialogue, read_dialogues
from manigpt_bt.dialogue import DONE, DialogueContext, Turn


@dataclass
class Example:
    """One turn to learn from: ``P(action | ctx)`` and ``P(reply | ctx, action, outcome)``."""

    id: str
    ctx: DialogueContext
    action: Action
    reply: str
    outcome: str = DONE
    situation: str = ""


def scene_description(instruction: str, scenario: str) -> str:
    """The place, from the instruction ("You are in a kitchen. …") or the scenario name."""
    if instruction.startswith("You are in "):
        return instruction[len("You are in "):].split(".", 1)[0].strip()
    return f"a {scenario or 'room'}"


def dialogue_examples(d: Dialogue) -> Iterator[Example]:
    """All turns of one (already checked) dialogue as examples, each with the turns before it."""
    objects = list(d.objects)
    scene = scene_description(d.instruction, d.scenario)
    history: list[Turn] = []
    for t, turn in enumerate(d.dialogue):
        action = parse_action(turn.action, objects)
        ctx = DialogueContext(scene=scene, objects=objects, history=list(history), query=turn.human)
        yield Example(f"{d.id}#{t}", ctx, action, turn.ai, turn.outcome or DONE, turn.situation)
        history.append(Turn(turn.human, str(action), turn.ai, turn.outcome or DONE))


def read_examples(path: str | Path, limit: int | None = None) -> list[Example]:
    """Examples of every turn of every dialogue in a JSONL file (checked by the data package's reader)."""
    out: list[Example] = []
    for d in read_dialogues(path):
        out.extend(dialogue_examples(d))
        if limit is not None and len(out) >= limit:
            return out[:limit]
    return out
