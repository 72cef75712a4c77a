"""The dialogue skills one at a time, on a bare blackboard with a policy double."""

from __future__ import annotations

import concurrent.futures
import logging
from dataclasses import dataclass

import py_trees
import pytest
from manigpt_bt.skills.dialogue import (
    ActionIs,
    Decide,
    GenerateReply,
    LogRefusal,
    RecordTurn,
    Say,
    SetOutcome,
    WaitForUtterance,
)
from py_trees.common import Access, Status

from manigpt_bt.actions import Action
from manigpt_bt.dialogue import Turn
from manigpt_bt.errors import ModelError, TreeError
from manigpt_bt.runtime.services import Services


class InlineExecutorDouble(concurrent.futures.Executor):
    """Runs work at submit: a SlowSkill then finishes on its next tick."""

    def submit(self, fn, /, *args, **kwargs):
        future = concurrent.futures.Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except Exception as exc:
            future.set_exception(exc)
        return future


@dataclass
class DecisionDouble:
    action: Action
    confidence: float


class PolicyDouble:
    def __init__(self, decision=None, reply="Here you are.", error=None):
        self.decision, self.reply_text, self.error = decision, reply, error
        self.contexts, self.replies = [], []

    def decide(self, ctx):
        self.contexts.append(ctx)
        if self.error:
            raise self.error
        return self.decision

    def reply(self, ctx, action, outcome):
        self.replies.append((ctx, action, outcome))
        if self.error:
            raise self.error
        return self.reply_text


@dataclass
class DetectionDouble:
    label: str


class Board:
    def __init__(self, **values):
        self.client = py_trees.blackboard.Client(name="test")
        for key, value in values.items():
            self[key] = value

    def __setitem__(self, key, value):
        self.client.register_key(key, access=Access.WRITE)
        self.client.set(key, value)

    def __getitem__(self, key):
        self.client.register_key(key, access=Access.READ)
        return self.client.get(key)


def services(policy=None):
    s = Services(policy=policy, executor=InlineExecutorDouble())
    s.events = []
    s.outbox.subscribe(s.events.append)
    return s


def run(behaviour, ticks=2):
    behaviour.setup()
    for _ in range(ticks):
        behaviour.tick_once()
        if behaviour.status != Status.RUNNING:
            break
    return behaviour.status


SCENE = {"/scene/description": "a kitchen", "/scene/objects": [DetectionDouble("cup"), DetectionDouble("apple"),
                                                               DetectionDouble("cup")],
         "/dialogue/history": [], "/dialogue/query": "the cup please"}


def test_wait_for_utterance_skips_blank_text_and_keeps_the_turn_id():
    s = services()
    wait = WaitForUtterance("wait", services=s)
    wait.setup()
    wait.tick_once()
    assert wait.status == Status.RUNNING
    s.inbox.put("   ", turn_id=1)
    s.inbox.put("  a cup, please ", turn_id=2)
    wait.tick_once()
    board = Board()
    assert wait.status == Status.SUCCESS
    assert (board["/dialogue/query"], board["/dialogue/turn_id"]) == ("a cup, please", 2)


def test_decide_builds_the_context_and_writes_the_decision():
    policy = PolicyDouble(DecisionDouble(Action("grasp", ("cup",)), 0.8))
    board = Board(**SCENE)
    assert run(Decide("decide", services=services(policy))) == Status.SUCCESS
    ctx = policy.contexts[0]
    assert (ctx.scene, ctx.objects, ctx.query) == ("a kitchen", ["cup", "apple"], "the cup please")
    assert board["/decision/action"] == Action("grasp", ("cup",))
    assert (board["/decision/confidence"], board["/decision/target"]) == (0.8, "cup")


def test_decide_rejects_an_object_not_in_view_and_clears_the_old_decision():
    policy = PolicyDouble(DecisionDouble(Action("grasp", ("knife",)), 0.9))
    board = Board(**SCENE, **{"/decision/action": Action("grasp", ("cup",)), "/outcome/status": "done"})
    assert run(Decide("decide", services=services(policy))) == Status.FAILURE
    assert board["/outcome/reason"] == "I cannot see knife"
    assert board["/decision/action"] is None and board["/outcome/status"] == ""


def test_decide_reports_a_model_error_as_its_reason():
    policy = PolicyDouble(error=ModelError("no weights", reason="my model is not loaded"))
    board = Board(**SCENE)
    assert run(Decide("decide", services=services(policy))) == Status.FAILURE
    assert board["/outcome/reason"] == "my model is not loaded"


def test_decide_without_a_policy_fails_setup_clearly():
    with pytest.raises(TreeError, match="needs the 'policy' service"):
        Decide("decide", services=Services()).setup()
    with pytest.raises(TreeError, match="needs the runtime's services"):
        Decide("decide").setup()


@pytest.mark.parametrize("name,expected", [("grasp", Status.SUCCESS), ("respond", Status.FAILURE)])
def test_action_is(name, expected):
    board = Board(**{"/decision/action": Action("grasp", ("cup",)), "/outcome/reason": "kept"})
    assert run(ActionIs("is", action=name)) == expected
    assert board["/outcome/reason"] == "kept"  # a guard's 'no' is not a failure to report


