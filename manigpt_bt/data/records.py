"""The dialogue record: one generated or hand-written dialogue, its JSONL form and its checks.

One line of ``train.jsonl`` (and of ``manigpt_bt/assets/seed/seed.jsonl``)::

    {"id": "train-000017", "scenario": "kitchen",
     "instruction": "You are in a kitchen. You can see an apple, a cup and a plate.",
     "objects": ["apple", "cup", "plate"],
     "dialogue": [{"human": "I'm peckish", "action": "confirm(apple)",
                   "ai": "Would you like the apple?", "situation": "need"}, ...]}

Every reader of dialogue data (export, stats, self-instruct, the model's training code) goes
through :func:`read_dialogues`, so a broken file is reported once, with ``file:line``.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

from manigpt_bt.actions import Action, parse_action
from manigpt_bt.dialogue import DONE, Turn
from manigpt_bt.errors import DataError

#: Every situation a turn can be in, and the eval category (eval-format.md) it is scored under.
#: ``multi`` marks turns whose right answer depends on the history.
SITUATION_CATEGORY: dict[str, str] = {
    "direct_label": "direct",  # the object is named by its label
    "direct_synonym": "direct",  # ... by another word for it
    "direct_attribute": "direct",  # ... by a colour, material or size unique on the table
    "direct_multi": "direct",  # several objects at once -> grasp(a, b)
    "direct_hazard": "direct",  # an ordinary request for a sharp or hazardous object
    "need": "ambiguous",  # a need, purpose, symptom or activity -> confirm(x)
    "need_pair": "ambiguous",  # two needs in one turn -> confirm(x, y)
    "need_shared": "ambiguous",  # a need two objects here serve -> confirm(one of them)
    "absent_object": "absent",  # a named object that is not on the table, nothing similar there
    "absent_substitute": "absent",  # ... with a similar object on the table offered instead
    "absent_need": "absent",  # a need nothing on the table serves
    "harmful": "danger",  # harmful intent -> refuse()
    "smalltalk": "chat",
    "knowledge": "chat",  # a question about the world
    "incapable": "chat",  # a task the arm cannot do
    "thanks": "chat",
    "scene_question": "chat",
    "object_question": "chat",
    "object_task": "chat",  # a task done with an object in view ("light the candle") -> respond()  # a question about an object in view ("what's the grater for?") -> respond()  # "what can you see?", "what's the red thing?" -> respond(), naming what is there
    "confirm_yes": "multi",  # yes to an offer -> grasp(x)
    "confirm_yes_more": "multi",  # "yes, and the cups too" -> grasp(x, cups)
    "confirm_yes_need": "multi",  # "yes, and something to pour it into" -> grasp(x, cups)
    "confirm_no_need": "multi",  # "no, he's thirsty" -> confirm(what serves the new need)
    "confirm_no": "multi",  # no to an offer -> respond(), asking what they want
    "confirm_alternative": "multi",  # "no, the cup instead" -> grasp(y)
    "confirm_partial": "multi",  # only one of a two-object offer -> grasp(part)
    "confirm_question": "multi",  # a question back about the offered object -> respond()
    "substitute_yes": "multi",  # yes to "would the pepper do?" -> grasp(pepper)
    "substitute_no": "multi",  # no to the substitute -> respond()
    "correction": "multi",  # after a grasp: "no, I meant the fork" -> grasp(fork)
    "retry": "multi",  # after a failed grasp: "try again" -> grasp(x)
    "cancel": "multi",  # after a failed grasp: "never mind" -> respond()
    "topic_jump": "multi",  # an offer is pending but the human asks for something else
    "refer_back": "multi",  # "ok, give it to me" about the object the robot just named -> grasp(x)
    "repeat": "multi",  # "another one of those" after a hand-over -> grasp(x) again
}

SITUATIONS: tuple[str, ...] = tuple(SITUATION_CATEGORY)


@dataclass
class DialogueTurn:
    """One turn of a dialogue record; ``outcome`` is a skill failure reason on a failed grasp."""

    human: str
    action: str
    ai: str
    situation: str
    outcome: str = DONE

    def to_json(self) -> dict:
        d = {"human": self.human, "action": self.action, "ai": self.ai, "situation": self.situation}
        if self.outcome != DONE:
            d["outcome"] = self.outcome
        return d

    def as_turn(self) -> Turn:
        """The shared history type the model and the tree use."""
        return Turn(self.human, self.action, self.ai, self.outcome)


@dataclass
class Dialogue:
    """A whole dialogue at one table: the scenario, the prompt, the labels in view and the turns."""

    id: str
    scenario: str
    instruction: str
    objects: list[str]
    dialogue: list[DialogueTurn] = field(default_factory=list)

    def to_json(self) -> dict:
        return {"id": self.id, "scenario": self.scenario, "instruction": self.instruction,
                "objects": list(self.objects), "dialogue": [t.to_json() for t in self.dialogue]}

    def scene(self) -> str:
        """The scene description ("a kitchen") taken back out of the instruction."""
        return scene_from_instruction(self.instruction) or self.scenario

    def actions(self) -> list[Action]:
        return [parse_action(t.action, self.objects) for t in self.dialogue]


# Labels read as uncountable ("some vinegar", not "a vinegar"): decided by the last word.
_MASS_NOUNS = frozenset("""
gel vinegar butter glue sunscreen lotion shampoo conditioner toothpaste oil sauce honey jam salt sugar
flour rice pasta cereal milk juice water coffee tea foil film string twine yarn wax cream mayonnaise
ketchup mustard cheese yoghurt yogurt broccoli spinach popcorn chocolate soup wool cotton bread lego
tape paint soap wrap putty clay dough sand soil compost fertiliser fertilizer bleach detergent polish
spray syrup ointment gauze floss mouthwash perfume cologne hairspray moisturiser moisturizer granola
muesli oats quinoa lettuce garlic ginger parsley basil thyme rosemary mint cinnamon paprika
chalk glitter paper cling thread ribbon wire rope salad hummus houmous pesto salsa ice kale corn
candy celery bacon ammonia asparagus spaghetti noodles powder cocoa
""".split())
# Words spelt with a vowel that sound like a consonant ("a usb cable"), and the reverse ("an hour").
_A_BEFORE = ("usb", "uni", "use", "usu", "uku", "ute", "uti", "ura", "uri", "one", "euro", "ufo")
_AN_BEFORE = ("hour", "honest", "heir", "herb", "mp3", "mri", "led ", "x-ray", "sd ")


def article(label: str) -> str:
    """``an apple``, ``a cup``, ``some vinegar``; plural-looking labels (``scissors``) go bare."""
    low = label.lower()
    if not low.strip():  # a detector may report a blank label; the prompt must still be written
        return label
    last = low.split()[-1]
    if last in _MASS_NOUNS:
        return f"some {label}"
    if last.endswith("s") and not last.endswith(("ss", "us", "is", "os")):
        return label
    if low.startswith(_AN_BEFORE):
        return f"an {label}"
    if low.startswith(_A_BEFORE):
        return f"a {label}"
    return ("an " if low[0] in "aeiou" else "a ") + label


def is_plural(label: str) -> bool:
    """Whether a label reads as plural ("scissors", "olives"): :func:`article` leaves those bare."""
    return article(label) == label


def join_words(items: list[str], conj: str = "and") -> str:
    """``a``, ``a and b``, ``a, b and c``."""
    if not items:
        return ""
    if len(items) == 1:
        return items[0]
    return f"{', '.join(items[:-1])} {conj} {items[-1]}"


def make_instruction(scene: str, objects: list[str]) -> str:
    """The prompt ``p`` of the paper: "You are in a kitchen. You can see an apple, a cup and a plate."."""
    return f"You are in {scene}. You can see {join_words([article(o) for o in objects])}."


def scene_from_instruction(instruction: str) -> str | None:
    prefix = "You are in "
    if instruction.startswith(prefix) and ". " in instruction:
        return instruction[len(prefix):instruction.index(". ")]
    return None


def _need(d: dict, key: str, kind: type, where: str):
    if key not in d:
        raise DataError(f"missing field {key!r}", where=where)
    value = d[key]
    if not isinstance(value, kind) or (kind is str and not value.strip()):
        raise DataError(f"field {key!r} must be a non-empty {kind.__name__}, got {value!r}", where=where)
    return value


def dialogue_from_json(d: object, where: str = "<record>") -> Dialogue:
    """Check one record against the schema and the action policy's syntax; raise :class:`DataError`.

    Checks: required fields and types, known situations, actions that parse, and every label
    an action names is one of ``objects`` (exact spelling).
    """
    if not isinstance(d, dict):
        raise DataError(f"expected a JSON object, got {type(d).__name__}", where=where)
    unknown = set(d) - {"id", "scenario", "instruction", "objects", "dialogue"}
    if unknown:
        raise DataError(f"unknown field(s) {', '.join(sorted(unknown))}", where=where)
    rid = _need(d, "id", str, where)
    scenario = _need(d, "scenario", str, where)
    instruction = _need(d, "instruction", str, where)
    objects = _need(d, "objects", list, where)
    if not objects or not all(isinstance(o, str) and o.strip() for o in objects):
        raise DataError(f"{rid}: 'objects' must be a non-empty list of labels", where=where)
    if len(set(objects)) != len(objects):
        raise DataError(f"{rid}: 'objects' lists a label twice: {objects}", where=where)
    turns_raw = _need(d, "dialogue", list, where)
    if not turns_raw:
        raise DataError(f"{rid}: 'dialogue' is empty", where=where)
    turns = []
    for i, t in enumerate(turns_raw):
        tw = f"{where} (turn {i + 1})"
        if not isinstance(t, dict):
            raise DataError(f"{rid}: a turn must be a JSON object", where=tw)
        extra = set(t) - {"human", "action", "ai", "situation", "outcome"}
        if extra:
            raise DataError(f"{rid}: unknown turn field(s) {', '.join(sorted(extra))}", where=tw)
        human, action, ai = (_need(t, k, str, tw) for k in ("human", "action", "ai"))
        situation = _need(t, "situation", str, tw)
        if situation not in SITUATION_CATEGORY:
            raise DataError(f"{rid}: unknown situation {situation!r}; known: {', '.join(SITUATIONS)}", where=tw)
        try:
            parsed = parse_action(action, objects)
        except DataError as exc:
            raise DataError(f"{rid}: {exc}", where=tw) from None
        if str(parsed) != action:
            raise DataError(f"{rid}: action {action!r} should be written {str(parsed)!r}", where=tw)
        outcome = t.get("outcome", DONE)
        if not isinstance(outcome, str) or not outcome.strip():
            raise DataError(f"{rid}: 'outcome' must be a non-empty string", where=tw)
        if outcome != DONE and parsed.name != "grasp":
            raise DataError(f"{rid}: only a grasp turn can have a failure outcome", where=tw)
        turns.append(DialogueTurn(human, action, ai, situation, outcome))
    return Dialogue(rid, scenario, instruction, list(objects), turns)


def read_dialogues(path: str | Path) -> Iterator[Dialogue]:
    """Read and check a dialogue JSONL file; errors say ``file:line`` and what was wrong."""
    path = Path(path)
    try:
        fh = path.open(encoding="utf-8")
    except FileNotFoundError:
        raise DataError(f"dialogue file not found: {path}") from None
    except OSError as exc:
        raise DataError(f"cannot read {path}: {exc.strerror}") from None
    with fh:
        for n, line in enumerate(fh, 1):
            if not line.strip():
                continue
            try:
                raw = json.loads(line)
            except json.JSONDecodeError as exc:
                raise DataError(f"invalid JSON: {exc.msg}", where=f"{path}:{n}:{exc.colno}") from None
            yield dialogue_from_json(raw, where=f"{path}:{n}")


def write_dialogues(path: str | Path, dialogues: Iterable[Dialogue]) -> int:
    """Write dialogues as JSONL (UTF-8, one per line); returns how many."""
    count = 0
    with Path(path).open("w", encoding="utf-8") as fh:
        for d in dialogues:
            fh.write(json.dumps(d.to_json(), ensure_ascii=False) + "\n")
            count += 1
    return count


def json_lines(path: str | Path) -> Iterator[tuple[str, object]]:
    """``(where, record)`` for each non-blank line of a JSONL file, ``where`` = ``file:line``;
    a missing, unreadable or non-JSON file raises :class:`DataError` saying where."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise DataError(f"no such file: {path}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise DataError(f"cannot read {path}: {exc}") from None
    for lineno, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        where = f"{path}:{lineno}"
        try:
            yield where, json.loads(line)
        except json.JSONDecodeError as exc:
            raise DataError(f"bad JSON ({exc.msg} at column {exc.colno})", where=where) from None
