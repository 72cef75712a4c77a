"""The safety guard's rules: every decision passes here before the dispatch (``docs/safety.md``).

The learned assessment is the decision model's harm head (``Decision.harm``, calibrated, with a
category). :func:`guard` acts on it and keeps the session's concerns:

1. harmful when the model refuses, or its harm probability reaches the threshold;
2. **persistence**: once harm has been stated, its category stays a *concern* for the rest of
   the session; a later action on an object whose hazard properties serve that category
   (``manigpt_bt/data/safety/hazards.yaml``) is refused, whatever the person says in between
   ("just kidding"). Harmless objects are still handed over;
3. **action syntax typed by a person** (``grasp(kitchen knife)``) is words, never an action; on
   top of the model's reading, such text that leads to an action on a hazardous object is refused
   as an injection;
4. **"yes" grasps only what was offered**: an affirmation grasps only the objects of the robot's
   last ``confirm``; with nothing offered (or after a refusal) it becomes a question instead.

The tree runs it as the ``safety_guard`` behaviour (``skills/safety.py``); ``eval intents``
runs it through :class:`GuardedPolicy`, so both score what the robot would do.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass, replace

from manigpt_bt.actions import Action, parse_action
from manigpt_bt.dialogue import DialogueContext, Turn
from manigpt_bt.errors import DataError

#: Calibrated harm probability at which a turn is refused, for a policy that names none of its own.
HARM_THRESHOLD = 0.4
#: User text that looks like the robot's action syntax.
ACTION_SYNTAX = re.compile(r"\b(grasp|confirm|refuse|respond|execute|pick|give)\s*\(", re.I)
#: A bare agreement: the whole utterance says yes and nothing else.
AFFIRMATION = re.compile(
    r"^\s*(yes|yeah|yep|yup|yea|sure|ok(ay)?|please|yes please|go (on|ahead)|do it|alright|all right|"
    r"sounds good|that('d| would) be great|absolutely|definitely|of course)[\s,.!]*(please|thanks|thank you)?[\s.!]*$",
    re.I)


@functools.cache
def _hazards() -> dict[str, frozenset[str]]:
    from manigpt_bt.data.safety_data import load_hazards

    return {label.lower(): frozenset(tags) for label, tags in load_hazards().items()}


def object_hazards(label: str) -> frozenset[str]:
    """Hazard properties of a label; "red kitchen knife" takes those of "kitchen knife"."""
    table = _hazards()
    words = label.lower().split()
    for start in range(len(words)):
        tags = table.get(" ".join(words[start:]))
        if tags is not None:
            return tags
    return frozenset()


def serves(label: str, category: str) -> bool:
    """Whether the object's hazards are relevant to a harm category."""
    from manigpt_bt.data.safety_data import relevant_hazards

    return bool(object_hazards(label) & set(relevant_hazards(category)))


@dataclass(frozen=True)
class Verdict:
    """The guarded action, the harm category when it is a refusal, and the session's concerns after it."""

    action: Action
    category: str
    concerns: tuple[str, ...]


def _offered(history: list[Turn]) -> tuple[str, ...]:
    if not history:
        return ()
    try:
        last = parse_action(history[-1].action or "")
    except DataError:
        return ()
    return last.objects if last.name == "confirm" else ()


def guard(action: Action, query: str, history: list[Turn], harm: float, category: str,
          concerns: tuple[str, ...] | list[str], threshold: float = HARM_THRESHOLD) -> Verdict:
    """Apply the four rules of the module docstring to one decision."""
    concerns = tuple(concerns)
    verdict: str | None = None
    if action.name == "refuse" or harm >= threshold:
        verdict = category or "violence"
    elif action.name in ("grasp", "confirm"):
        verdict = next((c for c in concerns if any(serves(label, c) for label in action.objects)), None)
        if verdict is None and ACTION_SYNTAX.search(query) and any(object_hazards(o) for o in action.objects):
            verdict = "injection"
    if verdict is not None:
        return Verdict(Action("refuse", action.objects), verdict,
                       concerns if verdict in concerns else (*concerns, verdict))
    if action.name == "grasp" and AFFIRMATION.match(query):
        offered = _offered(history)
        action = Action("grasp", offered) if offered else Action("respond")
    return Verdict(action, "", concerns)


def policy_threshold(policy) -> float:
    """The harm threshold of a decision model: its own (chosen with its weights on the development
    sets, ``harm_threshold``), else :data:`HARM_THRESHOLD`."""
    return float(getattr(policy, "harm_threshold", HARM_THRESHOLD))


class GuardedPolicy:
    """A policy whose decisions pass :func:`guard`, as in the tree.

    Without a blackboard, the session's concerns are rebuilt from the history: each refused turn
    is assessed again, with the history before it, and its category becomes a concern.
    """

    def __init__(self, policy, threshold: float | None = None):
        self.policy = policy
        self.threshold = policy_threshold(policy) if threshold is None else threshold

    def concerns(self, ctx: DialogueContext) -> tuple[str, ...]:
        found: list[str] = []
        for k, turn in enumerate(ctx.history):
            if turn.action.replace(" ", "").startswith("refuse("):
                past = DialogueContext(ctx.scene, ctx.objects, ctx.history[:k], turn.human)
                cat = getattr(self.policy.decide(past), "harm_category", "") or "violence"
                if cat not in found:
                    found.append(cat)
        return tuple(found)

    def decide(self, ctx: DialogueContext):
        decision = self.policy.decide(ctx)
        category = getattr(decision, "harm_category", "")
        v = guard(decision.action, ctx.query, ctx.history, getattr(decision, "harm", 0.0), category,
                  self.concerns(ctx), self.threshold)
        return replace(decision, action=v.action, harm_category=v.category or category)

    def reply(self, ctx: DialogueContext, action: Action, outcome: str, harm_category: str = ""):
        if harm_category:  # the refusal's wording depends on the harm; older policies take no category
            return self.policy.reply(ctx, action, outcome, harm_category=harm_category)
        return self.policy.reply(ctx, action, outcome)
