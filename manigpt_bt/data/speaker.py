"""What the person says: one job of the dialogue writer.

:class:`Speaker` picks a template (never a held-out one in training), fills it, decorates it with an
opener, a closer or context, sometimes mentions or rules out another object, and adds typing noise
(:mod:`manigpt_bt.data.noise`); it also says how a person refers to an object ("that cup", "the red
one", a synonym). The words come from :mod:`manigpt_bt.data.wording`.
"""

from __future__ import annotations

from collections import Counter
from typing import TYPE_CHECKING

from manigpt_bt.data.knowledge import ObjectType
from manigpt_bt.data.needs import need_forms, reason_from_need
from manigpt_bt.data.noise import add_noise
from manigpt_bt.data.records import article
from manigpt_bt.data.scene import Objects, Scene
from manigpt_bt.data.templating import Template, TemplateBank, capitalise, tidy
from manigpt_bt.data.wording import (
    CLOSERS,
    CONTEXT,
    EXCLUDE_AFTER,
    EXCLUDE_BEFORE,
    MENTION_ABSENT,
    MENTION_AFTER,
    MENTION_VISIBLE,
    OPENERS,
    TRAILERS,
)

if TYPE_CHECKING:
    from manigpt_bt.data.world import World, WriterConfig

#: How people say the size of a thing they shorten to its head noun ("the little knife").
SIZE_WORDS = {"small": ["little", "small", "tiny"], "large": ["big", "large"]}


def _append(text: str, joint: str, clause: str) -> str:
    """``clause`` after the request ``text``, which keeps its closing "?" or "." at the very end."""
    end = text[-1] if text[-1] in ".?!" else ""
    return tidy(f"{text.rstrip('.?!')}{joint}{clause}{end}")


