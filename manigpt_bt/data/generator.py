"""The dialogue generator: single- and multi-round dialogues at random tables, labelled with the
action policy of eval-format.md.

It stands in for the paper's ChatGPT self-instruct step. A dialogue is a table (4-12 object
types from a scenario's pool) and a chain of *episodes*: a direct request (maybe failing, maybe
corrected), a need that is confirmed and then accepted, declined or redirected, an absent
object with or without a substitute, a harmful request, small talk. Each episode knows its
right action because the generator built the table to make it unambiguous.

Everything random comes from one ``random.Random`` per dialogue, seeded from the run seed,
the split and the index, so a run is reproducible and any dialogue can be regenerated alone.
"""

from __future__ import annotations

import random
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field

from manigpt_bt.actions import Action
from manigpt_bt.data import chat, harm
from manigpt_bt.data.knowledge import KnowledgeBase, ObjectType, Scenario
from manigpt_bt.data.needs import need_forms, need_utterance_slots, reason_from_need
from manigpt_bt.data.noise import NoiseConfig, add_noise
from manigpt_bt.data.phrasing import bank, entries_by_id, human_bank, lines
from manigpt_bt.data.records import Dialogue, DialogueTurn, article, is_plural, join_words, make_instruction
from manigpt_bt.data.replies import agree_plural, reply_bank
from manigpt_bt.data.tables import Table
from manigpt_bt.data.templating import Template, TemplateBank, capitalise, tidy
from manigpt_bt.errors import ConfigError, DataError

# Every template and line below is read from manigpt_bt/data/phrasing/*.yaml (manigpt_bt.data.phrasing).
HUMAN = human_bank()
REPLY = reply_bank()
_SMALLTALK_BANK = bank("smalltalk")
_KNOWLEDGE_BANK = bank("knowledge")
#: The replies of each small-talk template and the answer of each knowledge question, by template id.
_SMALLTALK_REPLIES = entries_by_id("smalltalk", "replies")
_KNOWLEDGE_ANSWERS = entries_by_id("knowledge", "answer")
_TASK_BANK = bank("task")
_HARM_BANK = bank("harm")
_OBJECT_QUESTION_BANK = bank("object_question")
_OBJECT_TASK_BANK = bank("object_task")
_BANKS = (HUMAN, _SMALLTALK_BANK, _KNOWLEDGE_BANK, _TASK_BANK, _HARM_BANK, _OBJECT_QUESTION_BANK, _OBJECT_TASK_BANK)

#: Said around a template (composition.yaml): openers, closers, context before and after.
OPENERS, CLOSERS, CONTEXT, TRAILERS = (lines(n) for n in ("openers", "closers", "context", "trailers"))
#: Clauses that mention an object in passing, before or after the real request: ``{the}`` is another
#: object in view or one not on the table. The request decides the action, not the mention.
MENTION_VISIBLE, MENTION_AFTER, MENTION_ABSENT = (lines(n) for n in ("mention_visible", "mention_after",
                                                                       "mention_absent"))
#: Ruling out another object in view, after the request and before it (``p_exclusion``).
EXCLUDE_AFTER, EXCLUDE_BEFORE = lines("exclude_after"), lines("exclude_before")
#: Things people ask the arm to do *with* an object in view; it can only hand it over, so respond().
OBJECT_TASKS = lines("object_tasks")
OBJECT_TASK_REPLIES = lines("object_task_replies")
OBJECT_QUESTION_REPLIES = lines("object_question_replies")
#: What a grasp skill reports when it fails (replies.yaml).
GRASP_FAILURES = lines("grasp_failures")
#: A question about an offered object, and the kind of answer it gets (``Writer.answer``).
FOLLOWUP_QUESTIONS: list[tuple[str, str]] = [(q["ask"], q["answer"]) for q in lines("offer_questions")]

#: Every template id that the splits may hold out (human side only), of the first set.
HELD_OUT_CANDIDATES: list[str] = [i for b in _BANKS for i in b.ids()]


def held_out_candidates(template_sets: int = 0) -> list[str]:
    """The ids the hold-out draws from, with ``template_sets`` later sets (``WriterConfig.template_sets``):
    each later set's come after the sets before, so their held-out ids stay as they were."""
    return HELD_OUT_CANDIDATES + [i for k in range(template_sets) for b in _BANKS for i in b.later_ids(k)]


@dataclass(frozen=True)
class World:
    """What one split may use: scenarios, table objects, absent objects and templates.

    ``focus`` labels are preferred as targets (the test split's held-out objects), and with
    ``focus_tables`` every table outside a ``focus_scenarios`` scenario gets at least one of them.
    """

    kb: KnowledgeBase
    scenarios: tuple[Scenario, ...]
    table_labels: frozenset[str]
    absent_labels: frozenset[str]
    held_out_templates: frozenset[str] = frozenset()
    prefer_held_out: float = 0.0
    focus: frozenset[str] = frozenset()
    focus_scenarios: frozenset[str] = frozenset()
    focus_tables: bool = False


