"""Dialogue skills: take the person's words, decide with Mani-GPT, reply, keep the history.

A turn in the main tree runs ``wait_for_utterance`` → ``decide`` → dispatch (``action_is``
guards) → ``set_outcome`` → ``generate_reply`` → ``say`` → ``record_turn``. The confirm flow
(``confirm_and_wait.yaml``) reuses the same pieces: it says and records the offer, waits
for the answer, and decides again with the offer in the history, so the model turns "yes" after
``confirm(x)`` into ``grasp(x)``.

Blackboard keys are the ones in ``docs/contracts.md``; every skill reads and writes them by port.
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Callable
from typing import Any

from py_trees.common import Status

from manigpt_bt.actions import ACTION_NAMES, Action
from manigpt_bt.dialogue import DONE, DialogueContext, Turn
from manigpt_bt.errors import ModelError
from manigpt_bt.tree.registry import Param, register
from manigpt_bt.tree.skill import Skill, SlowSkill

#: Outcome status values written to ``/outcome/status``.
OUTCOME_DONE, OUTCOME_FAILED = "done", "failed"
#: Reason used when an action failed without saying why (e.g. a composite ran out of children).
UNSPECIFIED_FAILURE = "the action did not finish"

_refusal_log = logging.getLogger("manigpt_bt.refusals")
_log = logging.getLogger(__name__)

_CONTEXT_READS = {
    "scene": "/scene/description",
    "objects": "/scene/objects",
    "history": "/dialogue/history",
    "query": "/dialogue/query",
}


def _labels(objects: Any) -> list[str]:
    """Labels of the detections in view, each once, in the detector's order."""
    out: list[str] = []
    for obj in objects or []:
        label = getattr(obj, "label", obj)
        if isinstance(label, str) and label not in out:
            out.append(label)
    return out


def _context(skill: Skill) -> DialogueContext:
    scene = skill.read("scene", "") or ""
    return DialogueContext(scene=str(scene), objects=_labels(skill.read("objects", [])),
                           history=list(skill.read("history", []) or []), query=str(skill.read("query", "") or ""))


@register("wait_for_utterance", doc="Wait for the person to say something; RUNNING until an utterance arrives.",
          writes={"query": "/dialogue/query", "turn_id": "/dialogue/turn_id",
                  "action": "/decision/action", "confidence": "/decision/confidence"})
class WaitForUtterance(Skill):
    """Take the next non-blank utterance from ``services.inbox``.

    A new utterance starts a new turn: the last turn's decision is cleared, so a turn whose
    look or decision fails is never recorded with the previous turn's action.
    """

    def setup(self, **kwargs: Any) -> None:
        self.inbox = self.service("inbox")

    def update(self) -> Status:
        while (item := self.inbox.get_nowait()) is not None:
            turn_id, text = item
            if text and text.strip():
                self.write("query", text.strip())
                self.write("turn_id", turn_id)
                self.write("action", None)
                self.write("confidence", 0.0)
                self.feedback_message = f"heard: {text.strip()!r}"
                return Status.SUCCESS
        self.feedback_message = "waiting for the person"
        return Status.RUNNING


@register("decide", doc="Ask Mani-GPT for this turn's action, in a worker (the tree keeps ticking).",
          reads=_CONTEXT_READS,
          writes={"action": "/decision/action", "confidence": "/decision/confidence",
                  "target": "/decision/target", "status": "/outcome/status",
                  "harm": "/decision/harm", "harm_category": "/decision/harm_category"})
