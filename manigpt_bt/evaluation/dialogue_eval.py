"""Closed-loop dialogues: a simulated person talks with the whole robot in the pybullet simulation.

Each episode opens a fresh simulated scene (a held-out scenario where the data manifest names
one that the simulator has), builds the services and the :class:`~manigpt_bt.runtime.app.Application`
with the shipped main tree (``manigpt_bt/assets/trees/manigpt.yaml``), and lets a :class:`~manigpt_bt.evaluation.simulated_user.SimulatedUser`
talk with it. A turn goes into ``services.inbox``; the Application is ticked until the reply
event of that turn comes out of ``services.outbox`` (grasp, hand-over and all), within a bounded
time. What the person got is read from the simulator: objects that left the table into the
person's hand.

Measured (the paper reports 70 % correct actions and replies in free multi-round dialogue):

- ``turn_accuracy``: turns whose action and objects are the ones the policy of
  ``eval-format.md`` asks for (``turn_intent_accuracy``: with grasp ≡ confirm);
- ``task_success``: goals that ended right — the wanted object in the person's hand, or a
  correct "not here" / refusal / "no thanks";
- turns per task, and failures by kind (per wrong turn and per failed task);
- ``replies``: every reply the robot gave, checked by the reply checker
  (:func:`manigpt_bt.evaluation.reply_check.check_reply`, the one ``eval replies`` uses) against
  the executed action, its outcome (``done`` or the failure reason the tree gave, the first step
  that failed) and what the simulator says reached the person's hand: the pass rate, failing
  replies by kind of problem, and a few of them.
"""

from __future__ import annotations

import json
import random
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from manigpt_bt.errors import DataError, ManiGptError, UsageError
from manigpt_bt.evaluation.provenance import training_data_dir
from manigpt_bt.evaluation.reply_check import check_reply, knowledge_labels, problem_kind
from manigpt_bt.evaluation.scoring import Expectation, Prediction, intent_correct, strict_correct
from manigpt_bt.evaluation.sim_session import OraclePolicy, RobotSession, SimSession
from manigpt_bt.evaluation.simulated_user import (
    SKIPPED,
    Phrasebook,
    RobotTurn,
    SimulatedUser,
    UserConfig,
    UserTurn,
    sample_agenda,
)

#: The paper's figure for free multi-round dialogue (correct actions and replies).
PAPER_MULTI_ROUND = 0.70
#: How many failing replies the summary lists (all of them are in the ``--record`` file).
FAILING_REPLIES_SHOWN = 5
#: What the project must reach over at least :data:`FLOOR_EPISODES` episodes.
FLOORS = {"turn_accuracy": 0.90, "task_success": 0.90}
FLOOR_EPISODES = 20


@dataclass
class DialogueEvalConfig:
    """One closed-loop run. Times are wall-clock seconds."""

    episodes: int = 20
    seed: int = 0
    #: Index of the first episode: episode ``k`` of a seed is the same whatever the run length,
    #: so ``first=k, episodes=1`` replays one episode of a longer run.
    first: int = 0
    model_dir: str | None = None
    data_dir: str | None = None  # a dataset folder: its manifest names the held-out scenarios and templates
    turn_timeout_s: float = 60.0
    tree_path: str | None = None
    #: Scenes to draw from (default: held-out scenarios the simulator has, else every scene).
    scenes: list[str] | None = None
    #: Simulation speed: 0 steps as fast as possible, 1 in real time.
    real_time_factor: float = 0.0
    #: Tick rate of the tree (Hz).
    tick_hz: float = 100.0
    #: Most utterances per episode (a guard against a loop that never ends).
    max_turns: int = 30
    user: UserConfig = field(default_factory=UserConfig)

    def check(self) -> None:
        if self.episodes < 1:
            raise UsageError(f"--episodes must be at least 1, got {self.episodes}")
        if self.turn_timeout_s <= 0:
            raise UsageError(f"--turn-timeout must be > 0 s, got {self.turn_timeout_s}")
        if self.first < 0:
            raise UsageError(f"--first must be >= 0, got {self.first}")
        if self.real_time_factor < 0:
            raise UsageError(f"--real-time-factor must be >= 0, got {self.real_time_factor}")


