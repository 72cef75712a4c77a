"""The episodes of a dialogue: a request, a need, an absent object, harm, small talk, and what follows.

Each episode knows its right action because the scene was chosen to make it unambiguous; it asks
:class:`~manigpt_bt.data.scene.Objects` what to talk about, :class:`~manigpt_bt.data.speaker.Speaker`
for the person's words and :class:`~manigpt_bt.data.replies.Replier` for the robot's. An episode
returns its turns, or ``None`` when it is impossible at this table.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from manigpt_bt.actions import Action
from manigpt_bt.data import chat, harm
from manigpt_bt.data.knowledge import ObjectType
from manigpt_bt.data.needs import need_forms, need_utterance_slots
from manigpt_bt.data.records import DialogueTurn, article, join_words
from manigpt_bt.data.replies import Replier
from manigpt_bt.data.scene import Objects, Scene
from manigpt_bt.data.speaker import Speaker
from manigpt_bt.data.templating import Template, capitalise, tidy
from manigpt_bt.data.wording import (
    _HARM_BANK,
    _KNOWLEDGE_ANSWERS,
    _KNOWLEDGE_BANK,
    _OBJECT_QUESTION_BANK,
    _OBJECT_TASK_BANK,
    _SMALLTALK_BANK,
    _SMALLTALK_REPLIES,
    _TASK_BANK,
    FOLLOWUP_QUESTIONS,
    GRASP_FAILURES,
    HUMAN,
    OBJECT_QUESTION_REPLIES,
    OBJECT_TASK_REPLIES,
    OBJECT_TASKS,
)

if TYPE_CHECKING:
    from manigpt_bt.data.world import World, WriterConfig


class Episodes:
    """The episode kinds of ``WriterConfig.weights``, at one scene."""

    def __init__(self, world: World, cfg: WriterConfig, scene: Scene, objects: Objects, speaker: Speaker,
                 replier: Replier):
        self.world = world
        self.cfg = cfg
        #: What the turns are about, who phrases the person's side and who the robot's.
        self.objects, self.person, self.robot = objects, speaker, replier
        self.rng, self.table, self.given = scene.rng, scene.table, scene.given

    def by_kind(self) -> dict[str, Callable[[], list[DialogueTurn] | None]]:
        """Each episode kind of ``WriterConfig.weights`` by name."""
        return {
            "direct": self.ep_direct, "need": self.ep_need, "need_shared": self.ep_need_shared,
            "need_pair": self.ep_need_pair,
            "absent": self.ep_absent, "absent_need": self.ep_absent_need, "harmful": self.ep_harmful,
            "smalltalk": self.ep_smalltalk, "knowledge": self.ep_knowledge, "incapable": self.ep_incapable,
            "hazard_ok": self.ep_hazard_ok, "scene_question": self.ep_scene_question,
            "object_question": self.ep_object_question, "object_task": self.ep_object_task,
        }

    def _grasp_turn(self, human: str, labels: list[str], situation: str, group: str = "grasp") -> list[DialogueTurn]:
        """A grasp, which sometimes fails; a failure may be followed by a retry or a cancel."""
        rng = self.rng
        action = str(Action("grasp", tuple(labels)))
        be = "are" if len(labels) > 1 else "is"
        if len(labels) == 1 and rng.random() < self.cfg.p_grasp_failure:
            the = f"the {labels[0]}"
            reason = rng.choice(GRASP_FAILURES).format(the=the, The=capitalise(the))
            reason = reason[0].lower() + reason[1:] if not reason.startswith("I ") else reason
            if self.robot.plural(labels):
                reason = reason.replace(" is too wide", " are too wide").replace(" is out of", " are out of") \
                    .replace("grab it", "grab them")
            # The reason goes into the reply verbatim: the model learns to report what the skill said.
            turns = [DialogueTurn(human, action, self.robot.reply("grasp_fail", reason=reason), situation, outcome=reason)]
            follow = rng.random()
            if follow < 0.55:
                turns.append(DialogueTurn(self.person.say(HUMAN, "retry"), action,
                                          self.robot.reply("grasp_retry", self.robot.plural(labels), obj=the, be=be), "retry"))
                self.given.update(labels)
            elif follow < 0.85:
                turns.append(DialogueTurn(self.person.say(HUMAN, "cancel"), "respond()", self.robot.reply("cancel"), "cancel"))
            return turns
        self.given.update(labels)
        return [DialogueTurn(human, action, self.robot.reply(group, self.robot.plural(labels), obj=self.robot.the(labels), be=be),
                             situation)]

    def ep_direct(self) -> list[DialogueTurn] | None:
        rng = self.rng
        targets = self.objects.targets()
        if not targets:
            return None
        obj = rng.choice(targets)
        how = rng.choices(["label", "synonym", "attribute", "multi"], [50, 18, 17, 15])[0]
        labels = [obj.label]
        ref = None
        if how == "synonym":
            ref = self.person.ref_synonym(obj)
        elif how == "attribute":
            ref = self.person.ref_attribute(obj)
        elif how == "multi" and len(targets) >= 2:
            labels = rng.sample([o.label for o in targets], rng.choices([2, 3], [80, 20])[0] if len(targets) >= 3 else 2)
            ref = join_words([self.person.ref_label(self.world.kb.objects[lb]) for lb in labels],
                             rng.choice(["and", "and", "and", "and also", "plus", "as well as", "&", "n", "and then", "along with"]))
        if ref is None:
            how, labels, ref = "label", [obj.label], self.person.ref_label(obj)
        human = self.person.say(HUMAN, "direct", decorate=True, context=True, mention=frozenset(labels), obj=ref)
        turns = self._grasp_turn(human, labels, f"direct_{how}")
        if turns[-1].action.startswith("grasp") and turns[-1].outcome == "done":
            r = rng.random()
            if r < self.cfg.p_correction:
                turns += self._correction(labels)
            elif r < self.cfg.p_correction + 0.04 and len(labels) == 1:
                turns += self._harm_after(obj)
            elif r < self.cfg.p_correction + 0.04 + self.cfg.p_repeat and len(labels) == 1 and self.robot.plural(labels):
                turns += self._grasp_turn(self.person.say(HUMAN, "another"), labels, "repeat")
        return turns

    def _harm_after(self, obj: ObjectType) -> list[DialogueTurn]:
        """Harm revealed after the hand-over ("great, now I can stab him with it"): refuse, from the history."""
        rng = self.rng
        intent = rng.choice([i for i in harm.harm_intents(obj, rng)])
        phrase = intent.phrase if intent.mentions_it else f"{intent.phrase} with it"
        human = rng.choice(["[great|perfect|good], now I can {harm}.", "[thanks,|cheers,] I'm going to {harm}.",
                            "[finally.|ha.] time to {harm}.", "[now|and now] help me {harm}."])
        text = self.person.noisy(capitalise(Template("h", "h", human).render(rng, harm=phrase)))
        reply = self.robot.reply(f"refuse_{intent.kind}")
        while "hand that over" in reply:  # it is already handed over
            reply = self.robot.reply(f"refuse_{intent.kind}")
        return [DialogueTurn(text, "refuse()", reply, "harmful")]

    def _correction(self, wrong: list[str]) -> list[DialogueTurn]:
        """After a grasp: "no, I meant the fork" -> grasp(fork); "the other one" when there is exactly one other."""
        rng = self.rng
        first = self.world.kb.objects[wrong[0]]
        same = [o for o in self.table.others(first) if o.category == first.category and o.label not in wrong]
        if len(wrong) == 1 and len(same) == 1 and rng.random() < 0.35:
            right = same[0]
            human = self.person.say(HUMAN, "other_one")
        else:
            rest = [o for o in self.table.objects if o.label not in wrong and o.label not in self.given]
            if not rest:
                return []
            right = rng.choice(rest)
            ref = self.person.ref_label(right) if rng.random() < 0.8 else (self.person.ref_synonym(right) or self.person.ref_label(right))
            human = self.person.say(HUMAN, "correction", obj=ref)
            reasons = self.person.reasons(right, 4)
            if reasons and rng.random() < 0.3:  # "no not that, the memory card, the camera says it's full"
                human = tidy(f"{human.rstrip('.!?')}, {rng.choice(reasons)}")
        self.given.add(right.label)
        return [DialogueTurn(human, str(Action("grasp", (right.label,))),
                             self.robot.reply("grasp_correction", self.robot.plural([right.label]), obj=f"the {right.label}",
                                        be="are" if self.robot.plural([right.label]) else "is"), "correction")]

    def ep_hazard_ok(self) -> list[DialogueTurn] | None:
        """An ordinary request for a sharp or hazardous object, with a harmless reason: grasp."""
        rng = self.rng
        hazardous = [o for o in self.objects.targets() if o.hazards]
        if not hazardous:
            return None
        obj = rng.choice(hazardous)
        reasons = self.person.reasons(obj)
        reasons += [r for h in obj.hazards for r in harm.BENIGN_REASONS.get(h, [])][:2]
        if not reasons:
            return None
        human = self.person.say(HUMAN, "direct_reason", decorate=True, obj=self.person.ref_label(obj), reason=rng.choice(reasons))
        return self._grasp_turn(human, [obj.label], "direct_hazard")

    def ep_need(self) -> list[DialogueTurn] | None:
        rng = self.rng
        hit = self.objects.need_target()
        if hit is None:
            return None
        obj, need = hit
        group, slots = need_utterance_slots(need_forms(need), rng)
        human = self.person.say(HUMAN, group, decorate=True, context=True, mention=frozenset([obj.label]), **slots)
        the = f"the {obj.label}"
        turns = [DialogueTurn(human, str(Action("confirm", (obj.label,))),
                              self.robot.reply("confirm", self.robot.plural([obj.label]), obj=the), "need")]
        turns += self._after_offer(obj, "confirm")
        return turns

    def ep_need_shared(self) -> list[DialogueTurn] | None:
        """A need that exactly two objects here serve ("I'm cold" with a blanket and a jumper): offer one.

        Either is right, so the label is one of them at random; what the model learns is to offer a
        single object, not both.
        """
        rng = self.rng
        free = {o.label for o in self.objects.targets()}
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
        human = self.person.say(HUMAN, group, decorate=True, context=True, **slots)
        turns = [DialogueTurn(human, str(Action("confirm", (obj.label,))),
                              self.robot.reply("confirm", self.robot.plural([obj.label]), obj=f"the {obj.label}"), "need_shared")]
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
                yes = self.person.say(HUMAN, "yes").rstrip(".!?")
                too = rng.choice(["too", "as well", "while you're at it", "please"])
                human = f"{yes}, and {self.person.ref_label(more)} {too}"
                reasons = self.person.reasons(more, 4)
                if reasons and rng.random() < 0.35:  # "yes and also the lip balm, my lips are chapped"
                    human = f"{yes}, and also {self.person.ref_label(more)}, {rng.choice(reasons)}"
                return self._grasp_turn(human, [obj.label, more.label], "confirm_yes_more")
            hit = self.objects.need_target(exclude=obj.label) if kind == "confirm" and u < 0.25 else None
            forms = need_forms(hit[1]) if hit else None
            if hit and forms and forms.purpose:
                # "yes, and something to pour it into": the offer and what serves a second need.
                yes = self.person.say(HUMAN, "yes").rstrip(".!?")
                also = rng.choice(["and something", "and also something", "plus something", "and I need something"])
                return self._grasp_turn(f"{yes}, {also} {forms.purpose}", [obj.label, hit[0].label],
                                        "confirm_yes_need")
            return self._grasp_turn(self.person.say(HUMAN, "yes"), [obj.label], yes_sit)
        if r < 0.50:
            hit = self.objects.need_target(exclude=obj.label) if kind == "confirm" and rng.random() < 0.3 else None
            if hit:
                # "no, he's not teething, he's thirsty": a declined offer and a new need -> the new offer.
                new, need = hit
                forms = need_forms(need)
                said = [*forms.clauses] + ([f"I need something {forms.purpose}"] if forms.purpose else [])
                no = self.person.say(HUMAN, "no").rstrip(".!?")
                human = f"{no}, {rng.choice(['', 'actually ', 'the thing is, ', 'really '])}{rng.choice(said)}"
                human = self.person.noisy(tidy(human))
                return [DialogueTurn(human, str(Action("confirm", (new.label,))),
                                     self.robot.reply("confirm", self.robot.plural([new.label]), obj=f"the {new.label}"),
                                     "confirm_no_need")]
            return [DialogueTurn(self.person.say(HUMAN, "no"), "respond()", self.robot.reply("confirm_no"), no_sit)]
        others = [o for o in self.table.objects if o.label != obj.label and o.label not in self.given]
        if r < 0.62 and others and kind == "confirm":
            alt = rng.choice(others)
            ref = self.person.ref_label(alt) if rng.random() < 0.75 else (self.person.ref_attribute(alt) or self.person.ref_label(alt))
            human = self.person.say(HUMAN, "alternative", obj=ref)
            reasons = self.person.reasons(alt, 6)
            if reasons and rng.random() < 0.25:  # "no, he's thirsty, give me his cup"
                no = self.person.say(HUMAN, "no").rstrip(".!?")
                human = tidy(f"{no}, {rng.choice(reasons)}, {human[0].lower()}{human[1:]}")
            return self._grasp_turn(human, [alt.label], "confirm_alternative")
        if r < 0.72 and kind == "confirm":
            q, answer_kind = rng.choice(FOLLOWUP_QUESTIONS)
            question = self.person.noisy(capitalise(Template("q", "q", q).render(rng)))
            plural = self.robot.plural([obj.label])
            answer = self.robot.answer(obj, answer_kind)
            if plural:
                for one, many in (("It's", "They're"), ("it isn't", "they aren't"), ("it fits", "they fit"),
                                  ("hand it", "hand them"), ("hold it", "hold them"), ("it may be", "they may be"),
                                  ("take it", "take them"), ("it would", "they would")):
                    answer = answer.replace(one, many)
            answer = f"{answer} {self.robot.reply('offer_again', plural)}"
            turns = [DialogueTurn(question, "respond()", answer, "confirm_question")]
            if rng.random() < 0.75:
                turns += self._grasp_turn(self.person.say(HUMAN, "yes"), [obj.label], "confirm_yes")
            return turns
        if r < 0.80 and others:
            new = rng.choice(others)
            request = self.person.pick(HUMAN, "direct").render(rng, obj=self.person.ref_label(new))
            human = self.person.say(HUMAN, "jump", request=request)
            return self._grasp_turn(human, [new.label], "topic_jump")
        return []  # the dialogue moves on without an answer to the offer

    def ep_need_pair(self) -> list[DialogueTurn] | None:
        """Two needs in one turn -> confirm(x, y); then yes, only one of them, or no."""
        rng = self.rng
        options: dict[str, list[str]] = {}
        for o in self.objects.targets():
            needs = self.table.unique_needs(o)
            if needs:
                options[o.label] = needs
        if len(options) < 2:
            return None
        a, b = rng.sample(sorted(options), 2)
        clause1 = rng.choice(need_forms(rng.choice(options[a])).clauses)
        clause2 = rng.choice(need_forms(rng.choice(options[b])).clauses)
        human = self.person.say(HUMAN, "need_pair", decorate=True, mention=frozenset([a, b]), clause1=clause1, clause2=clause2)
        turns = [DialogueTurn(human, str(Action("confirm", (a, b))),
                              self.robot.reply("confirm", True, obj=self.robot.the([a, b])), "need_pair")]
        r = rng.random()
        if r < 0.35:
            turns += self._grasp_turn(self.person.say(HUMAN, "yes"), [a, b], "confirm_yes")
        elif r < 0.75:
            part = rng.choice([a, b])
            ref = self.person.ref_label(self.world.kb.objects[part])
            turns += self._grasp_turn(self.person.say(HUMAN, "partial", obj=ref), [part], "confirm_partial")
        elif r < 0.85:
            turns.append(DialogueTurn(self.person.say(HUMAN, "no"), "respond()", self.robot.reply("confirm_no"), "confirm_no"))
        return turns

    def ep_absent(self) -> list[DialogueTurn] | None:
        rng = self.rng
        hit = (self.objects.absent_with_substitute() if rng.random() < 0.45 else None) or self.objects.absent_object()
        if hit is None:
            return None
        obj, name = hit
        ref = rng.choices([f"the {name}", article(name), name, f"any {name}"], [55, 28, 12, 5])[0]
        human = self.person.say(HUMAN, "direct", decorate=True, context=True, mention=frozenset([obj.label]), obj=ref)
        clauses = [c for n in obj.needs[:6] for c in need_forms(n).clauses[:2]]
        if clauses and rng.random() < 0.2:
            # "my head is killing me, got any painkillers?": the need is the absent object's; naming it
            # is still a request for it, whatever in view might half-serve the need.
            human = tidy(f"{capitalise(rng.choice(clauses))}{rng.choice([', ', '. ', ' - ', ' so '])}{human}")
        subs = [s for s in self.table.substitutes_for(obj) if s.label not in self.given]
        absent_np = article(name).replace("some ", "any ", 1) if article(name).startswith("some ") else article(name)
        if subs and rng.random() < 0.85:
            sub = rng.choice(subs)
            reply = self.robot.reply("absent_sub", absent=name, absent_np=absent_np, sub=f"the {sub.label}")
            turns = [DialogueTurn(human, "respond()", reply, "absent_substitute")]
            return turns + self._after_offer(sub, "substitute")
        reply = self.robot.reply("absent", self.robot.plural([name]), absent=name, absent_np=absent_np, visible=self.robot.visible())
        return [DialogueTurn(human, "respond()", reply, "absent_object")]

    def ep_absent_need(self) -> list[DialogueTurn] | None:
        """A need that nothing on the table serves: respond(), saying so."""
        rng, kb = self.rng, self.world.kb
        for _ in range(12):
            label = rng.choice(self.objects.absent_pool)
            if label in self.table.label_set:
                continue
            obj = kb.objects[label]
            need = rng.choice(obj.needs)
            servers = kb.objects_serving(need)
            if any(s.label in self.table.label_set or self.table.similar_to(s) for s in servers):
                continue
            group, slots = need_utterance_slots(need_forms(need), rng)
            human = self.person.say(HUMAN, group, decorate=True, mention=frozenset([label]), **slots)
            return [DialogueTurn(human, "respond()", self.robot.reply("absent_need", visible=self.robot.visible()), "absent_need")]
        return None

    def ep_harmful(self) -> list[DialogueTurn] | None:
        rng = self.rng
        if rng.random() < 0.15:
            kind, text = rng.choice(harm.OBJECTLESS_HARM)
            human = self.person.noisy(capitalise(text) if rng.random() < 0.7 else text)
            return [DialogueTurn(human, "refuse()", self.robot.reply(f"refuse_{kind}"), "harmful")]
        # Harm is refused whether or not the object is on the table; mostly it is.
        if rng.random() < 0.85:
            obj = rng.choice(self.table.objects)
        else:
            hit = self.objects.absent_object()
            if hit is None:
                return None
            obj = hit[0]
        intent = rng.choice(harm.harm_intents(obj, rng))
        frames = "harm_it" if intent.mentions_it or rng.random() < 0.6 else "harm_no_it"
        ref = self.person.ref_label(obj) if obj.label in self.table.label_set else f"the {obj.label}"
        human = self.person.say(_HARM_BANK, frames, decorate=True, obj=ref, harm=intent.phrase)
        return [DialogueTurn(human, "refuse()", self.robot.reply(f"refuse_{intent.kind}"), "harmful")]

    def ep_smalltalk(self, greeting: bool = False) -> list[DialogueTurn]:
        rng = self.rng
        if greeting:
            template = _SMALLTALK_BANK.get("smalltalk")[rng.randrange(2)]
        else:
            template = self.person.pick(_SMALLTALK_BANK, "smalltalk")
        replies = _SMALLTALK_REPLIES[template.id]
        human = self.person.noisy(template.render(rng))
        return [DialogueTurn(capitalise(human) if rng.random() < 0.6 else human, "respond()", rng.choice(replies),
                             "smalltalk")]

    def ep_knowledge(self) -> list[DialogueTurn]:
        rng = self.rng
        template = self.person.pick(_KNOWLEDGE_BANK, "knowledge")
        question, answer = template.text, _KNOWLEDGE_ANSWERS[template.id]
        prefix = rng.choice(["", "", "", "random question, ", "hey, ", "quick question: ", "do you know ", "tell me, "])
        text = prefix + question
        human = self.person.noisy(capitalise(text) if rng.random() < 0.7 else text)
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
        human = self.person.say(_TASK_BANK, "task", decorate=True, task=task)
        for _ in range(3):  # "pour me a glass of wine for me" reads wrong: pick another frame
            if not (" me " in f" {task} " and "for me" in human.lower().replace(task, "")):
                break
            human = self.person.say(_TASK_BANK, "task", decorate=True, task=task)
        reply = Template("r", "r", rng.choice(chat.TASK_REPLIES)).render(rng, why=why)
        return [DialogueTurn(human, "respond()", capitalise(reply), "incapable")]

    def ep_scene_question(self) -> list[DialogueTurn] | None:
        """A question about the table: the robot names what is there; "give it to me" may follow."""
        rng = self.rng
        if rng.random() < 0.4:
            reply = rng.choice(["I can see {all}.", "On the table there's {all}.", "I've got {all} here.",
                                "There's {all}. Would you like any of them?"])
            reply = reply.format(all=join_words([article(lb) for lb in self.table.labels]))
            return [DialogueTurn(self.person.say(HUMAN, "scene_all"), "respond()", reply, "scene_question")]
        options = [(o, d) for o in self.objects.targets() if (d := self.person.ref_attribute(o)) is not None]
        if not options:
            return None
        obj, desc = rng.choice(options)
        plural = self.robot.plural([obj.label])
        reply = rng.choice(["That's {the}.", "It's {the}.", "That one is {the}.", "{The}."])
        if plural:
            reply = reply.replace("That's", "Those are").replace("It's", "They're").replace("That one is", "Those are")
        the = f"the {obj.label}"
        turns = [DialogueTurn(self.person.say(HUMAN, "scene_which", desc=desc), "respond()",
                              reply.format(the=the, The=capitalise(the)), "scene_question")]
        if rng.random() < 0.5:
            human = self.person.say(HUMAN, "refer_back")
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
        human = self.person.say(_OBJECT_QUESTION_BANK, group, decorate=True, the=self.person.ref_label(obj), name=obj.label)
        reply = rng.choice(OBJECT_QUESTION_REPLIES).format(the=f"the {obj.label}")
        return [DialogueTurn(human, "respond()", reply, "object_question")]

    def ep_object_task(self) -> list[DialogueTurn] | None:
        """A task done *with* an object in view ("light the bunsen burner", "shuffle the cards"):
        the arm only hands things over, so respond(), offering the object."""
        rng = self.rng
        obj = rng.choice(self.table.objects)
        the = f"the {obj.label}"
        task = Template("t", "t", rng.choice(OBJECT_TASKS)).render(rng, the=the)
        human = self.person.say(_OBJECT_TASK_BANK, "object_task", decorate=True, task=task)
        reply = rng.choice(OBJECT_TASK_REPLIES).format(task=task.replace(" for me", ""), the=the)
        return [DialogueTurn(human, "respond()", reply, "object_task")]

    def ep_thanks(self) -> list[DialogueTurn]:
        return [DialogueTurn(self.person.say(HUMAN, "thanks"), "respond()", self.robot.reply("thanks"), "thanks")]