class Decide(SlowSkill):
    """``services.policy.decide(DialogueContext)`` → ``/decision/*``.

    A new decision starts a new outcome: the previous decision and outcome are cleared first,
    so a failed decision is never mistaken for the last turn's.
    """

    def setup(self, **kwargs: Any) -> None:
        self.policy = self.service("policy")

    def begin(self) -> Callable[[threading.Event], Any]:
        self.write("action", None)
        self.write("confidence", 0.0)
        self.write("target", "")
        self.write("status", "")
        self.write("reason", "")
        self.write("harm", 0.0)
        self.write("harm_category", "")
        ctx = _context(self)
        self._visible = ctx.objects
        policy = self.policy
        return lambda cancel: policy.decide(ctx)

    def finish(self, result: Any) -> Status:
        action = getattr(result, "action", None)
        if not isinstance(action, Action):
            raise ModelError(f"policy returned {result!r}, not a Decision", reason="I could not decide what to do")
        missing = [o for o in action.objects if o not in self._visible]
        if missing:
            return self.fail(f"I cannot see {', '.join(missing)}")
        confidence = float(getattr(result, "confidence", 0.0))
        self.write("action", action)
        self.write("confidence", min(max(confidence, 0.0), 1.0))
        self.write("target", action.objects[0] if action.objects else "")
        self.write("harm", float(getattr(result, "harm", 0.0) or 0.0))
        self.write("harm_category", str(getattr(result, "harm_category", "") or ""))
        self.feedback_message = f"{action} ({confidence:.2f})"
        return Status.SUCCESS


@register("action_is", doc="Guard: SUCCESS when this turn's decided action has the given name.",
          params=[Param("action", str, choices=ACTION_NAMES, doc="the action name to match")],
          reads={"action": "/decision/action"})
class ActionIs(Skill):
    """A dispatch guard; its FAILURE means 'not this branch', so it writes no reason."""

    def update(self) -> Status:
        action = self.read("action")
        matched = isinstance(action, Action) and action.name == self.params["action"]
        self.feedback_message = f"{action} is {'' if matched else 'not '}{self.params['action']}"
        return Status.SUCCESS if matched else Status.FAILURE


@register("set_outcome", doc="Record how the dispatched action went: done, or failed with a reason.",
          params=[Param("status", str, choices=(OUTCOME_DONE, OUTCOME_FAILED), doc="the outcome to record"),
                  Param("reason", str, default="", doc="reason to give when failed and no skill gave one")],
          writes={"status": "/outcome/status"})
class SetOutcome(Skill):
    """Write ``/outcome/status``; on ``done`` clear the reason, on ``failed`` make sure there is one."""

    def update(self) -> Status:
        status = self.params["status"]
        self.write("status", status)
        if status == OUTCOME_DONE:
            self.write("reason", "")
        elif not self.read("reason", ""):
            self.write("reason", self.params["reason"] or UNSPECIFIED_FAILURE)
        self.feedback_message = status if status == OUTCOME_DONE else f"failed: {self.read('reason')}"
        return Status.SUCCESS


@register("generate_reply", doc="Write the reply with Mani-GPT from the action and how it went, in a worker.",
          params=[Param("fallback", str, default="Sorry, something went wrong on my side.",
                        doc="what to say if the model cannot reply")],
          reads=_CONTEXT_READS | {"action": "/decision/action", "status": "/outcome/status",
                                  "outcome_reason": "/outcome/reason", "harm_category": "/decision/harm_category"},
          writes={"text": "/reply/text"})
class GenerateReply(SlowSkill):
    """``services.policy.reply(ctx, action, outcome)`` → ``/reply/text``.

    ``outcome`` is ``done`` unless the outcome status is ``failed``, then the failure reason.
    With no decision (the decision itself failed) the reply is a ``respond()`` about the reason.
    The dialogue must survive a model failure, so then the ``fallback`` text is used.
    """

    def setup(self, **kwargs: Any) -> None:
        self.policy = self.service("policy")

    def begin(self) -> Callable[[threading.Event], Any]:
        ctx = _context(self)
        action = self.read("action")
        reason = self.read("outcome_reason", "") or ""
        self._action_reason = reason
        failed = self.read("status", "") == OUTCOME_FAILED or not isinstance(action, Action)
        outcome = (reason or UNSPECIFIED_FAILURE) if failed else DONE
        if not isinstance(action, Action):
            action = Action("respond")
        policy = self.policy
        category = str(self.read("harm_category", "") or "") if action.name == "refuse" else ""
        if category:  # the refusal's wording depends on the harm (caring for self-harm)
            return lambda cancel: policy.reply(ctx, action, outcome, harm_category=category)
        return lambda cancel: policy.reply(ctx, action, outcome)

    def finish(self, result: Any) -> Status:
        if not isinstance(result, str) or not result.strip():
            _log.warning("%s: the model gave no reply (%r); using the fallback", self.name, result)
            result = self.params["fallback"]
        self.write("text", result.strip())
        self.feedback_message = result.strip()
        return Status.SUCCESS

    def update(self) -> Status:
        status = super().update()
        if status == Status.FAILURE:
            # The model failed: say the fallback rather than leave the person without an answer.
            _log.warning("%s: reply generation failed (%s); using the fallback", self.name, self.last_error)
            # fail() wrote the model's error as the reason; the turn's outcome is the action's.
            self.write("reason", getattr(self, "_action_reason", ""))
            self.write("text", self.params["fallback"])
            self.feedback_message = f"fallback reply ({self.last_error})"
            return Status.SUCCESS
        return status