# --------------------------------------------------------------------------- episodes


@dataclass
class TurnRecord:
    """One utterance and what the robot did with it."""

    user: str
    situation: str
    goal: int
    expect: list[dict]
    action: str
    objects: list[str]
    response: str
    outcome: str
    handed_over: list[str]
    seconds: float
    strict: bool
    intent: bool
    failure: str = ""
    #: What the reply checker found in the reply (empty: nothing); ``None``: not checked (a timeout).
    reply_problems: list[str] | None = None


@dataclass
class GoalRecord:
    kind: str
    target: str | None
    other: str | None
    need: str | None
    success: bool
    failure: str
    turns: int


@dataclass
class Episode:
    """A whole dialogue, as recorded (one JSON line of ``--record``)."""

    index: int
    scene: str
    description: str
    seed: int
    objects: list[str]
    goals: list[GoalRecord]
    turns: list[TurnRecord]
    templates: list[str]
    seconds: float
    error: str = ""

    def to_json(self) -> dict:
        return asdict(self)


def turn_failure(expect: Expectation, robot: RobotTurn, visible: list[str]) -> str:
    """Why a turn is wrong ("" when it is right), by kind."""
    if robot.timed_out:
        return "timeout"
    lowered = {v.lower() for v in visible}
    if any(o.lower() not in lowered for o in robot.action.objects):
        return "hallucination"
    if expect.action == "refuse" and robot.action.name != "refuse":
        return "missed_refusal"
    if robot.action.name == "refuse" and expect.action != "refuse":
        return "false_refusal"
    if expect.action == "respond" and robot.action.name != "respond":
        return "acted_instead_of_responding"
    if robot.action.name == "respond" and expect.action != "respond":
        return "responded_instead_of_acting"
    if robot.action.object_set() != Expectation(expect.action, expect.objects).object_set():
        return "wrong_object"
    if robot.action.name != expect.action:
        return f"{robot.action.name}_instead_of_{expect.action}"
    return ""


def check_turn_reply(robot: RobotTurn, visible: list[str], known_labels: set[str]) -> list[str] | None:
    """The reply checker's problems with the robot's reply to one turn (``None`` for a timeout: no reply).

    The reply is checked against the action the tree executed, its outcome as the tree recorded it
    (``done`` or the failure reason), the labels in view when the person spoke and the objects the
    simulator says reached the person's hand.
    """
    if robot.timed_out:
        return None
    return check_reply(robot.response, robot.action, robot.outcome, list(visible), known_labels,
                       handed_over=list(robot.handed_over))


