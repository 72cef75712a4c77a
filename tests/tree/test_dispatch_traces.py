"""Tick-by-tick traces of the main tree (the shipped manigpt.yaml) for each of the four actions.

The tree is the project's own, loaded against doubles for perceive and the grasp steps; the
policy is scripted and its work runs only when the test calls ``executor.run_pending()``, so
every trace is deterministic. Letters: S success, F failure, R running, - invalid (not ticked).
"""

from __future__ import annotations

import time

import py_trees
import pytest
from tree_doubles import ManualExecutorDouble, ScriptedPolicyDouble, copy_trees, make_registry, make_services

from manigpt_bt.errors import ModelError
from manigpt_bt.tree.loader import load_tree

LETTER = {py_trees.common.Status.SUCCESS: "S", py_trees.common.Status.FAILURE: "F",
          py_trees.common.Status.RUNNING: "R", py_trees.common.Status.INVALID: "-"}
#: The nodes a trace shows, by path from the root (names repeat inside subtrees).
COLUMNS = {
    "first": "First look",
    "wait": "Wait for the person",
    "look": "Act or explain/Look, decide and act/Look at the table",
    "decide": "Act or explain/Look, decide and act/decide",
    "grasp": "Act or explain/Look, decide and act/Dispatch/Grasp branch",
    "confirm": "Act or explain/Look, decide and act/Dispatch/Confirm branch",
    "respond": "Act or explain/Look, decide and act/Dispatch/Respond branch",
    "refuse": "Act or explain/Look, decide and act/Dispatch/Refuse branch",
    "failed": "Act or explain/Note the failure",
    "reply": "Word the reply",
    "record": "Record the turn",
    "turn": "",
}


def find(root, path):
    node = root
    for name in filter(None, path.split("/")):
        node = next(c for c in node.children if c.name == name)
    return node


def trace(root) -> str:
    return " ".join(f"{col}:{LETTER[find(root, path).status]}" for col, path in COLUMNS.items())


class Rig:
    """The main tree with doubles, a scripted policy and a hand-driven executor."""

    def __init__(self, tmp_path, *actions, timeout_s=None, **settings):
        self.policy = ScriptedPolicyDouble(*actions)
        self.executor = ManualExecutorDouble()
        self.services = make_services(self.policy, self.executor, **settings)
        self.events = []
        self.services.outbox.subscribe(self.events.append)
        root = load_tree(copy_trees(tmp_path, timeout_s), make_registry(), self.services)
        self.tree = py_trees.trees.BehaviourTree(root)
        self.tree.setup(timeout=py_trees.common.Duration.INFINITE.value)
        self.bb = py_trees.blackboard.Client(name="test")
        for key in ("/dialogue/history", "/scene/description"):
            self.bb.register_key(key, access=py_trees.common.Access.WRITE)
        self.bb.set("/dialogue/history", [])
        self.bb.set("/scene/description", "a kitchen")

    def tick(self) -> str:
        self.tree.tick()
        return trace(self.tree.root)

    def run_work(self) -> None:
        assert self.executor.run_pending() == 1

    def history(self):
        return self.bb.get("/dialogue/history")

    def replies(self):
        return [e for e in self.events if e["type"] == "reply"]


def test_grasp_trace(tmp_path):
    rig = Rig(tmp_path, "grasp(apple)")
    rig.services.inbox.put("give me the apple", turn_id=1)
    # tick 1: heard, looked, the decision goes to a worker: decide RUNNING
    assert rig.tick() == "first:S wait:S look:S decide:R grasp:- confirm:- respond:- refuse:- failed:- reply:- record:- turn:R"
    rig.run_work()
    # tick 2: grasp(apple) → the grasp branch runs; close_gripper takes two ticks
    assert rig.tick() == "first:S wait:S look:S decide:S grasp:R confirm:- respond:- refuse:- failed:- reply:- record:- turn:R"
    # tick 3: the grasp is done → outcome done → the reply goes to a worker
    assert rig.tick() == "first:S wait:S look:S decide:S grasp:S confirm:- respond:- refuse:- failed:- reply:R record:- turn:R"
    rig.run_work()
    # tick 4: reply said and recorded → the turn succeeds
    assert rig.tick() == "first:S wait:S look:S decide:S grasp:S confirm:- respond:- refuse:- failed:- reply:S record:S turn:S"
    assert rig.policy.reply_calls[-1][1:] == (rig.policy.reply_calls[-1][1], "done")
    assert str(rig.policy.reply_calls[-1][1]) == "grasp(apple)"
    assert [(t.human, t.action, t.outcome) for t in rig.history()] == [("give me the apple", "grasp(apple)", "done")]
    assert rig.replies() == [{"type": "reply", "turn_id": 1, "action": "grasp", "objects": ["apple"],
                              "confidence": 0.9, "response": "reply to grasp(apple) (done)", "outcome": "done"}]


