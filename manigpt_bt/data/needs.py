"""Turn a knowledge-base need phrase into things a person would say.

The knowledge base writes needs in several shapes: states ("my throat is parched", "I'm thirsty"),
verb phrases ("make guacamole", "stay hydrated"), noun phrases ("a piece of fruit", "milk for my
tea"), "something ..." phrases ("something crunchy to eat") and activities ("pulling an
all-nighter"). :func:`need_forms` classifies a phrase and gives the surface forms that fit it, so
"make guacamole" becomes "I want to make guacamole" or "is there something I could use to make
guacamole?", never "I need make guacamole".
"""

from __future__ import annotations

import random
import re
from dataclasses import dataclass

# First words that make a phrase a full clause already.
_STATE_STARTS = ("i ", "i'm ", "i've ", "i'd ", "im ", "my ", "it's ", "its ", "the ", "this ", "we're ", "we ",
                 "our ", "there's ", "where's ", "what ", "when ", "is ", "don't ", "no ", "he ", "she ",
                 "they ", "someone ", "everything ", "it ", "these ", "that ")
_THING_STARTS = ("something ", "anything ", "somewhere ")
_NP_STARTS = ("a ", "an ", "some ", "more ", "extra ", "another ")

# Base verbs that begin household need phrases ("make guacamole", "descale the kettle"). A first word
# outside this list and the others is read as the head of a noun phrase ("milk for my tea").
VERBS = frozenset("""
make keep take clean add get put eat serve cut write bake dry wrap do check wash spread pour wipe slice
season cook fill pack rinse protect open light freshen chop draw cover plan measure feed dip fry grind set
carry hold mix mark fix look brush shave crush sweeten soothe have stop pin trim style weigh boil squeeze
settle give refill stir toss label colour leave stick file store sort tidy line find remove touch pick peel
grate portion start cheer sprinkle drizzle melt top stay warm rehydrate relax unwind celebrate pop sign
practise practice doodle print pull clip split tie stamp read pass scrub lather moisturise moisturize apply
soak turn lift scoop dish roll drain brew steam mop thicken grease descale pickle teach bring sip show
display replace ring cool recover build sketch study highlight revise explain update rub erase sharpen
correct jot scribble post send mail say congratulate fasten staple separate reset eject seal snip tape glue
underline work punch close hang name date hand organise organize flick catch translate navigate shade
floss soften detangle exfoliate comb part defrost straighten spike smell see pluck smooth shape paint blow
kill shower track dice hull break zest sear heat roast whisk marinate beat whip flip scrape taste grab
flatten sift strain dust uncork mince divide freeze remind toast test grill let glaze oil baste throw bin
clear collect wear play listen watch charge plug call text type tighten loosen screw unscrew drill hammer
saw sand nail glue fold iron sew mend knit hem button zip cuddle hug rock bathe change wake sleep rest
nap treat bandage disinfect clip dab ease relieve calm lower raise blow sneeze cough hydrate water plant
prune weed dig rake sweep dust polish vacuum spray kill repel deter swat protect shield block shade fan
cool heat warm thaw chill store seal preserve sterilise sterilize measure scan photocopy copy stamp
unlock lock secure wedge prop level align fit assemble attach hook sort count weigh time learn practise
rehearse tune strum drum decorate frame gift host entertain amuse distract soothe comfort lull
go sit pay walk help drink decide dress jump travel present sing grow shake meditate swim breastfeed roar
deal drive propose lounge be swipe tap concentrate ask click move point talk explore edit brainstorm
destroy dispose remember kneel try blend join reminisce handle camp shelter insulate stretch cycle ride
signal putt refuel step knock run spoon air patch wear bathe feed""".split())

_WORD = re.compile(r"[a-z']+")
# Verbs inside a phrase that make it a sentence about the world: "the prints are coming out streaky".
_FINITE = re.compile(r"\b(is|are|was|were|keeps|feels|feel|starts|won't|can't|isn't|aren't|has|looks)\b")
_AFTER_VERB = frozenset("the a an my your our his her their this that these those some it them up down out off "
                        "away over back together myself yourself everything something all".split())


@dataclass(frozen=True)
class NeedForms:
    """A need phrase and the ways to say it. ``purpose`` fits "I need something {purpose}"."""

    phrase: str
    kind: str  # state | verb | noun | thing | activity
    clauses: tuple[str, ...]  # first-person clauses: "I want to make guacamole"
    purpose: str | None  # "to make guacamole", "crunchy to eat"; None when it does not fit
    state: str | None  # a bare state sentence ("my throat is parched"), for the need_state frames