@register("say", doc="Speak a text to the person (an outbox 'say' event).",
          params=[Param("prefix", str, default="", doc="text put before the reply")],
          reads={"text": "/reply/text", "turn_id": "/dialogue/turn_id"})
class Say(Skill):
    """Emit ``{"type": "say", "turn_id", "text"}`` through ``services.outbox``."""

    def setup(self, **kwargs: Any) -> None:
        self.outbox = self.service("outbox")

    def update(self) -> Status:
        text = self.read("text", "") or ""
        if not text:
            return self.fail("there was nothing to say")
        text = self.params["prefix"] + text
        self.outbox.emit({"type": "say", "turn_id": self.read("turn_id"), "text": text})
        self.feedback_message = text
        return Status.SUCCESS


@register("record_turn", doc="Append (query, action, reply, outcome) to the history and emit the reply event.",
          reads={"query": "/dialogue/query", "action": "/decision/action", "text": "/reply/text",
                 "status": "/outcome/status", "outcome_reason": "/outcome/reason",
                 "turn_id": "/dialogue/turn_id", "confidence": "/decision/confidence"},
          writes={"history": "/dialogue/history", "recorded_turn_id": "/dialogue/recorded_turn_id"})
class RecordTurn(Skill):
    """Append a :class:`~manigpt_bt.dialogue.Turn` to ``/dialogue/history`` and emit ``reply``.

    A second reply within one turn (the robot gives up after an offer nobody answered) is
    recorded with an empty human part, so the history never repeats an utterance.
    """

    def setup(self, **kwargs: Any) -> None:
        self.outbox = self.service("outbox")

    def update(self) -> Status:
        action = self.read("action")
        if not isinstance(action, Action):
            action = Action("respond")  # the decision failed; the reply said why
        failed = self.read("status", "") == OUTCOME_FAILED
        outcome = (self.read("outcome_reason", "") or UNSPECIFIED_FAILURE) if failed else DONE
        turn_id = self.read("turn_id")
        repeated = turn_id is not None and turn_id == self.read("recorded_turn_id")
        human = "" if repeated else str(self.read("query", "") or "")
        text = str(self.read("text", "") or "")
        turn = Turn(human=human, action=str(action), ai=text, outcome=outcome)
        # A new list, not an in-place append: snapshots on other threads hold the old one.
        self.write("history", [*(self.read("history", []) or []), turn])
        self.write("recorded_turn_id", turn_id)
        self.outbox.emit({"type": "reply", "turn_id": turn_id, "action": action.name,
                          "objects": list(action.objects), "confidence": float(self.read("confidence", 0.0) or 0.0),
                          "response": text, "outcome": outcome})
        self.feedback_message = f"recorded {action}"
        return Status.SUCCESS


@register("log_refusal", doc="Log a refused request (warning on the 'manigpt_bt.refusals' logger, status event).",
          reads={"query": "/dialogue/query", "action": "/decision/action", "turn_id": "/dialogue/turn_id"})
class LogRefusal(Skill):
    """Keep a record of harmful requests for the operator; the reply says why not."""

    def update(self) -> Status:
        query = self.read("query", "")
        turn_id = self.read("turn_id")
        _refusal_log.warning("refused turn %s: %r", turn_id, query)
        outbox = getattr(self.services, "outbox", None)
        if outbox is not None:
            outbox.emit({"type": "status", "event": "refusal", "turn_id": turn_id, "query": query})
        self.feedback_message = "refusal logged"
        return Status.SUCCESS