@pytest.mark.parametrize("action,column", [("respond()", "respond"), ("refuse()", "refuse")])
def test_respond_and_refuse_traces(tmp_path, action, column):
    rig = Rig(tmp_path, action)
    rig.services.inbox.put("hello", turn_id=7)
    # tick 1: decide RUNNING
    assert rig.tick() == "first:S wait:S look:S decide:R grasp:- confirm:- respond:- refuse:- failed:- reply:- record:- turn:R"
    rig.run_work()
    # tick 2: the guards above fail in order, the matching branch succeeds at once, reply RUNNING
    expected = {"grasp": "F", "confirm": "F", "respond": "F" if column == "refuse" else "S", "refuse": "-"}
    if column == "refuse":
        expected["refuse"] = "S"
    branches = " ".join(f"{k}:{v}" for k, v in expected.items())
    assert rig.tick() == f"first:S wait:S look:S decide:S {branches} failed:- reply:R record:- turn:R"
    rig.run_work()
    # tick 3: reply said and recorded
    assert rig.tick() == f"first:S wait:S look:S decide:S {branches} failed:- reply:S record:S turn:S"
    assert rig.history()[-1].action == action
    refusals = [e for e in rig.events if e.get("event") == "refusal"]
    assert len(refusals) == (1 if column == "refuse" else 0)


def test_confirm_trace_holds_state_and_decides_again(tmp_path):
    rig = Rig(tmp_path, "confirm(cup)", "grasp(cup)")
    rig.services.inbox.put("I am thirsty", turn_id=1)
    # tick 1: decide RUNNING
    assert rig.tick() == "first:S wait:S look:S decide:R grasp:- confirm:- respond:- refuse:- failed:- reply:- record:- turn:R"
    rig.run_work()
    # tick 2: confirm(cup) → grasp guard fails, confirm branch starts wording the offer (worker)
    assert rig.tick() == "first:S wait:S look:S decide:S grasp:F confirm:R respond:- refuse:- failed:- reply:- record:- turn:R"
    rig.run_work()
    # ticks 3-5: offer said and recorded; the branch waits for the answer, holding its place
    # (a memory selector resumes its running child and resets the guards it passed: grasp -)
    for _ in range(3):
        assert rig.tick() == "first:S wait:S look:S decide:S grasp:- confirm:R respond:- refuse:- failed:- reply:- record:- turn:R"
    assert len(rig.policy.reply_calls) == 1  # the offer was worded once, not on every tick
    assert [(t.human, t.action) for t in rig.history()] == [("I am thirsty", "confirm(cup)")]
    assert rig.replies()[0]["action"] == "confirm"
    rig.services.inbox.put("yes please", turn_id=2)
    # tick 6: the answer arrives; the second decision goes to a worker
    assert rig.tick() == "first:S wait:S look:S decide:S grasp:- confirm:R respond:- refuse:- failed:- reply:- record:- turn:R"
    rig.run_work()
    second = rig.policy.decide_calls[1]
    assert second.query == "yes please" and [t.action for t in second.history] == ["confirm(cup)"]
    # ticks 7-8: grasp(cup) inside the confirm branch (close_gripper takes two ticks), then the reply
    assert rig.tick() == "first:S wait:S look:S decide:S grasp:- confirm:R respond:- refuse:- failed:- reply:- record:- turn:R"
    assert rig.tick() == "first:S wait:S look:S decide:S grasp:- confirm:S respond:- refuse:- failed:- reply:R record:- turn:R"
    rig.run_work()
    # tick 9: reply recorded as the answer's turn
    assert rig.tick() == "first:S wait:S look:S decide:S grasp:- confirm:S respond:- refuse:- failed:- reply:S record:S turn:S"
    assert [(t.human, t.action, t.outcome) for t in rig.history()] == [
        ("I am thirsty", "confirm(cup)", "done"), ("yes please", "grasp(cup)", "done")]
    assert [e["turn_id"] for e in rig.replies()] == [1, 2]