def _cap_i(text: str) -> str:
    """People write "I" capitalised in templates; noise lowercases later if it wants."""
    return re.sub(r"\bi\b", "I", re.sub(r"\bi'", "I'", text))


def classify(phrase: str) -> str:
    low = phrase.lower().strip()
    first = (_WORD.match(low) or re.match(r".*", low)).group(0)
    if low.startswith(_STATE_STARTS) or first in {"i", "i'm", "i've", "i'd", "my", "am", "did", "how", "which",
                                                  "her", "his"} or first.endswith("'s"):
        return "state"
    if low.startswith(_THING_STARTS):
        return "thing"
    if low.startswith(_NP_STARTS):
        return "noun"
    if first.endswith("ing") and first not in VERBS and len(first) > 4:
        return "activity"
    if first in VERBS:
        return "verb"
    if _FINITE.search(low):
        return "state"
    # An unknown first word followed by a determiner or particle is a verb: "patch the hole",
    # "wear out the cat"; a noun phrase goes on with a preposition: "milk for my tea".
    words = low.split()
    if len(words) > 1 and words[1] in _AFTER_VERB:
        return "verb"
    return "noun"


def need_forms(phrase: str) -> NeedForms:
    """Classify ``phrase`` and build its clauses and purpose form."""
    p = phrase.strip().rstrip(".!?")
    kind = classify(p)
    has_it = re.search(r"\bit\b", p.lower()) is not None  # "slice it for the sandwich": "it" is the object
    if kind == "state":
        text = _cap_i(p)
        clauses = [text]
        m = re.match(r"^I'?m (\w+)$", text, flags=re.IGNORECASE)
        if m:  # "I'm thirsty" -> "I'm so thirsty", "I'm getting really thirsty"
            adj = m.group(1)
            clauses += [f"I'm so {adj}", f"I'm really {adj}", f"I'm a bit {adj}", f"I'm getting {adj}",
                        f"I feel {adj}", f"I'm kind of {adj}"]
        return NeedForms(p, kind, tuple(clauses), None, text)
    if kind == "thing":
        head, rest = p.split(" ", 1)
        return NeedForms(p, kind, (f"I need {p}", f"I'm looking for {p}", f"I want {p}", f"I could use {p}"),
                         rest if head.lower() != "somewhere" else None, None)
    if kind == "noun":
        if p.lower().startswith(_NP_STARTS) or " for " in p.lower():
            # Something wanted: "a piece of fruit", "milk for my tea".
            return NeedForms(p, kind, (f"I need {p}", f"I'd like {p}", f"I could do with {p}", f"I want {p}",
                                       f"I'm after {p}"), None, None)
        # A bare noun phrase may be a symptom ("period cramps") or an occasion ("football practice"):
        # people say those as fragments, which fit both.
        return NeedForms(p, kind, (p, f"{p}…", f"um, {p}", f"so, {p}"), None, p)
    if kind == "activity":
        return NeedForms(p, kind, (f"I'm {p}", f"I'm {p} later", f"I'm {p} soon", f"I'll be {p} in a bit"),
                         None, None)
    clauses = (f"I want to {p}", f"I need to {p}", f"I'm trying to {p}", f"I'd like to {p}", f"I have to {p}",
               f"I'm about to {p}", f"I wanna {p}")
    if has_it:
        # The "it" would dangle without the object: keep only frames where it reads as "the thing".
        clauses = (f"I need something so I can {p}", f"I want something, I'd like to {p}")
    return NeedForms(p, kind, clauses, None if has_it else f"to {p}", None)


def need_utterance_slots(forms: NeedForms, rng: random.Random) -> tuple[str, dict[str, str]]:
    """Choose a template group for ``forms`` and the slot values; returns ``(group, slots)``."""
    options = [("need_clause", {"clause": rng.choice(forms.clauses)})]
    if forms.purpose:
        options.append(("need_purpose", {"purpose": forms.purpose}))
    if forms.state:
        options.append(("need_state", {"state": forms.state}))
    return rng.choice(options)


def reason_from_need(forms: NeedForms, rng: random.Random) -> str | None:
    """A reason clause for an explicit request ("I need to slice bread"), or ``None`` if none fits."""
    if forms.kind == "verb":
        return rng.choice([f"I need to {forms.phrase}", f"I'm going to {forms.phrase}", f"I want to {forms.phrase}"])
    if forms.kind == "activity":
        return f"I'm {forms.phrase}"
    if forms.kind == "state" and not forms.phrase.lower().startswith(("the ", "this ", "where", "what", "when")):
        return forms.clauses[0]
    return None
