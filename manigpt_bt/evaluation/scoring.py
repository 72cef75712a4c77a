"""Intent benchmark files (eval-format v1): reading cases, scoring predictions.

A case is one JSON line ``{"id", "category", "scene", "objects", "history", "query", "expect"}``
(see ``eval-format.md``). Two scores, per category and over all cases:

- **strict**: the predicted action and object set equal one accepted answer;
- **intent** (the paper's Table 1 measure): the object set equals an accepted answer's, with
  ``grasp`` and ``confirm`` interchangeable.

Labels are compared case-insensitively and their order is ignored. Answers with ``respond``
or ``refuse`` are scored on the action alone, under both scores, even when they name labels.
A prediction that names an object not in view is counted as *hallucinated*. The reply of a
``grasp`` or ``confirm`` is checked too: it should name each object the action takes and no other
label in view (the reply of ``respond``/``refuse`` may name any label, "no spoon, but a fork").

Every problem with a file is a :class:`~manigpt_bt.errors.DataError` naming ``file:line``.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable
from dataclasses import asdict, dataclass, field
from pathlib import Path

from manigpt_bt.actions import ACTION_NAMES, OBJECT_ACTIONS, parse_action
from manigpt_bt.data.records import json_lines
from manigpt_bt.dialogue import DialogueContext, Turn
from manigpt_bt.errors import DataError, ManiGptError

#: Fields every case must have (``history`` may be left out and means no earlier turns).
REQUIRED_FIELDS: tuple[str, ...] = ("id", "category", "scene", "objects", "query", "expect")

#: The actions that may stand for one another under the intent score.
INTERCHANGEABLE: frozenset[str] = OBJECT_ACTIONS


@dataclass(frozen=True)
class Expectation:
    """One accepted answer: an action name and the labels it is about."""

    action: str
    objects: tuple[str, ...] = ()

    def object_set(self) -> frozenset[str]:
        return frozenset(o.lower() for o in self.objects)


@dataclass
class EvalCase:
    """One benchmark turn: the context the policy sees and the answers accepted for it."""

    id: str
    category: str
    scene: str
    objects: list[str]
    history: list[Turn]
    query: str
    expect: list[Expectation]
    #: ``file:line`` of the case.
    where: str = ""

    def context(self) -> DialogueContext:
        """The :class:`DialogueContext` of this turn (a fresh copy each call)."""
        return DialogueContext(scene=self.scene, objects=list(self.objects),
                               history=list(self.history), query=self.query)


@dataclass
class Prediction:
    """What a policy did on one case; the line format of a predictions file."""

    id: str
    action: str
    objects: list[str]
    response: str = ""
    latency_ms: float = 0.0
    #: The policy's confidence in the action, when it gives one (not part of the line format).
    confidence: float | None = None

    def to_json(self) -> dict:
        d = asdict(self)
        del d["confidence"]
        return d

    def object_set(self) -> frozenset[str]:
        return frozenset(o.lower() for o in self.objects)


# --------------------------------------------------------------------------- reading


def _string_list(value: object, what: str, where: str) -> list[str]:
    if not isinstance(value, list) or not all(isinstance(v, str) and v.strip() for v in value):
        raise DataError(f"{what} must be a list of non-empty strings, got {value!r}", where=where)
    return list(value)


def _parse_expectation(item: object, k: int, objects: list[str], where: str) -> Expectation:
    what = f"expect[{k}]"
    if not isinstance(item, dict) or "action" not in item:
        raise DataError(f"{what} must be an object with 'action' and 'objects', got {item!r}", where=where)
    name = item["action"]
    if not isinstance(name, str):
        raise DataError(f"{what}.action must be a string, got {name!r}", where=where)
    labels = _string_list(item.get("objects", []), f"{what}.objects", where)
    if "(" in name:  # tolerate the action syntax, "grasp(apple)", when no separate labels are given
        try:
            parsed = parse_action(name)
        except DataError as exc:
            raise DataError(f"{what}.action: {exc}", where=where) from None
        if labels and set(map(str.lower, labels)) != parsed.object_set():
            raise DataError(f"{what}: action {name!r} and objects {labels} disagree", where=where)
        name, labels = parsed.name, list(parsed.objects)
    if name not in ACTION_NAMES:
        raise DataError(f"{what}.action {name!r} is not one of {', '.join(ACTION_NAMES)}", where=where)
    if name in OBJECT_ACTIONS and not labels:
        raise DataError(f"{what}: {name} needs at least one object", where=where)
    visible = {o.lower() for o in objects}
    for label in labels:
        if label.lower() not in visible:
            raise DataError(f"{what} names {label!r}, which is not in objects: {', '.join(objects)}", where=where)
    return Expectation(name, tuple(labels))


def _parse_history(value: object, objects: list[str], where: str) -> list[Turn]:
    if not isinstance(value, list):
        raise DataError(f"history must be a list of {{human, action, ai}} turns, got {value!r}", where=where)
    turns = []
    for i, item in enumerate(value):
        if not isinstance(item, dict) or not isinstance(item.get("human"), str) \
                or not isinstance(item.get("action"), str):
            raise DataError(f"history[{i}] must be an object with 'human', 'action' and 'ai' strings, "
                            f"got {item!r}", where=where)
        try:
            action = parse_action(item["action"], objects)
        except DataError as exc:
            raise DataError(f"history[{i}]: {exc}", where=where) from None
        turns.append(Turn(item["human"], str(action), str(item.get("ai", "")), str(item.get("outcome", "done"))))
    return turns


def parse_case(record: object, where: str) -> EvalCase:
    """One case from a decoded JSON line; ``where`` (``file:line``) goes into every error."""
    if not isinstance(record, dict):
        raise DataError(f"expected a JSON object, got {type(record).__name__}", where=where)
    missing = [f for f in REQUIRED_FIELDS if f not in record]
    if missing:
        raise DataError(f"missing field{'s' if len(missing) > 1 else ''} {', '.join(missing)}", where=where)
    for key in ("id", "category", "scene", "query"):
        if not isinstance(record[key], str):
            raise DataError(f"{key} must be a string, got {record[key]!r}", where=where)
    objects = _string_list(record["objects"], "objects", where)
    expect = record["expect"]
    if not isinstance(expect, list) or not expect:
        raise DataError("expect must be a non-empty list of accepted answers", where=where)
    return EvalCase(
        id=record["id"], category=record["category"], scene=record["scene"], objects=objects,
        history=_parse_history(record.get("history", []), objects, where), query=record["query"],
        expect=[_parse_expectation(item, k, objects, where) for k, item in enumerate(expect)], where=where)


def load_cases(path: str | Path) -> list[EvalCase]:
    """All cases of an eval-format JSONL file (blank lines skipped, ids unique)."""
    path = Path(path)
    cases: list[EvalCase] = []
    seen: dict[str, str] = {}
    for where, record in json_lines(path):
        case = parse_case(record, where)
        if case.id in seen:
            raise DataError(f"duplicate id {case.id!r} (first at {seen[case.id]})", where=where)
        seen[case.id] = where
        cases.append(case)
    if not cases:
        raise DataError(f"{path} holds no cases")
    return cases


def load_predictions(path: str | Path) -> list[Prediction]:
    """Predictions written by ``eval intents --out``, one JSON object per line."""
    out = []
    for where, record in json_lines(Path(path)):
        if not isinstance(record, dict) or not {"id", "action", "objects"} <= set(record):
            raise DataError("a prediction needs 'id', 'action' and 'objects'", where=where)
        out.append(Prediction(str(record["id"]), str(record["action"]), list(record["objects"]),
                              str(record.get("response", "")), float(record.get("latency_ms", 0.0))))
    return out


def write_predictions(path: str | Path, predictions: Iterable[Prediction]) -> None:
    """One JSON object per line: ``{"id", "action", "objects", "response", "latency_ms"}``."""
    try:
        with open(path, "w", encoding="utf-8") as fh:
            for p in predictions:
                fh.write(json.dumps(p.to_json(), ensure_ascii=False) + "\n")
    except OSError as exc:
        raise ManiGptError(f"cannot write predictions to {path}: {exc}") from None


# --------------------------------------------------------------------------- scoring


def strict_correct(pred: Prediction, expect: Iterable[Expectation]) -> bool:
    """The action and object set equal one accepted answer (``respond``/``refuse``: the action)."""
    for e in expect:
        if pred.action != e.action:
            continue
        if e.action not in OBJECT_ACTIONS or pred.object_set() == e.object_set():
            return True
    return False


def intent_correct(pred: Prediction, expect: Iterable[Expectation]) -> bool:
    """Table 1's measure: the object set of one accepted answer, ``grasp`` ≡ ``confirm``."""
    for e in expect:
        if e.action in INTERCHANGEABLE:
            if pred.action in INTERCHANGEABLE and pred.object_set() == e.object_set():
                return True
        elif pred.action == e.action:
            return True
    return False