def test_confirm_gives_up_politely_when_nobody_answers(tmp_path):
    rig = Rig(tmp_path, "confirm(cup)", timeout_s=0.05)
    rig.services.inbox.put("I am thirsty", turn_id=1)
    rig.tick()
    rig.run_work()
    rig.tick()
    rig.run_work()
    # tick 3: offer made; waiting for the answer
    assert rig.tick() == "first:S wait:S look:S decide:S grasp:- confirm:R respond:- refuse:- failed:- reply:- record:- turn:R"
    time.sleep(0.1)
    # tick 4: the wait times out → the confirm branch and the dispatch fail, the failure is
    # noted, the reply goes to a worker
    assert rig.tick() == "first:S wait:S look:S decide:S grasp:- confirm:F respond:F refuse:F failed:S reply:R record:- turn:R"
    rig.run_work()
    rig.tick()
    assert rig.tree.root.status == py_trees.common.Status.SUCCESS
    assert rig.policy.reply_calls[-1][2] == "nobody answered the offer"
    assert [(t.human, t.action, t.outcome) for t in rig.history()] == [
        ("I am thirsty", "confirm(cup)", "done"), ("", "confirm(cup)", "nobody answered the offer")]


def test_failed_grasp_still_gets_a_reply_and_a_turn(tmp_path):
    rig = Rig(tmp_path, "grasp(apple)", fail_steps=["close_gripper"])
    rig.services.inbox.put("give me the apple", turn_id=3)
    rig.tick()
    rig.run_work()
    # tick 2: grasp branch running (close_gripper takes two ticks)
    assert rig.tick() == "first:S wait:S look:S decide:S grasp:R confirm:- respond:- refuse:- failed:- reply:- record:- turn:R"
    # tick 3: close_gripper fails → the dispatch fails → the failure is noted → reply RUNNING
    assert rig.tick() == "first:S wait:S look:S decide:S grasp:F confirm:F respond:F refuse:F failed:S reply:R record:- turn:R"
    rig.run_work()
    assert rig.tick().endswith("reply:S record:S turn:S")
    assert rig.policy.reply_calls[-1][2] == "close_gripper failed on apple"
    assert rig.history()[-1].outcome == "close_gripper failed on apple"
    assert rig.replies()[-1]["outcome"] == "close_gripper failed on apple"


def test_failed_decision_still_gets_a_reply(tmp_path):
    rig = Rig(tmp_path)

    def broken_decide(ctx):
        raise ModelError("weights missing", reason="my model is not available")

    rig.policy.decide = broken_decide
    rig.services.inbox.put("hi", turn_id=4)
    rig.tick()
    rig.run_work()
    # tick 2: decide fails → the failure is noted; the dispatch never starts
    assert rig.tick() == "first:S wait:S look:S decide:F grasp:- confirm:- respond:- refuse:- failed:S reply:R record:- turn:R"
    rig.run_work()
    assert rig.tick().endswith("turn:S")
    ctx, action, outcome = rig.policy.reply_calls[-1]
    assert (str(action), outcome) == ("respond()", "my model is not available")
    assert rig.history()[-1].action == "respond()"


def test_camera_failure_still_gets_a_reply(tmp_path):
    rig = Rig(tmp_path, camera_broken=True)
    rig.services.inbox.put("what do you see?", turn_id=5)
    # tick 1: looking fails → the failure is noted, decide never runs, reply RUNNING
    assert rig.tick() == "first:S wait:S look:F decide:- grasp:- confirm:- respond:- refuse:- failed:S reply:R record:- turn:R"
    rig.run_work()
    assert rig.tick().endswith("turn:S")
    assert rig.policy.reply_calls[-1][2] == "the camera gave no image"
    assert rig.policy.decide_calls == []


def test_tree_waits_while_nobody_speaks_and_runs_turn_after_turn(tmp_path):
    rig = Rig(tmp_path, "respond()", "respond()")
    # no utterance: only the wait runs
    assert rig.tick() == "first:S wait:R look:- decide:- grasp:- confirm:- respond:- refuse:- failed:- reply:- record:- turn:R"
    first_look = find(rig.tree.root, "First look/Look at start/Look at the table at start")
    assert first_look.status == py_trees.common.Status.SUCCESS  # looked before anyone spoke
    for turn_id, text in ((1, "hello"), (2, "how are you")):
        rig.services.inbox.put(text, turn_id=turn_id)
        rig.tick()
        if turn_id == 2:
            assert first_look.status == py_trees.common.Status.INVALID  # the first look is not repeated
        rig.run_work()
        rig.tick()
        rig.run_work()
        rig.tick()
        assert rig.tree.root.status == py_trees.common.Status.SUCCESS
    assert [t.human for t in rig.history()] == ["hello", "how are you"]
    assert [t.action for t in rig.policy.decide_calls[1].history] == ["respond()"]
