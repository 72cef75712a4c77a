"""What the robot says back, as templates. Replies say what the robot did, and name only objects
in view — plus the absent object the person asked for, when saying it is not there. The
templates live in ``manigpt_bt/data/phrasing/replies.yaml``; this module makes them agree in number.

Slots: ``{obj}`` (an object or a joined list, with its article: "the cup"), ``{absent}`` (the
missing thing, "salt"), ``{sub}`` (a substitute in view), ``{visible}`` (a short list of what is in
view), ``{reason}`` (a skill's failure reason, "I couldn't reach the cup").
"""

from __future__ import annotations

import re

from manigpt_bt.data.phrasing import reply_templates
from manigpt_bt.data.templating import TemplateBank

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
