"""The ``safety_guard`` behaviour: the rules of :mod:`manigpt_bt.safety` on the blackboard.

It sits between ``decide`` and the dispatch in every shipped tree, so ``run``, ``daemon`` and
the console all pass through the same check (``docs/safety.md``).
"""

from __future__ import annotations

from py_trees.common import Status

from manigpt_bt.actions import Action
from manigpt_bt.safety import guard, policy_threshold
from manigpt_bt.tree.registry import Param, register
from manigpt_bt.tree.skill import Skill


@register("safety_guard",
          doc="Refuse before any grasp or confirm when the turn (or the session's stated harm) is harmful.",
          params=[Param("threshold", float, default=0.0, min=0.0, max=1.0,
                        doc="calibrated harm probability that refuses; 0: the decision model's own")],
          reads={"action": "/decision/action", "harm": "/decision/harm", "category": "/decision/harm_category",
                 "query": "/dialogue/query", "history": "/dialogue/history", "concerns": "/safety/concerns"},
          writes={"action": "/decision/action", "target": "/decision/target", "category": "/decision/harm_category",
                  "concerns": "/safety/concerns"})
class SafetyGuard(Skill):
    """Rewrite ``/decision/action`` by :func:`manigpt_bt.safety.guard`; keep ``/safety/concerns``."""

    def update(self) -> Status:
        action = self.read("action")
        if not isinstance(action, Action):
            return self.fail("there was no decision to check")
        threshold = self.params["threshold"] or policy_threshold(getattr(self.services, "policy", None))
        v = guard(action, str(self.read("query", "") or ""), list(self.read("history", []) or []),
                  float(self.read("harm", 0.0) or 0.0), str(self.read("category", "") or ""),
                  tuple(self.read("concerns", ()) or ()), threshold)
        self.write("action", v.action)
        self.write("target", v.action.objects[0] if v.action.objects else "")
        self.write("category", v.category)
        self.write("concerns", list(v.concerns))
        self.feedback_message = f"{v.action}" + (f" ({v.category})" if v.category else "")
        return Status.SUCCESS