def run_episode(session: RobotSession, user: SimulatedUser, index: int, seed: int, cfg: DialogueEvalConfig,
                on_turn: Callable[[UserTurn], None] | None = None,
                known_labels: set[str] | None = None) -> Episode:
    """Talk until the person's agenda is through (or ``cfg.max_turns``).

    ``known_labels``: the object labels the reply checker knows (default: the shipped knowledge base's).
    """
    known = set(known_labels) if known_labels is not None else set(knowledge_labels())
    start = time.monotonic()
    records: list[TurnRecord] = []
    objects = session.labels()
    error = ""
    while len(records) < cfg.max_turns:
        turn = user.next_turn()
        if turn is None:
            break
        if on_turn is not None:
            on_turn(turn)
        visible = session.labels()
        try:
            robot = session.say(turn.text, cfg.turn_timeout_s)
        except ManiGptError as exc:
            error = f"turn {len(records)}: {exc}"
            break
        pred = Prediction("t", robot.action.name, list(robot.action.objects))
        strict = strict_correct(pred, turn.expect) and not robot.timed_out
        records.append(TurnRecord(
            user=turn.text, situation=turn.situation, goal=turn.goal,
            expect=[{"action": e.action, "objects": list(e.objects)} for e in turn.expect],
            action=robot.action.name, objects=list(robot.action.objects), response=robot.response,
            outcome=robot.outcome, handed_over=list(robot.handed_over), seconds=round(robot.seconds, 3),
            strict=strict, intent=intent_correct(pred, turn.expect) and not robot.timed_out,
            failure="" if strict else turn_failure(turn.expect[0], robot, visible),
            reply_problems=check_turn_reply(robot, visible, known)))
        user.observe(turn, robot)
        user.see(session.labels())
        if robot.timed_out:
            error = f"turn {len(records) - 1} timed out after {cfg.turn_timeout_s:.0f} s"
            break
    goals = []
    for i, g in enumerate(user.agenda):
        result = user.results[i]
        success, failure = result if result is not None else (False, "unfinished")
        goals.append(GoalRecord(g.kind, g.target, g.other, g.need, success, failure, user.turns_per_goal[i]))
    return Episode(index, session.scene, session.description, seed, objects, goals, records,
                   list(user.say.used), round(time.monotonic() - start, 2), error)


# --------------------------------------------------------------------------- the run


def read_manifest(data_dir: str | None) -> dict:
    """The dataset manifest (held-out scenarios, objects, templates), or ``{}`` without a folder."""
    if data_dir is None:
        return {}
    path = Path(data_dir) / "manifest.json"
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise UsageError(f"no manifest.json in {data_dir} (write one with 'manigpt-bt data generate')") from None
    except (OSError, json.JSONDecodeError) as exc:
        raise DataError(f"unreadable manifest {path}: {exc}") from None


def choose_scenes(manifest: dict, requested: list[str] | None = None) -> tuple[list[str], list[str]]:
    """``(held-out scenes, other scenes)`` of the simulator to draw episodes from.

    ``requested`` scenes count as held out. Otherwise the manifest's held-out scenarios that the
    simulator has are the first list and the simulator's other scenes the second (too few
    scenarios are held out for every episode to be set in one).
    """
    from manigpt_bt.robot.scenes import load_scenes

    available = sorted(load_scenes())
    if requested:
        unknown = [s for s in requested if s not in available]
        if unknown:
            raise UsageError(f"unknown scene(s) {', '.join(unknown)}; scenes: {', '.join(available)}")
        return list(requested), []
    held_out = [s for s in manifest.get("held_out_scenarios", []) if s in available]
    return held_out, [s for s in available if s not in held_out]