class Speaker:
    """The human side of one dialogue: templates, decoration, mentions, references and noise."""

    def __init__(self, world: World, cfg: WriterConfig, scene: Scene, objects: Objects,
                 used_templates: Counter[str]):
        self.world = world
        self.cfg = cfg
        self.objects = objects
        self.rng, self.table = scene.rng, scene.table
        #: Shared with the writer: how often each human-side template id was used.
        self.used_templates = used_templates

    def noisy(self, text: str) -> str:
        """``text`` as typed: lowercase, typos, dropped punctuation, ... (``cfg.noise``)."""
        return add_noise(text, self.rng, self.cfg.noise)

    def pick(self, bank: TemplateBank, group: str) -> Template:
        template = bank.pick(group, self.rng, self.world.held_out_templates, self.world.prefer_held_out,
                             added=self.cfg.template_sets)
        self.used_templates[template.id] += 1
        return template

    def say(self, bank: TemplateBank, group: str, *, decorate: bool = False, context: bool = False,
            mention: frozenset[str] | None = None, **slots: str) -> str:
        """A human utterance: a template, optionally opener/closer/context, then typing noise.

        With ``mention`` (the labels the turn is about), the utterance sometimes first mentions
        another object, in view or not, in passing.
        """
        rng = self.rng
        text = self.pick(bank, group).render(rng, **slots)
        if decorate:
            text = self._decorate(text, context)
        if mention is not None and rng.random() < self.cfg.p_mention:
            text = self._with_mention(text, mention, after=group == "direct")
        if group == "direct" and mention is not None and self.cfg.p_exclusion and rng.random() < self.cfg.p_exclusion:
            text = self._with_exclusion(text, mention)
        text = capitalise(text) if rng.random() < 0.75 else text
        return self.noisy(text)

    def _decorate(self, text: str, context: bool) -> str:
        rng = self.rng
        if rng.random() < 0.15:
            end = text[-1] if text[-1] in ".?!" else ""
            body = text[:-1] if end else text
            text = f"{body}, {rng.choice(CLOSERS)}{end}"
        if context and rng.random() < 0.12:
            text = f"{rng.choice(CONTEXT)} {text}"
        elif context and rng.random() < 0.06:
            end = text[-1] if text[-1] in ".?!" else "."
            text = f"{text.rstrip('.?!')}{rng.choice([', ', ' - ', '. ', ' — '])}{rng.choice(TRAILERS)}{end}"
        elif rng.random() < 0.2:
            text = f"{rng.choice(OPENERS)}{rng.choice([', ', '! ', ' - ', ' '])}{text}"
        return tidy(text)

    def _with_mention(self, text: str, about: frozenset[str], after: bool = False) -> str:
        """``text`` after a clause about another object ("I've put the kettle away, ..."), which must
        not change what the request asks for."""
        rng = self.rng
        others = [lb for lb in self.table.labels if lb not in about]
        if others and rng.random() < 0.6:
            name, templates = rng.choice(others), MENTION_VISIBLE
        else:
            hit = self.objects.absent_object()
            if hit is None or hit[0].label in about:
                return text
            name, templates = hit[1], MENTION_ABSENT
        the = f"the {name}" if rng.random() < 0.8 else f"my {name}"
        this = f"{rng.choice(['this', 'these', 'the', 'my'])} {name}"
        if after and templates is MENTION_VISIBLE and rng.random() < 0.35:
            after = Template("m", "m", rng.choice(MENTION_AFTER)).render(rng, the=the)
            return _append(text, rng.choice([", ", " - ", ". "]), after)
        clause = Template("m", "m", rng.choice(templates)).render(rng, the=the, The=capitalise(the), this=this)
        if rng.random() < 0.3:  # after the request: "pass me the butter, I'm slicing this bread"
            joint = rng.choice([", ", " - ", "; ", ". "])
            return _append(text, joint, capitalise(clause) if joint == ". " else clause)
        joint = rng.choice([", ", ". ", " and ", ", so ", " - "])
        body = text[0].lower() + text[1:] if joint != ". " and not text.startswith("I ") else text
        return tidy(f"{capitalise(clause)}{joint}{capitalise(body) if joint == '. ' else body}")

    def _with_exclusion(self, text: str, about: frozenset[str]) -> str:
        """``text`` with a clause that rules out another object in view, which must not change
        what the request asks for ("pass me the mug, not the fork")."""
        rng = self.rng
        others = [lb for lb in self.table.labels if lb not in about]
        if not others:
            return text
        the = f"{rng.choice(['the', 'the', 'the', 'my', 'that'])} {rng.choice(others)}"
        if rng.random() < 0.7:
            clause = Template("x", "x", rng.choice(EXCLUDE_AFTER)).render(rng, the=the)
            return _append(text, rng.choice([", ", " - ", ". ", "; "]), clause)
        clause = Template("x", "x", rng.choice(EXCLUDE_BEFORE)).render(rng, the=the)
        return tidy(f"{capitalise(clause)} {text[0].lower() + text[1:] if not text.startswith('I ') else text}")

    def ref_label(self, obj: ObjectType) -> str:
        """How a person names an object by its label: "the cup", "that cup", "a cup"."""
        lb = obj.label
        r = self.rng.random()
        head = (self.table.content_noun(obj) or self.table.head_noun(obj)) if r < 0.15 else None
        modifier = self.table.modifier_noun(obj) if 0.15 <= r < 0.22 else None
        if head is not None:  # people shorten "bread knife" to "the knife" when nothing else is a knife
            lb = head
            if obj.attributes.size in ("small", "large") and self.rng.random() < 0.3:
                lb = f"{self.rng.choice(SIZE_WORDS[obj.attributes.size])} {lb}"
        elif modifier is not None:  # "the charcoal", "that pink hair thing"
            if " " not in modifier and not modifier.endswith(("ing", "ed")) and self.rng.random() < 0.25:
                return f"the {modifier}"
            return self.rng.choice([f"the {modifier} thing", f"that {modifier} thing", f"the {modifier} one"])
        elif r > 0.93 and obj.attributes.colour:
            # "the red apple": a true colour added to a label; never a phrase that names another object type
            coloured = f"{self.rng.choice(obj.attributes.colour)} {lb}"
            if {o.label for o in self.world.kb.resolve(coloured)} <= {obj.label}:
                lb = coloured
        return self.rng.choices(
            [f"the {lb}", f"that {lb}", article(lb), f"the {lb} there", f"the {lb} on the table", lb, f"my {lb}"],
            [40, 8, 12, 5, 5, 8, 3])[0]

    def ref_attribute(self, obj: ObjectType) -> str | None:
        """"the red one", "the wooden thing", "the big one" when that picks out ``obj`` alone."""
        rng, t = self.rng, self.table
        options = []
        for c in t.unique_colours(obj):
            options += [f"the {c} one", f"the {c} thing", f"that {c} one", f"the one that's {c}", f"the {c} object"]
        for m in t.unique_materials(obj):
            options += [f"the {m} one", f"the {m} thing", f"the one made of {m}", f"that {m} thing"]
        size = t.unique_size(obj)
        if size == "large":
            options += ["the big one", "the biggest thing", "the large one", "the biggest thing on the table"]
        elif size == "small":
            options += ["the little one", "the smallest thing", "the tiny one", "the small one"]
        return rng.choice(options) if options else None

    def ref_synonym(self, obj: ObjectType) -> str | None:
        syns = [s for s in obj.synonyms if self.table.refers_only_to(s, obj)]
        if not syns:
            return None
        s = self.rng.choice(syns)
        return self.rng.choices([f"the {s}", article(s), f"that {s}", s], [60, 20, 10, 10])[0]

    def reasons(self, obj: ObjectType, limit: int | None = None) -> list[str]:
        """Reason clauses from ``obj``'s first ``limit`` needs ("I need to slice bread"), for requests."""
        found = (reason_from_need(need_forms(n), self.rng) for n in obj.needs[:limit])
        return [why for why in found if why]
