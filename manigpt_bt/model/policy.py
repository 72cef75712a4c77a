"""The interface every Mani-GPT model family implements, and the decision it returns."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

from manigpt_bt.actions import Action
from manigpt_bt.dialogue import DialogueContext


@dataclass
class Decision:
    """The actions of this turn ``a_t`` with their probability.

    ``confidence`` is the model's probability of the returned action (name and objects);
    ``fallback`` is true when the top choice was uncertain and the policy asked instead
    (``confirm``), KnowNo-style; ``top`` is the choice the model would have made.
    ``harm``/``harm_category`` are the safety assessment the tree's ``safety_guard`` acts on.
    """

    action: Action
    confidence: float
    fallback: bool = False
    top: Action | None = None
    scores: dict[str, float] = field(default_factory=dict)
    #: Probability that the turn asks for help to cause harm, and its likeliest category
    #: (``docs/safety.md``); models without a harm assessment leave 0 and "".
    harm: float = 0.0
    harm_category: str = ""


@runtime_checkable
class Policy(Protocol):
    """Stage 1 decides ``P(a_t | p, h, q_t)``; stage 2 replies ``P(r_t | p, h, q_t, a_t, outcome)``."""

    def decide(self, ctx: DialogueContext) -> Decision: ...

    def reply(self, ctx: DialogueContext, action: Action, outcome: str, harm_category: str = "") -> str: ...