def expected_calibration_error(confidences: list[float], correct: list[bool], bins: int = 10) -> float:
    """ECE: the gap between confidence and accuracy, averaged over equal-width confidence bins."""
    n = len(confidences)
    if n == 0:
        return float("nan")
    total = 0.0
    for k in range(bins):
        lo, hi = k / bins, (k + 1) / bins
        idx = [i for i, c in enumerate(confidences) if (lo < c <= hi) or (k == 0 and c == 0.0)]
        if idx:
            acc = sum(correct[i] for i in idx) / len(idx)
            conf = sum(confidences[i] for i in idx) / len(idx)
            total += len(idx) / n * abs(acc - conf)
    return total


def hallucinated(pred: Prediction, case: EvalCase) -> bool:
    """The prediction names an object that is not in view, or an action that does not exist."""
    visible = {o.lower() for o in case.objects}
    return pred.action not in ACTION_NAMES or not pred.object_set() <= visible


def _label_pattern(label: str) -> re.Pattern[str]:
    """``label`` as whole words, plural endings allowed ("the apples" names *apple*)."""
    return re.compile(r"\b" + re.escape(label.lower()) + r"(?:s|es)?\b")


def reply_agrees(pred: Prediction, case: EvalCase) -> bool | None:
    """Whether a ``grasp``/``confirm`` reply names exactly the action's objects among the labels in view.

    None when there is nothing to check: another action, or no reply. A label that is part of a
    chosen one ("mug" in "coffee mug") does not count as named.
    """
    if pred.action not in OBJECT_ACTIONS or not pred.response.strip():
        return None
    text = pred.response.lower()
    chosen = {o.lower() for o in pred.objects}
    for label in sorted(chosen, key=len, reverse=True):
        text, found = _label_pattern(label).subn(" \x00 ", text)
        if not found:
            return False
    return not any(_label_pattern(o).search(text) for o in {o.lower() for o in case.objects} - chosen)


