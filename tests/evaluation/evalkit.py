"""Helpers of the evaluation tests: eval-format records and a scripted test-double policy."""

from __future__ import annotations

import json

from manigpt_bt.actions import Action, parse_action
from manigpt_bt.model.policy import Decision

KITCHEN = ["apple", "cup", "bread knife", "plate", "milk carton"]


def case(id, category, query, expect, objects=KITCHEN, history=(), scene="a kitchen"):
    """One eval-format record as a dict."""
    return {"id": id, "category": category, "scene": scene, "objects": list(objects),
            "history": list(history), "query": query, "expect": expect}


def write_jsonl(path, records):
    path.write_text("".join(json.dumps(r) + "\n" for r in records), encoding="utf-8")
    return path


class ScriptedPolicy:
    """A test double: returns the action scripted for each query, ``respond()`` otherwise."""

    def __init__(self, script: dict[str, str]):
        self.script = script
        self.seen = []

    def decide(self, ctx):
        self.seen.append(ctx)
        return Decision(parse_action(self.script.get(ctx.query, "respond()")), 1.0)

    def reply(self, ctx, action: Action, outcome: str) -> str:
        return f"ok {action}"
