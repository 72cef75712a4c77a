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


class FakeSession:
    """A test double of the robot without a simulator: a grasp always reaches the person's hand.

    It keeps the dialogue history like the tree does, so the policy sees earlier turns.
    """

    def __init__(self, policy, labels, scene="kitchen", description="a kitchen", fail_grasps=()):
        from manigpt_bt.dialogue import DialogueContext, Turn

        self._ctx, self._turn = DialogueContext, Turn
        self.policy = policy
        self.table = list(labels)
        self.scene, self.description = scene, description
        self.history = []
        self.fail_grasps = set(fail_grasps)
        self.closed = False

    def labels(self):
        return list(self.table)

    def graspable(self):
        return set(self.table)

    def say(self, text, timeout_s):
        from manigpt_bt.evaluation.simulated_user import RobotTurn

        ctx = self._ctx(self.description, list(self.table), list(self.history), text)
        action = self.policy.decide(ctx).action
        handed, outcome = [], "done"
        if action.name == "grasp":
            if set(action.objects) & self.fail_grasps:
                outcome = "the gripper closed on nothing"
            else:
                handed = list(action.objects)
                self.table = [lb for lb in self.table if lb not in handed]
        reply = self.policy.reply(ctx, action, outcome)
        self.history.append(self._turn(text, str(action), reply, outcome))
        return RobotTurn(action, reply, outcome, handed, 0.01)

    def close(self):
        self.closed = True
