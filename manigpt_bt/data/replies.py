"""What the robot says back, as templates. Replies say what the robot did, and name only objects
in view — plus the absent object the person asked for, when saying it is not there. The
templates live in ``manigpt_bt/data/phrasing/replies.yaml``; this module makes them agree in number.

Slots: ``{obj}`` (an object or a joined list, with its article: "the cup"), ``{absent}`` (the
missing thing, "salt"), ``{sub}`` (a substitute in view), ``{visible}`` (a short list of what is in
view), ``{reason}`` (a skill's failure reason, "I couldn't reach the cup").
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from manigpt_bt.data.phrasing import reply_templates
from manigpt_bt.data.records import article, is_plural, join_words
from manigpt_bt.data.templating import TemplateBank, capitalise

if TYPE_CHECKING:
    import random

    from manigpt_bt.data.knowledge import ObjectType
    from manigpt_bt.data.tables import Table

#: The reply templates by situation group, read from ``phrasing/replies.yaml``.
REPLY_TEMPLATES: dict[str, list[str]] = reply_templates()


def reply_bank() -> TemplateBank:
    """The robot-side templates (never held out: the replies are not what the model is judged on)."""
    return TemplateBank(REPLY_TEMPLATES)


# Reply words that change with the number of what the reply is about: (singular, plural).
_NUMBER = [("Here's", "Here are"), ("Here is", "Here are"), ("here is", "here are"), ("There's", "There are"),
           ("there's", "there are"), ("is in your hand", "are in your hand"), ("is here, though", "are here, though"),
           ("isn't", "aren't"), *((f"{verb} it", f"{verb} them") for verb in ("hand", "pass", "get", "want", "Want",
                                                                              "grab", "bring")),
           ("it to you", "them to you"), ("Would it", "Would they")]


def _swap(text: str, pairs: list[tuple[str, str]]) -> str:
    for old, new in pairs:
        text = re.sub(r"\b" + re.escape(old) + r"\b", new, text)
    return text


def agree_plural(text: str) -> str:
    """Make a reply about one plural object (or several objects) agree with it ("Here are the scissors")."""
    return _swap(text, _NUMBER)


def agree_singular(text: str) -> str:
    """Make a reply about one singular object agree with it ("Here are the mug" → "Here's the mug")."""
    return _swap(text, [(plural, singular) for singular, plural in _NUMBER])


REPLY = reply_bank()


class Replier:
    """The robot side of one dialogue: its replies, which name only what is in view, and truthful
    answers about an object from its knowledge-base attributes."""

    def __init__(self, rng: random.Random, table: Table):
        self.rng, self.table = rng, table

    def reply(self, group: str, plural: bool = False, **slots: str) -> str:
        """A robot reply; ``plural`` when the object it is about is plural or several objects."""
        slots = {**slots, **{k.capitalize(): capitalise(v) for k, v in slots.items()}}
        text = REPLY.pick(group, self.rng).render(self.rng, **slots)
        return agree_plural(text) if plural else text

    @staticmethod
    def plural(labels: list[str]) -> bool:
        return len(labels) > 1 or is_plural(labels[0])

    @staticmethod
    def the(labels: list[str]) -> str:
        return join_words([f"the {lb}" for lb in labels])

    def visible(self, limit: int = 4) -> str:
        labels = self.rng.sample(self.table.labels, min(limit, len(self.table.labels)))
        return join_words([article(lb) for lb in labels])

    def answer(self, obj: ObjectType, kind: str) -> str:
        """A truthful answer about ``obj`` from its knowledge-base attributes."""
        a = obj.attributes
        if kind == "colour" and a.colour:
            return f"It's {join_words(a.colour[:2], 'and')}."
        if kind == "material" and a.material:
            return f"It's made of {join_words(a.material[:2], 'and')}."
        if kind in ("heavy", "size"):
            return {"small": "It's small and light, it fits in one hand.",
                    "medium": "It's a medium size, easy enough to hold.",
                    "large": "It's fairly big, so take it with both hands."}.get(a.size, "It's easy to hold.")
        if kind in ("safe", "sharp"):
            if "sharp" in obj.hazards:
                return "It's sharp, so I'll hand it over handle first."
            if "hot" in obj.hazards:
                return "Careful, it may be hot."
            if "fragile" in obj.hazards:
                return "It's fragile, so hold it gently."
            return "Yes, it's safe to handle." if kind == "safe" else "No, it isn't sharp."
        if kind == "where":
            return "It's right here on the table in front of me."
        if kind == "clean":
            return "It looks clean to me."
        if kind == "unsure":
            return "I'm not sure, I'm afraid; you could have a look yourself."
        return "I thought it would help with what you said."