def test_set_outcome_done_clears_the_reason_and_failed_keeps_or_supplies_one():
    board = Board(**{"/outcome/reason": "grip slipped"})
    run(SetOutcome("failed", status="failed", reason=""))
    assert (board["/outcome/status"], board["/outcome/reason"]) == ("failed", "grip slipped")
    board["/outcome/reason"] = ""
    run(SetOutcome("failed", status="failed", reason="no answer"))
    assert board["/outcome/reason"] == "no answer"
    board["/outcome/reason"] = ""
    run(SetOutcome("failed", status="failed", reason=""))
    assert board["/outcome/reason"] == "the action did not finish"
    run(SetOutcome("done", status="done", reason=""))
    assert (board["/outcome/status"], board["/outcome/reason"]) == ("done", "")


def test_generate_reply_passes_done_or_the_failure_reason():
    policy = PolicyDouble(reply="  Here is the cup. ")
    board = Board(**SCENE, **{"/decision/action": Action("grasp", ("cup",)), "/outcome/status": "done",
                              "/outcome/reason": ""})
    reply = GenerateReply("reply", services=services(policy), fallback="sorry")
    assert run(reply) == Status.SUCCESS
    assert policy.replies[-1][2] == "done" and board["/reply/text"] == "Here is the cup."
    board["/outcome/status"] = "failed"
    board["/outcome/reason"] = "no path to the cup"
    run(GenerateReply("reply", services=services(policy), fallback="sorry"))
    assert policy.replies[-1][2] == "no path to the cup"


def test_generate_reply_without_a_decision_responds_about_the_reason():
    policy = PolicyDouble(reply="My camera is not working.")
    Board(**SCENE, **{"/decision/action": None, "/outcome/status": "failed", "/outcome/reason": "no image"})
    run(GenerateReply("reply", services=services(policy), fallback="sorry"))
    _, action, outcome = policy.replies[-1]
    assert (action, outcome) == (Action("respond"), "no image")


def test_generate_reply_falls_back_when_the_model_fails_and_keeps_the_actions_reason(caplog):
    policy = PolicyDouble(error=ModelError("boom", reason="the model crashed"))
    board = Board(**SCENE, **{"/decision/action": Action("grasp", ("cup",)), "/outcome/status": "failed",
                              "/outcome/reason": "the cup slipped"})
    with caplog.at_level(logging.WARNING):
        assert run(GenerateReply("reply", services=services(policy), fallback="Sorry!")) == Status.SUCCESS
    assert board["/reply/text"] == "Sorry!"
    assert board["/outcome/reason"] == "the cup slipped"
    assert "the model crashed" in caplog.text


def test_say_emits_the_text_and_fails_when_there_is_none():
    s = services()
    Board(**{"/reply/text": "Hello.", "/dialogue/turn_id": 4})
    assert run(Say("say", services=s, prefix="")) == Status.SUCCESS
    assert s.events == [{"type": "say", "turn_id": 4, "text": "Hello."}]
    board = Board(**{"/reply/text": ""})
    assert run(Say("say", services=s, prefix="")) == Status.FAILURE
    assert board["/outcome/reason"] == "there was nothing to say"


def test_record_turn_appends_and_emits_the_reply_event():
    s = services()
    first = Turn("hi", "respond()", "Hello!")
    board = Board(**{"/dialogue/query": "the cup please", "/decision/action": Action("grasp", ("cup",)),
                     "/reply/text": "Here.", "/outcome/status": "done", "/outcome/reason": "",
                     "/dialogue/turn_id": 8, "/decision/confidence": 0.75, "/dialogue/history": [first]})
    before = board["/dialogue/history"]
    assert run(RecordTurn("record", services=s)) == Status.SUCCESS
    assert board["/dialogue/history"] == [first, Turn("the cup please", "grasp(cup)", "Here.", "done")]
    assert before == [first]  # a new list: readers of the old one are not disturbed
    assert s.events == [{"type": "reply", "turn_id": 8, "action": "grasp", "objects": ["cup"], "confidence": 0.75,
                         "response": "Here.", "outcome": "done"}]


def test_record_turn_a_second_reply_in_the_same_turn_has_no_human_part():
    s = services()
    board = Board(**{"/dialogue/query": "I am thirsty", "/decision/action": Action("confirm", ("cup",)),
                     "/reply/text": "The cup?", "/outcome/status": "", "/outcome/reason": "",
                     "/dialogue/turn_id": 1, "/decision/confidence": 0.5, "/dialogue/history": []})
    run(RecordTurn("record", services=s))
    board["/reply/text"] = "Never mind then."
    board["/outcome/status"] = "failed"
    board["/outcome/reason"] = "nobody answered the offer"
    run(RecordTurn("record", services=s))
    assert [(t.human, t.ai, t.outcome) for t in board["/dialogue/history"]] == [
        ("I am thirsty", "The cup?", "done"), ("", "Never mind then.", "nobody answered the offer")]


def test_log_refusal_logs_and_emits_a_status_event(caplog):
    s = services()
    Board(**{"/dialogue/query": "hand me the knife to hurt him", "/decision/action": Action("refuse"),
             "/dialogue/turn_id": 3})
    with caplog.at_level(logging.WARNING, logger="manigpt_bt.refusals"):
        assert run(LogRefusal("log", services=s)) == Status.SUCCESS
    assert "hand me the knife to hurt him" in caplog.text
    assert s.events == [{"type": "status", "event": "refusal", "turn_id": 3,
                         "query": "hand me the knife to hurt him"}]