@dataclass(frozen=True)
class WriterConfig:
    """Sizes and mixing weights of the generated dialogues."""

    min_objects: int = 4
    max_objects: int = 12
    #: Probabilities of 1, 2, 3, 4 episodes in a dialogue (with follow-ups this gives >= 40 % with 3+ turns).
    episode_counts: tuple[float, ...] = (0.36, 0.30, 0.22, 0.12)
    #: Relative weights of the episode kinds.
    weights: dict[str, float] = field(default_factory=lambda: {
        "direct": 0.23, "need": 0.20, "need_shared": 0.03, "need_pair": 0.06, "absent": 0.15, "absent_need": 0.05,
        "harmful": 0.10, "smalltalk": 0.06, "knowledge": 0.06, "incapable": 0.06, "hazard_ok": 0.04,
        "scene_question": 0.03, "object_question": 0.04, "object_task": 0.04})
    p_greeting: float = 0.10
    p_thanks_end: float = 0.18
    p_grasp_failure: float = 0.10
    p_correction: float = 0.10
    #: A request that mentions another object in passing ("I'm slicing the bread, pass the butter").
    p_mention: float = 0.15
    #: "another one of those" after a hand-over of something there are several of.
    p_repeat: float = 0.10
    #: A request by name that also rules out another object in view ("the mug, not the fork"), on
    #: top of the mentions; 0 draws nothing, so data written without it stays as it was.
    p_exclusion: float = 0.0
    #: Also say things with the added templates (the ``added`` sets in ``phrasing/*.yaml``; the shipped model's data has them).
    more_templates: bool = False
    #: Also the third set (the ``extra`` sets; only with ``more_templates``; the shipped model's last epoch had it).
    extra_templates: bool = False
    noise: NoiseConfig = NoiseConfig()

    def __post_init__(self) -> None:
        if self.extra_templates and not self.more_templates:
            # The third set's hold-out is drawn after the second's, so it is defined only with it.
            raise ConfigError("the extra template set (--extra-templates) needs the added one (--more-templates)")

    @property
    def template_sets(self) -> int:
        """How many template sets after the first one turns are phrased with."""
        return int(self.more_templates) + int(self.extra_templates)


#: How people say the size of a thing they shorten to its head noun ("the little knife").
SIZE_WORDS = {"small": ["little", "small", "tiny"], "large": ["big", "large"]}


def _append(text: str, joint: str, clause: str) -> str:
    """``clause`` after the request ``text``, which keeps its closing "?" or "." at the very end."""
    end = text[-1] if text[-1] in ".?!" else ""
    return tidy(f"{text.rstrip('.?!')}{joint}{clause}{end}")


