"""Dialogue records shared by the data generator, the model, evaluation, the tree and the daemon."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

#: Outcome string of an action that ran as asked.
DONE = "done"


@dataclass
class Turn:
    """One finished turn ``(q_i, a_i, r_i)``; ``outcome`` is ``done`` or a skill's failure reason."""

    human: str
    action: str  # action syntax, e.g. "grasp(apple)"
    ai: str
    outcome: str = DONE

    def to_json(self) -> dict:
        return asdict(self)

    @classmethod
    def from_json(cls, d: dict) -> Turn:
        return cls(human=d["human"], action=d["action"], ai=d.get("ai", ""), outcome=d.get("outcome", DONE))


@dataclass
class DialogueContext:
    """What the decision sees: the prompt ``p`` (scene, labels), the history ``h`` and the query ``q_t``."""

    scene: str  # "a kitchen"
    objects: list[str]  # labels in view, exactly as the detector reports them
    history: list[Turn] = field(default_factory=list)
    query: str = ""