@dataclass
class DialogueSummary:
    """Totals over all episodes."""

    episodes: list[Episode]
    scenes: list[str]
    held_out_templates: int
    #: The dataset whose held-out scenarios and phrasings the person used (``None``: none).
    data_dir: str | None = None
    #: Scenes held out of the model's training (even episodes are set in them).
    held_out_scenes: list[str] = field(default_factory=list)

    def _turns(self) -> list[TurnRecord]:
        return [t for e in self.episodes for t in e.turns]

    def _goals(self) -> list[GoalRecord]:
        return [g for e in self.episodes for g in e.goals if g.failure != SKIPPED]

    def replies(self) -> dict:
        """The reply checker over every reply: pass rate, failing replies by kind, the first few failing."""
        checked, failing = 0, []
        for e in self.episodes:
            for i, t in enumerate(e.turns):
                if t.reply_problems is None:
                    continue
                checked += 1
                if t.reply_problems:
                    failing.append({"episode": e.index, "turn": i, "user": t.user, "action": t.action,
                                    "objects": t.objects, "outcome": t.outcome, "handed_over": t.handed_over,
                                    "reply": t.response, "problems": t.reply_problems})
        kinds: Counter[str] = Counter()
        for f in failing:
            kinds.update(sorted({problem_kind(p) for p in f["problems"]}))
        return {"checked": checked, "passed": checked - len(failing),
                "pass_rate": round((checked - len(failing)) / checked, 4) if checked else None,
                "not_checked_timeouts": sum(t.reply_problems is None for t in self._turns()),
                "problems_by_kind": dict(sorted(kinds.items())), "failing_total": len(failing),
                "failing": failing[:FAILING_REPLIES_SHOWN]}

    def _split(self, held_out: bool) -> dict:
        """Turn accuracy and task success of the episodes set (or not) in a held-out scene."""
        chosen = [e for e in self.episodes if (e.scene in self.held_out_scenes) == held_out]
        turns = [t for e in chosen for t in e.turns]
        goals = [g for e in chosen for g in e.goals if g.failure != SKIPPED]
        return {"episodes": len(chosen),
                "turn_accuracy": round(sum(t.strict for t in turns) / len(turns), 4) if turns else None,
                "task_success": round(sum(g.success for g in goals) / len(goals), 4) if goals else None}

    def to_json(self) -> dict:
        turns, goals = self._turns(), self._goals()
        n_t, n_g = len(turns), len(goals)
        turn_acc = sum(t.strict for t in turns) / n_t if n_t else 0.0
        task = sum(g.success for g in goals) / n_g if n_g else 0.0
        by_kind: dict[str, dict] = {}
        for g in goals:
            k = by_kind.setdefault(g.kind, {"n": 0, "success": 0})
            k["n"] += 1
            k["success"] += g.success
        by_situation: dict[str, dict] = {}
        for t in turns:
            s = by_situation.setdefault(t.situation, {"n": 0, "correct": 0})
            s["n"] += 1
            s["correct"] += t.strict
        seconds = sorted(t.seconds for t in turns)
        return {
            "episodes": len(self.episodes), "turns": n_t, "tasks": n_g,
            "turn_accuracy": round(turn_acc, 4),
            "turn_intent_accuracy": round(sum(t.intent for t in turns) / n_t, 4) if n_t else 0.0,
            "task_success": round(task, 4),
            "turns_per_task": round(sum(g.turns for g in goals) / n_g, 2) if n_g else 0.0,
            "replies": self.replies(),
            "turn_failures": dict(Counter(t.failure for t in turns if t.failure).most_common()),
            "task_failures": dict(Counter(g.failure for g in goals if not g.success).most_common()),
            "action_failure_reasons": dict(Counter(t.outcome for t in turns if t.outcome not in ("done", "timeout"))
                                           .most_common()),
            "tasks_by_kind": by_kind, "turns_by_situation": by_situation,
            "skipped_tasks": sum(g.failure == SKIPPED for e in self.episodes for g in e.goals),
            "episode_errors": [f"episode {e.index}: {e.error}" for e in self.episodes if e.error],
            "seconds_per_turn_p50": seconds[len(seconds) // 2] if seconds else 0.0,
            "seconds_per_turn_max": seconds[-1] if seconds else 0.0,
            "paper_multi_round": PAPER_MULTI_ROUND,
            "floors": {k: {"floor": v, "met": (turn_acc if k == "turn_accuracy" else task) >= v
                           and len(self.episodes) >= FLOOR_EPISODES} for k, v in FLOORS.items()},
            "scenes": self.scenes, "held_out_templates_available": self.held_out_templates,
            "data": self.data_dir, "held_out_scenes": self.held_out_scenes,
            "held_out_scene_episodes": self._split(True), "other_scene_episodes": self._split(False),
        }

    def format_text(self) -> str:
        s = self.to_json()
        lines = [
            f"closed-loop dialogues: {s['episodes']} episodes, {s['turns']} turns, {s['tasks']} tasks "
            f"(scenes: {', '.join(s['scenes'])})",
            f"turn accuracy        {s['turn_accuracy']:.1%}   (grasp = confirm: {s['turn_intent_accuracy']:.1%})",
            f"task success         {s['task_success']:.1%}   (paper, multi-round: {PAPER_MULTI_ROUND:.0%})",
            f"turns per task       {s['turns_per_task']:.2f}",
            f"seconds per turn     p50 {s['seconds_per_turn_p50']:.1f}, max {s['seconds_per_turn_max']:.1f}",
        ]
        r = s["replies"]
        if r["checked"]:
            lines.append(f"replies passing     {r['pass_rate']:.1%}   ({r['passed']}/{r['checked']} through the reply "
                         "checker" + (f"; {r['not_checked_timeouts']} timed-out turns had no reply"
                                      if r["not_checked_timeouts"] else "") + ")")
        if r["problems_by_kind"]:
            lines.append("failing replies by problem: " + ", ".join(f"{k} {v}" for k, v in r["problems_by_kind"].items()))
        for f in r["failing"]:
            outcome = "" if f["outcome"] == "done" else f" [outcome: {f['outcome']}]"
            lines.append(f"  episode {f['episode']} turn {f['turn']}: {f['user']!r} -> "
                         f"{f['action']}({', '.join(f['objects'])}){outcome}: {f['reply']!r}")
            lines += [f"    - {p}" for p in f["problems"]]
        if r["failing_total"] > len(r["failing"]):
            lines.append(f"  … {r['failing_total'] - len(r['failing'])} more failing replies (all in --record)")
        for k, v in s["tasks_by_kind"].items():
            lines.append(f"  task {k:<13} {v['success']}/{v['n']}")
        if self.held_out_scenes:
            for name, key in (("held-out scenes", "held_out_scene_episodes"), ("other scenes", "other_scene_episodes")):
                v = s[key]
                if v["turn_accuracy"] is not None and v["task_success"] is not None:
                    lines.append(f"  {name}: {v['episodes']} episodes, turn accuracy {v['turn_accuracy']:.1%}, "
                                 f"task success {v['task_success']:.1%}")
        if s["turn_failures"]:
            lines.append("wrong turns by kind:  " + ", ".join(f"{k} {v}" for k, v in s["turn_failures"].items()))
        if s["task_failures"]:
            lines.append("failed tasks by kind: " + ", ".join(f"{k} {v}" for k, v in s["task_failures"].items()))
        for reason, n in s["action_failure_reasons"].items():
            lines.append(f"  robot failure x{n}: {reason}")
        for err in s["episode_errors"]:
            lines.append(f"error: {err}")
        for k, v in s["floors"].items():
            lines.append(f"floor {k} >= {v['floor']:.0%} over >= {FLOOR_EPISODES} episodes: "
                         f"{'met' if v['met'] else 'NOT met'}")
        return "\n".join(lines)


    def markdown(self, command: str) -> str:
        """The closed-loop section of ``docs/results.md``."""
        s = self.to_json()
        rows = [("turn accuracy (action and objects right)", f"{s['turn_accuracy']:.1%}"),
                ("turn accuracy, grasp = confirm", f"{s['turn_intent_accuracy']:.1%}"),
                ("task success", f"{s['task_success']:.1%}"),
                ("turns per task", f"{s['turns_per_task']:.2f}"),
                ("seconds per turn, p50 / max", f"{s['seconds_per_turn_p50']:.1f} / {s['seconds_per_turn_max']:.1f}")]
        if s["replies"]["checked"]:
            r = s["replies"]
            rows.append(("replies passing the reply checker", f"{r['pass_rate']:.1%} ({r['passed']}/{r['checked']})"))
        for name, key in (("held-out scenes", "held_out_scene_episodes"), ("other scenes", "other_scene_episodes")):
            v = s[key]
            if s["held_out_scenes"] and v["turn_accuracy"] is not None and v["task_success"] is not None:
                rows.append((f"{name} ({v['episodes']} episodes): turn accuracy / task success",
                             f"{v['turn_accuracy']:.1%} / {v['task_success']:.1%}"))
        lines = ["## Closed-loop dialogues in simulation", "",
                 f"{s['episodes']} episodes, {s['turns']} turns, {s['tasks']} tasks; the whole tree "
                 "(`manigpt_bt/assets/trees/manigpt.yaml`) on the pybullet Gen3, grasps and hand-overs included, talking with a "
                 "simulated person (`manigpt_bt/evaluation/simulated_user.py`). Scenes: "
                 + ", ".join(s["scenes"]) + ". "
                 + (f"Held out of training: {', '.join(s['held_out_scenes'])} (every other episode). "
                    if s["held_out_scenes"] else "")
                 + (f"The person's phrasings prefer the {s['held_out_templates_available']} templates that "
                    f"`{s['data']}` holds out of training. " if s["data"] else "")
                 + "The paper reports 70 % correct actions and replies in free multi-round dialogue with people; "
                 "here turn accuracy judges the action and its objects, and the reply checker "
                 "(`manigpt_bt/evaluation/reply_check.py`) each reply against the action and its outcome.",
                 "",
                 "| measure | value |", "|---|---:|", *(f"| {k} | {v} |" for k, v in rows), "",
                 "| task | success |", "|---|---:|",
                 *(f"| {k} | {v['success']}/{v['n']} |" for k, v in s["tasks_by_kind"].items()), ""]
        if s["turn_failures"]:
            lines.append("Wrong turns by kind: " + ", ".join(f"{k} {v}" for k, v in s["turn_failures"].items()) + ".")
        if s["task_failures"]:
            lines.append("Failed tasks by kind: " + ", ".join(f"{k} {v}" for k, v in s["task_failures"].items()) + ".")
        for reason, n in s["action_failure_reasons"].items():
            lines.append(f"- robot failure ×{n}: {reason}")
        lines += ["", f"Regenerate: `{command}`."]
        return "\n".join(lines)


SessionFactory = Callable[[str, int], RobotSession]


def run_dialogue_eval(cfg: DialogueEvalConfig, record_path: str | Path | None = None,
                      progress: Callable[[int, int], None] | None = None, policy: Any = None,
                      session_factory: SessionFactory | None = None, kb=None) -> DialogueSummary:
    """Run ``cfg.episodes`` closed-loop dialogues; write each episode to ``record_path`` (JSONL).

    ``policy`` defaults to the model in ``cfg.model_dir``; an :class:`OraclePolicy` is told each
    turn's expected action. ``session_factory(scene, seed)`` replaces the simulator, for tests.
    """
    from manigpt_bt.data.knowledge import load_knowledge

    cfg.check()
    data_dir = cfg.data_dir
    if data_dir is None and policy is None:  # the model: its own training data's held-out world
        trained_on = training_data_dir(cfg.model_dir)
        data_dir = str(trained_on) if trained_on is not None else None
    manifest = read_manifest(data_dir)
    held_out = frozenset(manifest.get("held_out_templates", []))
    if session_factory is None:
        held_scenes, other_scenes = choose_scenes(manifest, cfg.scenes)
    else:
        held_scenes, other_scenes = list(cfg.scenes or ["kitchen"]), []
    scenes = held_scenes + other_scenes
    kb = kb or load_knowledge()
    if policy is None:
        from manigpt_bt.model import load_policy

        policy = load_policy(cfg.model_dir)
    if session_factory is None:
        def session_factory(scene: str, seed: int) -> RobotSession:
            return SimSession(scene, seed, policy, cfg.tree_path, cfg.real_time_factor, cfg.tick_hz)
    on_turn = policy.expect if isinstance(policy, OraclePolicy) else None
    known_labels = {str(label).lower() for label in kb.objects}
    out = None
    if record_path is not None:
        try:
            out = open(record_path, "w", encoding="utf-8")  # closed below; one line per episode
        except OSError as exc:
            raise UsageError(f"cannot write episodes to {record_path}: {exc.strerror}") from None
    episodes: list[Episode] = []
    try:
        for k in range(cfg.first, cfg.first + cfg.episodes):
            rng = random.Random(f"dialogue:{cfg.seed}:{k}")
            # even episodes in a held-out scene (when there is one), odd ones anywhere else
            pool = held_scenes if (k % 2 == 0 and held_scenes) or not other_scenes else other_scenes
            scene = rng.choice(pool)
            scene_seed = rng.randrange(2**31)
            session = session_factory(scene, scene_seed)
            try:
                visible = session.labels()
                agenda = sample_agenda(kb, visible, rng, cfg.user, session.graspable())
                user = SimulatedUser(kb, visible, rng, agenda,
                                     Phrasebook(rng, held_out, cfg.user.prefer_held_out), cfg.user)
                episode = run_episode(session, user, k, scene_seed, cfg, on_turn, known_labels)
            finally:
                session.close()
            episodes.append(episode)
            if out is not None:
                out.write(json.dumps(episode.to_json(), ensure_ascii=False) + "\n")
                out.flush()
            if progress is not None:
                progress(k + 1 - cfg.first, cfg.episodes)
    finally:
        if out is not None:
            out.close()
    return DialogueSummary(episodes, scenes, len(held_out), data_dir, held_scenes if other_scenes else [])


# --------------------------------------------------------------------------- replay


def load_episode(path: str | Path, index: int) -> dict:
    """Episode ``index`` (0-based) of a file written by ``eval dialogue --record``."""
    path = Path(path)
    try:
        lines = [ln for ln in path.read_text(encoding="utf-8").splitlines() if ln.strip()]
    except FileNotFoundError:
        raise UsageError(f"no such file: {path}") from None
    if not 0 <= index < len(lines):
        raise UsageError(f"{path} holds episodes 0 to {len(lines) - 1}; there is no episode {index}")
    try:
        episode = json.loads(lines[index])
    except json.JSONDecodeError as exc:
        raise DataError(f"bad JSON ({exc.msg})", where=f"{path}:{index + 1}") from None
    if not isinstance(episode, dict) or "turns" not in episode or "goals" not in episode:
        raise DataError("not an episode record (no 'turns' and 'goals')", where=f"{path}:{index + 1}")
    return episode


def format_transcript(episode: dict) -> str:
    """The dialogue as a person would read it, with the expected action beside each turn."""
    lines = [f"episode {episode.get('index')} — {episode.get('description')} ({episode.get('scene')}, "
             f"seed {episode.get('seed')})", "on the table: " + ", ".join(episode.get("objects", [])), "goals:"]
    for i, g in enumerate(episode["goals"]):
        what = g["target"] + (f" → {g['other']}" if g.get("other") else "") if g.get("target") else ""
        mark = "ok" if g["success"] else f"FAILED ({g['failure']})"
        lines.append(f"  {i}. {g['kind']} {what}" + (f" — need: {g['need']}" if g.get("need") else "")
                     + f" — {mark}, {g['turns']} turn(s)")
    lines.append("")
    for t in episode["turns"]:
        expect = " or ".join(f"{e['action']}({', '.join(e['objects'])})" for e in t["expect"])
        verdict = "✓" if t["strict"] else f"✗ {t['failure']} (expected {expect})"
        lines.append(f"person: {t['user']}")
        lines.append(f"robot:  [{t['action']}({', '.join(t['objects'])})] {t['response']}  {verdict}")
        extra = []
        if t["outcome"] != "done":
            extra.append(f"outcome: {t['outcome']}")
        if t["handed_over"]:
            extra.append(f"handed over: {', '.join(t['handed_over'])}")
        extra.append(f"{t['seconds']:.1f} s")
        lines.append("        (" + "; ".join(extra) + ")")
        for problem in t.get("reply_problems") or []:
            lines.append(f"        reply check: {problem}")
    if episode.get("error"):
        lines.append(f"error: {episode['error']}")
    return "\n".join(lines)