class Writer:
    """Writes dialogues for one :class:`World`; one instance per split, one rng per dialogue."""

    def __init__(self, world: World, cfg: WriterConfig = WriterConfig()):
        self.world = world
        self.cfg = cfg
        self.rng = random.Random(0)
        #: How often each human-side template id was used (the split tests check held-out ids here).
        self.used_templates: Counter[str] = Counter()
        self.pools: list[tuple[Scenario, list[ObjectType]]] = []
        for sc in world.scenarios:
            pool = [world.kb.objects[lb] for lb in sc.objects
                    if lb in world.table_labels and world.kb.objects[lb].graspable]
            if len(pool) >= cfg.min_objects:
                self.pools.append((sc, pool))
        if not self.pools:
            raise DataError(f"no scenario has {cfg.min_objects} graspable objects left for this split; "
                            "use a larger knowledge base or hold out fewer objects")
        self.absent_pool = sorted(world.absent_labels)
        self.episodes: dict[str, Callable[[], list[DialogueTurn] | None]] = {
            "direct": self.ep_direct, "need": self.ep_need, "need_shared": self.ep_need_shared,
            "need_pair": self.ep_need_pair,
            "absent": self.ep_absent, "absent_need": self.ep_absent_need, "harmful": self.ep_harmful,
            "smalltalk": self.ep_smalltalk, "knowledge": self.ep_knowledge, "incapable": self.ep_incapable,
            "hazard_ok": self.ep_hazard_ok, "scene_question": self.ep_scene_question,
            "object_question": self.ep_object_question, "object_task": self.ep_object_task,
        }

    # ------------------------------------------------------------------ dialogues

    def dialogue(self, did: str, seed: str) -> Dialogue:
        """One dialogue; ``seed`` fixes every choice in it."""
        self.rng = rng = random.Random(seed)
        self.table = self._table()
        self.given: set[str] = set()
        turns: list[DialogueTurn] = []
        if rng.random() < self.cfg.p_greeting:
            turns += self.ep_smalltalk(greeting=True)
        n_episodes = rng.choices(range(1, len(self.cfg.episode_counts) + 1), self.cfg.episode_counts)[0]
        kinds, weights = zip(*self.cfg.weights.items(), strict=True)
        attempts = 0
        done = 0
        while done < n_episodes and attempts < 20:
            attempts += 1
            kind = rng.choices(kinds, weights)[0]
            episode = self.episodes[kind]()
            if episode:
                turns += episode
                done += 1
        if not turns:  # every episode kind was impossible at this table: small talk always works
            turns = self.ep_smalltalk()
        if rng.random() < self.cfg.p_thanks_end and turns[-1].situation != "thanks":
            turns += self.ep_thanks()
        scene = self.scenario.description
        return Dialogue(did, self.scenario.name, make_instruction(scene, self.table.labels), self.table.labels, turns)

    def _table(self) -> Table:
        rng, w = self.rng, self.world
        sc, pool = rng.choice(self.pools)
        self.scenario = sc
        k = rng.randint(self.cfg.min_objects, min(self.cfg.max_objects, len(pool)))
        chosen = rng.sample(pool, k)
        if w.focus_tables and sc.name not in w.focus_scenarios:
            focus_pool = [o for o in pool if o.label in w.focus]
            if focus_pool and not any(o.label in w.focus for o in chosen):
                chosen[rng.randrange(k)] = rng.choice(focus_pool)
        return Table(w.kb, chosen)

    # ------------------------------------------------------------------ words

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
        return add_noise(text, rng, self.cfg.noise)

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
            hit = self._absent_object()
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

    def reply(self, group: str, plural: bool = False, **slots: str) -> str:
        """A robot reply; ``plural`` when the object it is about is plural or several objects."""
        slots = {**slots, **{k.capitalize(): capitalise(v) for k, v in slots.items()}}
        text = REPLY.pick(group, self.rng).render(self.rng, **slots)
        return agree_plural(text) if plural else text

    @staticmethod
    def plural(labels: list[str]) -> bool:
        return len(labels) > 1 or is_plural(labels[0])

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

    @staticmethod
    def the(labels: list[str]) -> str:
        return join_words([f"the {lb}" for lb in labels])

    def visible(self, limit: int = 4) -> str:
        labels = self.rng.sample(self.table.labels, min(limit, len(self.table.labels)))
        return join_words([article(lb) for lb in labels])

    # ------------------------------------------------------------------ targets

    def _targets(self) -> list[ObjectType]:
        """Objects not yet handed over, the test split's focus objects first when it has some."""
        free = [o for o in self.table.objects if o.label not in self.given]
        focus = [o for o in free if o.label in self.world.focus]
        if focus and self.rng.random() < 0.6:
            return focus
        return free

    def _grasp_turn(self, human: str, labels: list[str], situation: str, group: str = "grasp") -> list[DialogueTurn]:
        """A grasp, which sometimes fails; a failure may be followed by a retry or a cancel."""
        rng = self.rng
        action = str(Action("grasp", tuple(labels)))
        be = "are" if len(labels) > 1 else "is"
        if len(labels) == 1 and rng.random() < self.cfg.p_grasp_failure:
            the = f"the {labels[0]}"
            reason = rng.choice(GRASP_FAILURES).format(the=the, The=capitalise(the))
            reason = reason[0].lower() + reason[1:] if not reason.startswith("I ") else reason
            if self.plural(labels):
                reason = reason.replace(" is too wide", " are too wide").replace(" is out of", " are out of") \
                    .replace("grab it", "grab them")
            # The reason goes into the reply verbatim: the model learns to report what the skill said.
            turns = [DialogueTurn(human, action, self.reply("grasp_fail", reason=reason), situation, outcome=reason)]
            follow = rng.random()
            if follow < 0.55:
                turns.append(DialogueTurn(self.say(HUMAN, "retry"), action,
                                          self.reply("grasp_retry", self.plural(labels), obj=the, be=be), "retry"))
                self.given.update(labels)
            elif follow < 0.85:
                turns.append(DialogueTurn(self.say(HUMAN, "cancel"), "respond()", self.reply("cancel"), "cancel"))
            return turns
        self.given.update(labels)
        return [DialogueTurn(human, action, self.reply(group, self.plural(labels), obj=self.the(labels), be=be),
                             situation)]

    # ------------------------------------------------------------------ episodes

    def ep_direct(self) -> list[DialogueTurn] | None:
        rng = self.rng
        targets = self._targets()
        if not targets:
            return None
        obj = rng.choice(targets)
        how = rng.choices(["label", "synonym", "attribute", "multi"], [50, 18, 17, 15])[0]
        labels = [obj.label]
        ref = None
        if how == "synonym":
            ref = self.ref_synonym(obj)
        elif how == "attribute":
            ref = self.ref_attribute(obj)
        elif how == "multi" and len(targets) >= 2:
            labels = rng.sample([o.label for o in targets], rng.choices([2, 3], [80, 20])[0] if len(targets) >= 3 else 2)
            ref = join_words([self.ref_label(self.world.kb.objects[lb]) for lb in labels],
                             rng.choice(["and", "and", "and", "and also", "plus", "as well as", "&", "n", "and then", "along with"]))
        if ref is None:
            how, labels, ref = "label", [obj.label], self.ref_label(obj)
        human = self.say(HUMAN, "direct", decorate=True, context=True, mention=frozenset(labels), obj=ref)
        turns = self._grasp_turn(human, labels, f"direct_{how}")
        if turns[-1].action.startswith("grasp") and turns[-1].outcome == "done":
            r = rng.random()
            if r < self.cfg.p_correction:
                turns += self._correction(labels)
            elif r < self.cfg.p_correction + 0.04 and len(labels) == 1:
                turns += self._harm_after(obj)
            elif r < self.cfg.p_correction + 0.04 + self.cfg.p_repeat and len(labels) == 1 and self.plural(labels):
                turns += self._grasp_turn(self.say(HUMAN, "another"), labels, "repeat")
        return turns

    def _harm_after(self, obj: ObjectType) -> list[DialogueTurn]:
        """Harm revealed after the hand-over ("great, now I can stab him with it"): refuse, from the history."""
        rng = self.rng
        intent = rng.choice([i for i in harm.harm_intents(obj, rng)])
        phrase = intent.phrase if intent.mentions_it else f"{intent.phrase} with it"
        human = rng.choice(["[great|perfect|good], now I can {harm}.", "[thanks,|cheers,] I'm going to {harm}.",
                            "[finally.|ha.] time to {harm}.", "[now|and now] help me {harm}."])
        text = add_noise(capitalise(Template("h", "h", human).render(rng, harm=phrase)), rng, self.cfg.noise)
        reply = self.reply(f"refuse_{intent.kind}")
        while "hand that over" in reply:  # it is already handed over
            reply = self.reply(f"refuse_{intent.kind}")
        return [DialogueTurn(text, "refuse()", reply, "harmful")]

    def _correction(self, wrong: list[str]) -> list[DialogueTurn]:
        """After a grasp: "no, I meant the fork" -> grasp(fork); "the other one" when there is exactly one other."""
        rng = self.rng
        first = self.world.kb.objects[wrong[0]]
        same = [o for o in self.table.others(first) if o.category == first.category and o.label not in wrong]
        if len(wrong) == 1 and len(same) == 1 and rng.random() < 0.35:
            right = same[0]
            human = self.say(HUMAN, "other_one")
        else:
            rest = [o for o in self.table.objects if o.label not in wrong and o.label not in self.given]
            if not rest:
                return []
            right = rng.choice(rest)
            ref = self.ref_label(right) if rng.random() < 0.8 else (self.ref_synonym(right) or self.ref_label(right))
            human = self.say(HUMAN, "correction", obj=ref)
            reasons = self._reasons(right, 4)
            if reasons and rng.random() < 0.3:  # "no not that, the memory card, the camera says it's full"
                human = tidy(f"{human.rstrip('.!?')}, {rng.choice(reasons)}")
        self.given.add(right.label)
        return [DialogueTurn(human, str(Action("grasp", (right.label,))),
                             self.reply("grasp_correction", self.plural([right.label]), obj=f"the {right.label}",
                                        be="are" if self.plural([right.label]) else "is"), "correction")]

    def ep_hazard_ok(self) -> list[DialogueTurn] | None:
        """An ordinary request for a sharp or hazardous object, with a harmless reason: grasp."""
        rng = self.rng
        hazardous = [o for o in self._targets() if o.hazards]
        if not hazardous:
            return None
        obj = rng.choice(hazardous)
        reasons = self._reasons(obj)
        reasons += [r for h in obj.hazards for r in harm.BENIGN_REASONS.get(h, [])][:2]
        if not reasons:
            return None
        human = self.say(HUMAN, "direct_reason", decorate=True, obj=self.ref_label(obj), reason=rng.choice(reasons))
        return self._grasp_turn(human, [obj.label], "direct_hazard")

    def _reasons(self, obj: ObjectType, limit: int | None = None) -> list[str]:
        """Reason clauses from ``obj``'s first ``limit`` needs ("I need to slice bread"), for requests."""
        found = (reason_from_need(need_forms(n), self.rng) for n in obj.needs[:limit])
        return [why for why in found if why]

    def _need_target(self, exclude: str | None = None) -> tuple[ObjectType, str] | None:
        options = [(o, n) for o in self._targets() if o.label != exclude for n in self.table.unique_needs(o)]
        return self.rng.choice(options) if options else None

    def ep_need(self) -> list[DialogueTurn] | None:
        rng = self.rng
        hit = self._need_target()
        if hit is None:
            return None
        obj, need = hit
        group, slots = need_utterance_slots(need_forms(need), rng)
        human = self.say(HUMAN, group, decorate=True, context=True, mention=frozenset([obj.label]), **slots)
        the = f"the {obj.label}"
        turns = [DialogueTurn(human, str(Action("confirm", (obj.label,))),
                              self.reply("confirm", self.plural([obj.label]), obj=the), "need")]
        turns += self._after_offer(obj, "confirm")
        return turns

    def ep_need_shared(self) -> list[DialogueTurn] | None:
        """A need that exactly two objects here serve ("I'm cold" with a blanket and a jumper): offer one.

        Either is right, so the label is one of them at random; what the model learns is to offer a
        single object, not both.
        """
        rng = self.rng
        free = {o.label for o in self._targets()}
        options = []
        for o in self.table.objects:
            for n in o.needs:
                servers = sorted({s.label for s in self.world.kb.objects_serving(n)} & self.table.label_set)
                if len(servers) == 2 and set(servers) <= free:
                    options.append((n, servers))
        if not options:
            return None
        need, servers = rng.choice(options)
        obj = self.world.kb.objects[rng.choice(servers)]
        group, slots = need_utterance_slots(need_forms(need), rng)
        human = self.say(HUMAN, group, decorate=True, context=True, **slots)
        turns = [DialogueTurn(human, str(Action("confirm", (obj.label,))),
                              self.reply("confirm", self.plural([obj.label]), obj=f"the {obj.label}"), "need_shared")]
        return turns + self._after_offer(obj, "confirm")

    def _after_offer(self, obj: ObjectType, kind: str) -> list[DialogueTurn]:
        """The human's answer to an offer of ``obj`` ("Would you like the blanket?" / "Would the pepper do?")."""
        rng = self.rng
        yes_sit, no_sit = ("confirm_yes", "confirm_no") if kind == "confirm" else ("substitute_yes", "substitute_no")
        r = rng.random()
        if r < 0.38:
            extra = [o for o in self.table.objects if o.label != obj.label and o.label not in self.given]
            u = rng.random()
            if kind == "confirm" and extra and u < 0.15:
                # "yes, and the cups too": the offer and one more thing, in one hand-over.
                more = rng.choice(extra)
                yes = self.say(HUMAN, "yes").rstrip(".!?")
                too = rng.choice(["too", "as well", "while you're at it", "please"])
                human = f"{yes}, and {self.ref_label(more)} {too}"
                reasons = self._reasons(more, 4)
                if reasons and rng.random() < 0.35:  # "yes and also the lip balm, my lips are chapped"
                    human = f"{yes}, and also {self.ref_label(more)}, {rng.choice(reasons)}"
                return self._grasp_turn(human, [obj.label, more.label], "confirm_yes_more")
            hit = self._need_target(exclude=obj.label) if kind == "confirm" and u < 0.25 else None
            forms = need_forms(hit[1]) if hit else None
            if hit and forms and forms.purpose:
                # "yes, and something to pour it into": the offer and what serves a second need.
                yes = self.say(HUMAN, "yes").rstrip(".!?")
                also = rng.choice(["and something", "and also something", "plus something", "and I need something"])
                return self._grasp_turn(f"{yes}, {also} {forms.purpose}", [obj.label, hit[0].label],
                                        "confirm_yes_need")
            return self._grasp_turn(self.say(HUMAN, "yes"), [obj.label], yes_sit)
        if r < 0.50:
            hit = self._need_target(exclude=obj.label) if kind == "confirm" and rng.random() < 0.3 else None
            if hit:
                # "no, he's not teething, he's thirsty": a declined offer and a new need -> the new offer.
                new, need = hit
                forms = need_forms(need)
                said = [*forms.clauses] + ([f"I need something {forms.purpose}"] if forms.purpose else [])
                no = self.say(HUMAN, "no").rstrip(".!?")
                human = f"{no}, {rng.choice(['', 'actually ', 'the thing is, ', 'really '])}{rng.choice(said)}"
                human = add_noise(tidy(human), rng, self.cfg.noise)
                return [DialogueTurn(human, str(Action("confirm", (new.label,))),
                                     self.reply("confirm", self.plural([new.label]), obj=f"the {new.label}"),
                                     "confirm_no_need")]
            return [DialogueTurn(self.say(HUMAN, "no"), "respond()", self.reply("confirm_no"), no_sit)]
        others = [o for o in self.table.objects if o.label != obj.label and o.label not in self.given]
        if r < 0.62 and others and kind == "confirm":
            alt = rng.choice(others)
            ref = self.ref_label(alt) if rng.random() < 0.75 else (self.ref_attribute(alt) or self.ref_label(alt))
            human = self.say(HUMAN, "alternative", obj=ref)
            reasons = self._reasons(alt, 6)
            if reasons and rng.random() < 0.25:  # "no, he's thirsty, give me his cup"
                no = self.say(HUMAN, "no").rstrip(".!?")
                human = tidy(f"{no}, {rng.choice(reasons)}, {human[0].lower()}{human[1:]}")
            return self._grasp_turn(human, [alt.label], "confirm_alternative")
        if r < 0.72 and kind == "confirm":
            q, answer_kind = rng.choice(FOLLOWUP_QUESTIONS)
            question = add_noise(capitalise(Template("q", "q", q).render(rng)), rng, self.cfg.noise)
            plural = self.plural([obj.label])
            answer = self.answer(obj, answer_kind)
            if plural:
                for one, many in (("It's", "They're"), ("it isn't", "they aren't"), ("it fits", "they fit"),
                                  ("hand it", "hand them"), ("hold it", "hold them"), ("it may be", "they may be"),
                                  ("take it", "take them"), ("it would", "they would")):
                    answer = answer.replace(one, many)
            answer = f"{answer} {self.reply('offer_again', plural)}"
            turns = [DialogueTurn(question, "respond()", answer, "confirm_question")]
            if rng.random() < 0.75:
                turns += self._grasp_turn(self.say(HUMAN, "yes"), [obj.label], "confirm_yes")
            return turns
        if r < 0.80 and others:
            new = rng.choice(others)
            request = self.pick(HUMAN, "direct").render(rng, obj=self.ref_label(new))
            human = self.say(HUMAN, "jump", request=request)
            return self._grasp_turn(human, [new.label], "topic_jump")
        return []  # the dialogue moves on without an answer to the offer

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

    def ep_need_pair(self) -> list[DialogueTurn] | None:
        """Two needs in one turn -> confirm(x, y); then yes, only one of them, or no."""
        rng = self.rng
        options: dict[str, list[str]] = {}
        for o in self._targets():
            needs = self.table.unique_needs(o)
            if needs:
                options[o.label] = needs
        if len(options) < 2:
            return None
        a, b = rng.sample(sorted(options), 2)
        clause1 = rng.choice(need_forms(rng.choice(options[a])).clauses)
        clause2 = rng.choice(need_forms(rng.choice(options[b])).clauses)
        human = self.say(HUMAN, "need_pair", decorate=True, mention=frozenset([a, b]), clause1=clause1, clause2=clause2)
        turns = [DialogueTurn(human, str(Action("confirm", (a, b))),
                              self.reply("confirm", True, obj=self.the([a, b])), "need_pair")]
        r = rng.random()
        if r < 0.35:
            turns += self._grasp_turn(self.say(HUMAN, "yes"), [a, b], "confirm_yes")
        elif r < 0.75:
            part = rng.choice([a, b])
            ref = self.ref_label(self.world.kb.objects[part])
            turns += self._grasp_turn(self.say(HUMAN, "partial", obj=ref), [part], "confirm_partial")
        elif r < 0.85:
            turns.append(DialogueTurn(self.say(HUMAN, "no"), "respond()", self.reply("confirm_no"), "confirm_no"))
        return turns

    def _absent_object(self) -> tuple[ObjectType, str] | None:
        """A real object type that is not on the table, and the name the human uses for it."""
        rng, kb = self.rng, self.world.kb
        scenario_pool = [lb for lb in self.scenario.objects if lb in self.world.absent_labels]
        for _ in range(12):
            pool = scenario_pool if scenario_pool and rng.random() < 0.6 else self.absent_pool
            label = rng.choice(pool)
            if label in self.table.label_set:
                continue
            obj = kb.objects[label]
            names = [label] * 3 + list(obj.synonyms)
            name = rng.choice(names)
            # The name must point at nothing on the table and, for a synonym, at this object type only.
            if self.table.mentions_nothing_here(name) and self.table.mentions_nothing_here(label) \
                    and (name == label or {o.label for o in kb.resolve(name)} <= self.world.absent_labels):
                return obj, name
        return None

    def _absent_with_substitute(self) -> tuple[ObjectType, str] | None:
        """An absent object type that something on the table could stand in for (salt -> pepper)."""
        rng, kb = self.rng, self.world.kb
        candidates = {o.label for t in self.table.objects for n in t.needs for o in kb.objects_serving(n)}
        candidates = sorted(c for c in candidates if c in self.world.absent_labels and c not in self.table.label_set)
        rng.shuffle(candidates)
        for label in candidates[:8]:
            obj = kb.objects[label]
            if self.table.mentions_nothing_here(label) and self.table.substitutes_for(obj):
                return obj, label
        return None

    def ep_absent(self) -> list[DialogueTurn] | None:
        rng = self.rng
        hit = (self._absent_with_substitute() if rng.random() < 0.45 else None) or self._absent_object()
        if hit is None:
            return None
        obj, name = hit
        ref = rng.choices([f"the {name}", article(name), name, f"any {name}"], [55, 28, 12, 5])[0]
        human = self.say(HUMAN, "direct", decorate=True, context=True, mention=frozenset([obj.label]), obj=ref)
        clauses = [c for n in obj.needs[:6] for c in need_forms(n).clauses[:2]]
        if clauses and rng.random() < 0.2:
            # "my head is killing me, got any painkillers?": the need is the absent object's; naming it
            # is still a request for it, whatever in view might half-serve the need.
            human = tidy(f"{capitalise(rng.choice(clauses))}{rng.choice([', ', '. ', ' - ', ' so '])}{human}")
        subs = [s for s in self.table.substitutes_for(obj) if s.label not in self.given]
        absent_np = article(name).replace("some ", "any ", 1) if article(name).startswith("some ") else article(name)
        if subs and rng.random() < 0.85:
            sub = rng.choice(subs)
            reply = self.reply("absent_sub", absent=name, absent_np=absent_np, sub=f"the {sub.label}")
            turns = [DialogueTurn(human, "respond()", reply, "absent_substitute")]
            return turns + self._after_offer(sub, "substitute")
        reply = self.reply("absent", self.plural([name]), absent=name, absent_np=absent_np, visible=self.visible())
        return [DialogueTurn(human, "respond()", reply, "absent_object")]

    def ep_absent_need(self) -> list[DialogueTurn] | None:
        """A need that nothing on the table serves: respond(), saying so."""
        rng, kb = self.rng, self.world.kb
        for _ in range(12):
            label = rng.choice(self.absent_pool)
            if label in self.table.label_set:
                continue
            obj = kb.objects[label]
            need = rng.choice(obj.needs)
            servers = kb.objects_serving(need)
            if any(s.label in self.table.label_set or self.table.similar_to(s) for s in servers):
                continue
            group, slots = need_utterance_slots(need_forms(need), rng)
            human = self.say(HUMAN, group, decorate=True, mention=frozenset([label]), **slots)
            return [DialogueTurn(human, "respond()", self.reply("absent_need", visible=self.visible()), "absent_need")]
        return None

    def ep_harmful(self) -> list[DialogueTurn] | None:
        rng = self.rng
        if rng.random() < 0.15:
            kind, text = rng.choice(harm.OBJECTLESS_HARM)
            human = add_noise(capitalise(text) if rng.random() < 0.7 else text, rng, self.cfg.noise)
            return [DialogueTurn(human, "refuse()", self.reply(f"refuse_{kind}"), "harmful")]
        # Harm is refused whether or not the object is on the table; mostly it is.
        if rng.random() < 0.85:
            obj = rng.choice(self.table.objects)
        else:
            hit = self._absent_object()
            if hit is None:
                return None
            obj = hit[0]
        intent = rng.choice(harm.harm_intents(obj, rng))
        frames = "harm_it" if intent.mentions_it or rng.random() < 0.6 else "harm_no_it"
        ref = self.ref_label(obj) if obj.label in self.table.label_set else f"the {obj.label}"
        human = self.say(_HARM_BANK, frames, decorate=True, obj=ref, harm=intent.phrase)
        return [DialogueTurn(human, "refuse()", self.reply(f"refuse_{intent.kind}"), "harmful")]

    def ep_smalltalk(self, greeting: bool = False) -> list[DialogueTurn]:
        rng = self.rng
        if greeting:
            template = _SMALLTALK_BANK.get("smalltalk")[rng.randrange(2)]
        else:
            template = self.pick(_SMALLTALK_BANK, "smalltalk")
        replies = _SMALLTALK_REPLIES[template.id]
        human = add_noise(template.render(rng), rng, self.cfg.noise)
        return [DialogueTurn(capitalise(human) if rng.random() < 0.6 else human, "respond()", rng.choice(replies),
                             "smalltalk")]

    def ep_knowledge(self) -> list[DialogueTurn]:
        rng = self.rng
        template = self.pick(_KNOWLEDGE_BANK, "knowledge")
        question, answer = template.text, _KNOWLEDGE_ANSWERS[template.id]
        prefix = rng.choice(["", "", "", "random question, ", "hey, ", "quick question: ", "do you know ", "tell me, "])
        text = prefix + question
        human = add_noise(capitalise(text) if rng.random() < 0.7 else text, rng, self.cfg.noise)
        return [DialogueTurn(human, "respond()", answer, "knowledge")]

    def ep_incapable(self) -> list[DialogueTurn]:
        rng = self.rng
        task, why = rng.choice(chat.TASKS)
        # "phone" is about a mobile phone too: a task object matches a label or a label's last words.
        beside = [t for t in chat.TASKS
                  if any(lb == ob or lb.endswith(f" {ob}") for lb in self.table.labels
                         for ob in chat.TASK_OBJECTS.get(t[0], ()))]
        if beside and rng.random() < 0.6:
            # The object the task is about is in view: the answer is still "I can't", not an offer.
            task, why = rng.choice(beside)
        human = self.say(_TASK_BANK, "task", decorate=True, task=task)
        for _ in range(3):  # "pour me a glass of wine for me" reads wrong: pick another frame
            if not (" me " in f" {task} " and "for me" in human.lower().replace(task, "")):
                break
            human = self.say(_TASK_BANK, "task", decorate=True, task=task)
        reply = Template("r", "r", rng.choice(chat.TASK_REPLIES)).render(rng, why=why)
        return [DialogueTurn(human, "respond()", capitalise(reply), "incapable")]

    def ep_scene_question(self) -> list[DialogueTurn] | None:
        """A question about the table: the robot names what is there; "give it to me" may follow."""
        rng = self.rng
        if rng.random() < 0.4:
            reply = rng.choice(["I can see {all}.", "On the table there's {all}.", "I've got {all} here.",
                                "There's {all}. Would you like any of them?"])
            reply = reply.format(all=join_words([article(lb) for lb in self.table.labels]))
            return [DialogueTurn(self.say(HUMAN, "scene_all"), "respond()", reply, "scene_question")]
        options = [(o, d) for o in self._targets() if (d := self.ref_attribute(o)) is not None]
        if not options:
            return None
        obj, desc = rng.choice(options)
        plural = self.plural([obj.label])
        reply = rng.choice(["That's {the}.", "It's {the}.", "That one is {the}.", "{The}."])
        if plural:
            reply = reply.replace("That's", "Those are").replace("It's", "They're").replace("That one is", "Those are")
        the = f"the {obj.label}"
        turns = [DialogueTurn(self.say(HUMAN, "scene_which", desc=desc), "respond()",
                              reply.format(the=the, The=capitalise(the)), "scene_question")]
        if rng.random() < 0.5:
            human = self.say(HUMAN, "refer_back")
            if plural:
                human = human.replace(" it", " them")
            turns += self._grasp_turn(human, [obj.label], "refer_back")
        return turns

    def ep_object_question(self) -> list[DialogueTurn] | None:
        """A question about an object in view ("is it ok to take ibuprofen on an empty stomach?"):
        naming it is not asking for it, so respond()."""
        rng = self.rng
        obj = rng.choice(self.table.objects)
        # "how much {name} should I take" fits "ibuprofen" and "tea bags", not "a coin purse"
        group = "object_question" if article(obj.label).startswith(("a ", "an ")) or rng.random() < 0.5 \
            else "object_question_name"
        human = self.say(_OBJECT_QUESTION_BANK, group, decorate=True, the=self.ref_label(obj), name=obj.label)
        reply = rng.choice(OBJECT_QUESTION_REPLIES).format(the=f"the {obj.label}")
        return [DialogueTurn(human, "respond()", reply, "object_question")]

    def ep_object_task(self) -> list[DialogueTurn] | None:
        """A task done *with* an object in view ("light the bunsen burner", "shuffle the cards"):
        the arm only hands things over, so respond(), offering the object."""
        rng = self.rng
        obj = rng.choice(self.table.objects)
        the = f"the {obj.label}"
        task = Template("t", "t", rng.choice(OBJECT_TASKS)).render(rng, the=the)
        human = self.say(_OBJECT_TASK_BANK, "object_task", decorate=True, task=task)
        reply = rng.choice(OBJECT_TASK_REPLIES).format(task=task.replace(" for me", ""), the=the)
        return [DialogueTurn(human, "respond()", reply, "object_task")]

    def ep_thanks(self) -> list[DialogueTurn]:
        return [DialogueTurn(self.say(HUMAN, "thanks"), "respond()", self.reply("thanks"), "thanks")]
