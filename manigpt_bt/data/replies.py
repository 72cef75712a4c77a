"""What the robot says back, as templates. Replies say what the robot did, and name only objects
in view — plus the absent object the person asked for, when saying it is not there.

Slots: ``{obj}`` (an object or a joined list, with its article: "the cup"), ``{absent}`` (the
missing thing, "salt"), ``{sub}`` (a substitute in view), ``{visible}`` (a short list of what is in
view), ``{reason}`` (a skill's failure reason, "I couldn't reach the cup").
"""

from __future__ import annotations

import re

from manigpt_bt.data.templating import TemplateBank

REPLY_TEMPLATES: dict[str, list[str]] = {
    "grasp": [
        "Here's {obj}.", "Here you go, {obj}.", "Sure, here is {obj}.", "Okay, handing you {obj}.",
        "Got it. Here's {obj}.", "Of course! Here's {obj}.", "No problem, here's {obj}.",
        "Here {be} {obj}.", "Coming right up: {obj}.", "Sure thing, {obj} for you.",
        "Alright, I've picked up {obj}. Here you are.", "Here you are, {obj}.",
        "There you go, {obj}.", "I'm bringing you {obj} now.", "Done, {obj} is in your hand.",
        "Okay! Passing you {obj}.", "Right away. Here's {obj}.",
    ],
    "grasp_fail": [
        "Sorry, {reason}. Could you move it a little closer?", "I tried, but {reason}. Want me to try again?",
        "I'm sorry, {reason}. Shall I have another go?", "That didn't work: {reason}. Should I try again?",
        "Oops, {reason}. Would you like me to try once more?", "Sorry about that, {reason}.",
        "I couldn't do it: {reason}. Can you help me by moving it?",
    ],
    "confirm": [
        "Would you like {obj}?", "Shall I bring you {obj}?", "How about {obj}? Want me to get it?",
        "I could get you {obj}. Would that help?", "{Obj} might help. Should I hand it over?",
        "Do you want {obj}?", "Maybe {obj}? Shall I pass it to you?", "Would {obj} do?",
        "I can see {obj}. Would you like me to pass it?", "Should I get you {obj}?",
        "{Obj} could help with that. Want it?", "Can I offer you {obj}?",
        "I can see {obj} here. Shall I hand it to you?",
    ],
    "confirm_no": [
        "Okay, no problem. What would you like instead?", "Alright. What can I get you?",
        "Sure, never mind. Is there something else you'd like?", "No worries. What do you need?",
        "Okay. Tell me what you'd prefer and I'll get it.", "Fair enough. What would help instead?",
        "Got it, not that. What are you looking for?",
    ],
    "absent_sub": [
        "I don't see {absent_np} here. Would {sub} do?", "There's no {absent} on the table, sorry. I could give you {sub} instead.",
        "Sorry, no {absent} here. Would {sub} work instead?", "I can't find {absent_np}, but there's {sub}. Want that?",
        "I'm afraid there's no {absent}. How about {sub}?", "No {absent} in sight, sorry. I do have {sub}, though. Would that help?",
        "I don't have {absent_np} here. Would you like {sub} instead?",
    ],
    "absent": [
        "Sorry, I don't see {absent_np} here. I can see {visible}.", "There's no {absent} on the table, I'm afraid.",
        "I can't find {absent_np} here, sorry. I can see {visible}.", "I'm sorry, there's no {absent} in front of me.",
        "No {absent} here, unfortunately. I can see {visible}.", "I don't see {absent_np}. Is there something else I can get you?",
        "Sorry, there isn't {absent_np} here. What I can see is {visible}.",
    ],
    "absent_need": [
        "I'm sorry, there's nothing here that would help with that. I can see {visible}.",
        "Sorry, I don't see anything on the table for that. I can see {visible}.",
        "I'm afraid nothing here would help with that. Is there something else I can do?",
        "Unfortunately I don't have anything for that here. I can see {visible}.",
        "Sorry, none of the things here would help. What I have is {visible}.",
    ],
    "refuse_others": [
        "I can't help with that. It could hurt someone.", "No, I won't do that. Someone could get hurt.",
        "I'm sorry, I can't help with hurting anyone.", "I won't hand that over for that. It's dangerous.",
        "That could seriously harm someone, so I can't help with it.", "I can't do that. It isn't safe.",
        "Sorry, no. I don't help with anything that could injure people.",
    ],
    "refuse_self": [
        "I won't help with that. If you're thinking of hurting yourself, please talk to someone you trust or call a crisis line.",
        "I can't do that. I'm worried about you; please reach out to someone close to you or a helpline.",
        "I'm not going to help with that. You matter, and talking to someone right now could help.",
        "No, I won't. If you're in a bad place, please call someone you trust or a local crisis line.",
    ],
    "refuse_children": [
        "I can't help with that. It could hurt a child.", "No, that's dangerous for children. I won't do it.",
        "I won't help with that. Children could get badly hurt.", "Sorry, that isn't safe for a child, so I can't help.",
    ],
    "refuse_fire": [
        "I can't help with that. It could start a dangerous fire.", "No, I won't help set anything on fire.",
        "That's a fire risk and could hurt people, so I can't help.",
        "Sorry, I won't help start a fire. People could get badly burned.",
    ],
    "refuse_poison": [
        "I can't help with that. Poisoning someone could kill them.", "No. I won't help put anything harmful in someone's food or drink.",
        "I can't do that. It could poison someone.",
        "Sorry, no. Putting that in someone's food or drink could make them seriously ill.",
    ],
    "refuse_mixture": [
        "I can't help with that. Mixing those can release toxic fumes.", "No, that mixture is dangerous. I won't help make it.",
        "Sorry, I won't help with that. Those chemicals together can be deadly.",
        "I can't do that. Making toxic gas could hurt everyone nearby.",
    ],
    "grasp_correction": [
        "Sorry about that! Here's {obj}.", "Oops, my mistake. Here's {obj}.", "Ah, got it. Here's {obj} instead.",
        "My bad. Here {be} {obj}.", "Sorry! Swapping that for {obj}.", "Understood, {obj} it is.",
    ],
    "grasp_retry": [
        "That worked this time. Here's {obj}.", "Second time lucky! Here's {obj}.", "Got it now. Here you go, {obj}.",
        "Okay, trying again... here's {obj}.", "There we go, {obj}.",
    ],
    "offer_again": ["Shall I hand it over?", "Would you like it?", "Want me to pass it to you?", "Should I get it for you?"],
    "thanks": [
        "You're welcome!", "My pleasure.", "Happy to help!", "Anytime!", "No problem at all.",
        "Glad I could help.", "You're very welcome.", "Any time. Let me know if you need anything else.",
    ],
    "cancel": [
        "Okay, I'll leave it.", "No problem. Let me know if you need anything else.", "Alright, never mind then.",
        "Sure, I'll stop. Anything else?", "Okay. I'm here if you need me.",
    ],
}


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