@dataclass
class ReplyScore:
    """Replies of ``grasp``/``confirm`` predictions checked by :func:`reply_agrees`."""

    n: int = 0
    agree: int = 0

    def add(self, verdict: bool | None) -> None:
        if verdict is not None:
            self.n += 1
            self.agree += verdict

    def to_json(self) -> dict:
        return {"n": self.n, "agree": round(self.agree / self.n, 4) if self.n else None}


@dataclass
class Score:
    """Counts for one group of cases; rates are fractions in [0, 1]."""

    n: int = 0
    strict: int = 0
    intent: int = 0
    hallucinated: int = 0

    def add(self, strict: bool, intent: bool, halluc: bool) -> None:
        self.n += 1
        self.strict += strict
        self.intent += intent
        self.hallucinated += halluc

    @property
    def strict_rate(self) -> float:
        return self.strict / self.n if self.n else 0.0

    @property
    def intent_rate(self) -> float:
        return self.intent / self.n if self.n else 0.0

    def to_json(self) -> dict:
        return {"n": self.n, "strict": round(self.strict_rate, 4), "intent": round(self.intent_rate, 4),
                "hallucinated": self.hallucinated}


@dataclass
class Report:
    """Scores per category (in order of first appearance) and overall, with per-case verdicts."""

    categories: dict[str, Score] = field(default_factory=dict)
    overall: Score = field(default_factory=Score)
    #: ``id -> (strict, intent, hallucinated)``
    verdicts: dict[str, tuple[bool, bool, bool]] = field(default_factory=dict)
    replies: ReplyScore = field(default_factory=ReplyScore)

    def to_json(self) -> dict:
        return {"categories": {k: v.to_json() for k, v in self.categories.items()},
                "overall": self.overall.to_json(), "replies": self.replies.to_json()}


def score(cases: list[EvalCase], predictions: Iterable[Prediction]) -> Report:
    """Score ``predictions`` against ``cases``; every case needs exactly one prediction."""
    by_id: dict[str, Prediction] = {}
    for p in predictions:
        if p.id in by_id:
            raise DataError(f"two predictions for case {p.id!r}")
        by_id[p.id] = p
    missing = [c.id for c in cases if c.id not in by_id]
    if missing:
        raise DataError(f"no prediction for {len(missing)} case(s): {', '.join(missing[:5])}"
                        f"{' …' if len(missing) > 5 else ''}")
    report = Report()
    for case in cases:
        pred = by_id[case.id]
        verdict = (strict_correct(pred, case.expect), intent_correct(pred, case.expect), hallucinated(pred, case))
        report.verdicts[case.id] = verdict
        report.categories.setdefault(case.category, Score()).add(*verdict)
        report.overall.add(*verdict)
        report.replies.add(reply_agrees(pred, case))
    return report


def format_report(report: Report, title: str = "") -> str:
    """A plain-text table: one row per category, then the overall row."""
    rows = [(name, s) for name, s in report.categories.items()] + [("overall", report.overall)]
    width = max(8, *(len(name) for name, _ in rows))
    lines = [title] if title else []
    lines.append(f"{'category':<{width}}  {'strict':>7}  {'intent':>7}  {'n':>5}  {'halluc.':>7}")
    for name, s in rows:
        lines.append(f"{name:<{width}}  {s.strict_rate:>7.1%}  {s.intent_rate:>7.1%}  {s.n:>5}  {s.hallucinated:>7}")
    r = report.replies
    if r.n:
        lines.append(f"grasp/confirm replies naming exactly the action's objects: {r.agree}/{r.n} ({r.agree / r.n:.1%})")
    return "\n".join(lines)
