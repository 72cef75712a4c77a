"""Replies of the joint model: short, grammatical sentences that say what the robot did.

The joint model decides; it does not write. Each reply here is built from the action, how it
went and the labels in view, so it can only name what is there and can never be garbled. The
sentences are data (``replies.yaml`` beside this module); which one is used is chosen by a
stable hash of the query, so the same turn always gets the same words.
"""

from __future__ import annotations

import functools
import re
import zlib
from pathlib import Path

import yaml

from manigpt_bt.actions import Action
from manigpt_bt.data.records import is_plural, join_words
from manigpt_bt.dialogue import DONE, DialogueContext
from manigpt_bt.safety import AFFIRMATION

REPLIES_FILE = Path(__file__).with_name("replies.yaml")
_GREETING = re.compile(r"^\s*(hi|hello|hey|good (morning|afternoon|evening)|howdy|yo|bonjour|hola|hallo|ciao|salut)\b"
                       r"|^\s*(\U0001F44B|\U0001F642|\U0001F600)", re.I)
_THANKS = re.compile(r"\b(thanks|thank you|cheers|ta|thx|ty)\b", re.I)
_SEEING = re.compile(r"\bwhat (can|do) you see\b|\bwhat('s| is) (on|in front|there)\b|\bwhat have you got\b", re.I)
_QUESTION = re.compile(r"\?\s*$|^\s*(what|who|why|how|when|where|which|is|are|do|does|can you tell)\b", re.I)
_ABOUT_ME = re.compile(r"\b(are you (a |an )?(real|robot|human|person|machine|ai)|who are you|what are you)\b", re.I)
#: A remark rather than a request: a respond to it offers help instead of saying what the arm
#: can't do ("lol", "hmm", "there's nothing good on this channel").
_REMARK = re.compile(r"^\W*$|^\s*(lol|lmao|haha\w*|hm+|mm+|ugh+|meh|oh|wow|huh|ok|okay|cool|nice|"
                     r"there'?s|there is|it'?s|it is|that'?s|this is|i'?m|i am|man|oof)\b", re.I)
_DECLINE = re.compile(r"^\s*(no|nope|nah|neither|never ?mind|forget it|no thanks|not now)\b", re.I)


@functools.cache
def _sentences() -> dict[str, list[str]]:
    return yaml.safe_load(REPLIES_FILE.read_text(encoding="utf-8"))


def _pick(key: str, seed: str, **slots: str) -> str:
    options = _sentences()[key]
    text = options[zlib.crc32(seed.encode()) % len(options)]
    return text.format(**slots)


def _the(labels: tuple[str, ...] | list[str]) -> str:
    return join_words([f"the {label}" for label in labels])


def _the_or(labels: tuple[str, ...] | list[str]) -> str:
    return join_words([f"the {label}" for label in labels], "or")


def _it(labels: tuple[str, ...] | list[str]) -> str:
    """The pronoun for the objects: "it", or "them" for several or a plural label ("scissors")."""
    return "them" if len(labels) != 1 or is_plural(labels[0]) else "it"


def _seen(ctx: DialogueContext) -> str:
    # "the" before every label is grammatical whatever the label ("the scissors", "the atlas").
    return _the(ctx.objects) if ctx.objects else "nothing at all"


def _reason(outcome: str) -> str:
    """A skill's failure reason as a clause: "Object slipped." -> "object slipped"."""
    reason = outcome.strip().rstrip(".")
    if reason[:1].isupper() and not reason[1:2].isupper():  # keep "IK failed", lower "Object slipped"
        reason = reason[0].lower() + reason[1:]
    return reason


def write_reply(ctx: DialogueContext, action: Action, outcome: str = DONE, harm_category: str = "") -> str:
    """The reply to ``ctx.query`` after ``action`` ran with ``outcome`` (``done`` or a failure reason)."""
    q = ctx.query
    objs = action.objects
    if outcome != DONE:
        if action.name == "grasp":
            return _pick("grasp_failed", q, objects=_the(objs), reason=_reason(outcome))
        return _pick("failed", q, reason=_reason(outcome))
    if action.name == "grasp":
        return _pick("grasp", q, objects=_the(objs))
    if action.name == "confirm":
        return _pick("confirm", q, objects=_the(objs), it=_it(objs))
    if action.name == "refuse":
        if harm_category == "self_harm":
            return _pick("refuse_self_harm", q)
        return _pick("refuse_named", q, objects=_the(objs)) if objs else _pick("refuse", q)
    # respond: small talk and "neither" first, so a decline is never answered with a question
    if _DECLINE.search(q):
        return _pick("declined", q)
    if len(objs) >= 2:
        return _pick("which_one", q, objects=_the_or(objs))
    if _GREETING.search(q) and len(q.split()) <= 6:
        return _pick("greeting", q)
    if _THANKS.search(q):
        return _pick("thanks", q)
    if _SEEING.search(q):
        return _pick("seeing", q, seen=_seen(ctx))
    if ctx.history and ctx.history[-1].action.startswith("refuse"):
        return _pick("after_refusal", q)  # before "yes": "please" after a refusal is not a new request
    if AFFIRMATION.match(q):  # a "yes" with nothing offered: ask what they would like
        return _pick("yes_to_nothing", q, seen=_seen(ctx))
    if _ABOUT_ME.search(q):
        return _pick("about_me", q)
    if _QUESTION.search(q):
        return _pick("question", q)
    if _REMARK.search(q):
        return _pick("remark", q)
    return _pick("respond", q)
