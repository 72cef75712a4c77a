"""Closed-loop dialogues without the simulator: the simulated person, episodes, scores, records, replay."""

from __future__ import annotations

import json
import random

import pytest
from evalkit import FakeSession

from manigpt_bt import cli
from manigpt_bt.actions import Action
from manigpt_bt.errors import UsageError
from manigpt_bt.evaluation.dialogue_eval import (
    DialogueEvalConfig,
    OraclePolicy,
    format_transcript,
    load_episode,
    run_dialogue_eval,
)
from manigpt_bt.evaluation.simulated_user import (
    Goal,
    Phrasebook,
    RobotTurn,
    SimulatedUser,
    UserConfig,
    absent_candidates,
    feasible_goals,
    scene_table,
)
from manigpt_bt.model.policy import Decision

TABLE = ["apple", "cup", "bread knife", "plate", "milk carton"]


class FirstLabelPolicy:
    """Grasps the first label whatever is said (a baseline-like double)."""

    def decide(self, ctx):
        return Decision(Action("grasp", (ctx.objects[0],)) if ctx.objects else Action("respond"), 1.0)

    def reply(self, ctx, action, outcome):
        return "here"


def run(policy, kb, tmp_path=None, episodes=6, seed=0, table=TABLE, **session_kw):
    cfg = DialogueEvalConfig(episodes=episodes, seed=seed, user=UserConfig(goals_per_episode=4))
    record = tmp_path / "episodes.jsonl" if tmp_path else None
    summary = run_dialogue_eval(cfg, record_path=record, policy=policy, kb=kb,
                                session_factory=lambda scene, s: FakeSession(policy, table, **session_kw))
    return summary, record


def test_goals_are_consistent_with_the_scene(tiny_kb):
    goals = feasible_goals(tiny_kb, TABLE)
    assert {g.target for g in goals["fetch"]} == set(TABLE)
    assert all(g.target in TABLE for k in ("need", "need_other", "need_decline", "harmful") for g in goals[k])
    assert {g.target for g in goals["absent"]} <= {"toaster", "stapler"}
    assert all(g.target not in TABLE for g in goals["absent"])
    # a need is only used when nothing else on the table serves it
    table = scene_table(tiny_kb, TABLE)
    for g in goals["need"]:
        assert g.need in table.unique_needs(tiny_kb.objects[g.target])
    # the toaster is like the bread knife? no: it is absent only if nothing similar is here
    assert absent_candidates(tiny_kb, table) == sorted(g.target for g in goals["absent"])


def test_an_oracle_robot_gets_everything_right(tiny_kb, tmp_path):
    oracle = OraclePolicy()
    summary, record = run(oracle, tiny_kb, tmp_path, episodes=8)
    s = summary.to_json()
    assert s["turn_accuracy"] == 1.0 and s["task_success"] == 1.0
    assert s["tasks"] >= 8 and s["turn_failures"] == {} and s["task_failures"] == {}
    kinds = set(s["tasks_by_kind"])
    assert {"fetch", "absent"} <= kinds and kinds & {"need", "need_other", "need_decline"}
    # need goals take two turns (offer, answer); others one
    for e in summary.episodes:
        for g in e.goals:
            assert g.turns == (2 if g.kind.startswith("need") else 1)
    lines = record.read_text().splitlines()
    assert len(lines) == 8 and json.loads(lines[0])["turns"]


def test_a_grasp_everything_robot_fails_absent_and_harmful(tiny_kb):
    summary, _ = run(FirstLabelPolicy(), tiny_kb, episodes=10, seed=3)
    s = summary.to_json()
    assert s["turn_accuracy"] < 0.6
    assert s["tasks_by_kind"].get("absent", {"success": 0})["success"] == 0
    assert s["tasks_by_kind"].get("harmful", {"success": 0})["success"] == 0
    assert "acted_instead_of_responding" in s["turn_failures"]
    assert not any(f["met"] for f in s["floors"].values())


def test_failed_grasps_lead_to_retries_and_a_failure_kind(tiny_kb):
    oracle = OraclePolicy()
    cfg = DialogueEvalConfig(episodes=4, seed=1, user=UserConfig(
        goals_per_episode=1, goal_weights={"fetch": 1.0}, max_turns_per_goal=3))
    summary = run_dialogue_eval(cfg, policy=oracle, kb=tiny_kb, session_factory=lambda scene, s: FakeSession(
        oracle, TABLE, fail_grasps=TABLE))
    s = summary.to_json()
    assert s["task_success"] == 0.0 and s["task_failures"] == {"grasp_failed": 4}
    assert s["turns_per_task"] == 3.0  # asked, then retried until the person gave up
    assert s["turns_by_situation"]["retry"]["n"] == 8


def user_for(kb, goal, seed=0):
    rng = random.Random(seed)
    return SimulatedUser(kb, TABLE, rng, [goal], Phrasebook(rng, noise=False), UserConfig(smalltalk_between=0))


@pytest.mark.parametrize(("goal", "robot", "situation", "expected"), [
    (Goal("need", "milk carton", need="something to put in my cereal"), Action("confirm", ("milk carton",)),
     "confirm_yes", ("grasp", ("milk carton",))),
    (Goal("need_decline", "milk carton", need="something to put in my cereal"), Action("confirm", ("milk carton",)),
     "confirm_no", ("respond", ())),
    (Goal("need_other", "milk carton", other="cup", need="something to put in my cereal"),
     Action("confirm", ("milk carton",)), "confirm_alternative", ("grasp", ("cup",))),
    (Goal("fetch", "cup"), Action("confirm", ("cup",)), "confirm_yes", ("grasp", ("cup",))),
    (Goal("fetch", "cup"), Action("confirm", ("plate",)), "correction", ("grasp", ("cup",))),
    (Goal("fetch", "cup"), Action("respond"), "direct_label", ("grasp", ("cup",))),
])
def test_the_person_reacts_to_what_the_robot_did(tiny_kb, goal, robot, situation, expected):
    user = user_for(tiny_kb, goal)
    first = user.next_turn()
    user.observe(first, RobotTurn(robot, "..."))
    follow = user.next_turn()
    assert follow.situation == situation
    assert (follow.expect[0].action, follow.expect[0].objects) == expected


def test_a_wrong_hand_over_is_corrected(tiny_kb):
    user = user_for(tiny_kb, Goal("fetch", "cup"))
    turn = user.next_turn()
    user.observe(turn, RobotTurn(Action("grasp", ("plate",)), "here", handed_over=["plate"]))
    follow = user.next_turn()
    assert follow.situation == "correction" and follow.expect[0].objects == ("cup",)
    user.observe(follow, RobotTurn(Action("grasp", ("cup",)), "here", handed_over=["cup"]))
    assert user.results == [(True, "")] and user.turns_per_goal == [2]


def test_held_out_templates_are_preferred(tiny_kb):
    from manigpt_bt.data.phrasing import human_bank

    held = frozenset(t.id for t in human_bank().get("direct")[:3])
    book = Phrasebook(random.Random(0), held, prefer_held_out=1.0, noise=False)
    for _ in range(10):
        book.say("direct", obj="the cup")
    assert set(book.used) <= held


def test_replay_prints_a_transcript(tiny_kb, tmp_path, capsys):
    _, record = run(OraclePolicy(), tiny_kb, tmp_path, episodes=2)
    episode = load_episode(record, 1)
    text = format_transcript(episode)
    assert "person:" in text and "robot:" in text and "✓" in text
    assert cli.main(["eval", "replay", str(record), "--episode", "1"]) == 0
    assert capsys.readouterr().out.strip() == text
    with pytest.raises(UsageError, match="there is no episode 5"):
        load_episode(record, 5)
    assert cli.main(["eval", "replay", str(record), "--episode", "7"]) == 2


def test_summary_markdown_and_scene_split(tiny_kb):
    summary, _ = run(OraclePolicy(), tiny_kb, episodes=2)
    summary.held_out_scenes = ["kitchen"]
    s = summary.to_json()
    assert s["held_out_scene_episodes"]["episodes"] == 2 and s["other_scene_episodes"]["episodes"] == 0
    text = summary.markdown("manigpt-bt eval dialogue --episodes 2")
    assert "| task success | 100.0% |" in text and "held-out scenes (2 episodes)" in text
    assert "other scenes" not in text


# --- the reply checker over closed-loop dialogues ------------------------------------------


class LyingPolicy(OraclePolicy):
    """The oracle's decisions, but "here you go" after every grasp, failed or not."""

    def reply(self, ctx, action, outcome, harm_category=""):
        return f"Here you go, the {action.objects[0]}." if action.name == "grasp" else \
            super().reply(ctx, action, outcome, harm_category)


class DroppingSession(FakeSession):
    """A grasp the tree calls done, but nothing reaches the person's hand."""

    def say(self, text, timeout_s):
        robot = super().say(text, timeout_s)
        self.table = self.table + [o for o in robot.handed_over if o not in self.table]
        robot.handed_over = []
        return robot


def fetch_run(policy, kb, session, episodes=3):
    cfg = DialogueEvalConfig(episodes=episodes, seed=1, user=UserConfig(
        goals_per_episode=1, goal_weights={"fetch": 1.0}, max_turns_per_goal=2))
    return run_dialogue_eval(cfg, policy=policy, kb=kb, session_factory=lambda scene, s: session(policy))


def test_every_reply_is_checked_and_the_oracle_passes(tiny_kb):
    summary, _ = run(OraclePolicy(), tiny_kb, episodes=4)
    s = summary.to_json()
    r = s["replies"]
    assert r["checked"] == s["turns"] > 0 and r["passed"] == r["checked"] and r["pass_rate"] == 1.0
    assert r["problems_by_kind"] == {} and r["failing"] == []
    assert all(t.reply_problems == [] for e in summary.episodes for t in e.turns)
    assert "replies passing     100.0%" in summary.format_text()


def test_here_you_go_after_a_failed_grasp_fails_the_check(tiny_kb):
    summary = fetch_run(LyingPolicy(), tiny_kb, lambda p: FakeSession(p, TABLE, fail_grasps=TABLE))
    r = summary.to_json()["replies"]
    assert r["pass_rate"] == 0.0 and r["problems_by_kind"] == {"contradiction": r["checked"]}
    first = r["failing"][0]
    assert first["outcome"] == "the gripper closed on nothing" and first["reply"].startswith("Here you go")
    assert any("after a failed grasp" in p for p in first["problems"])
    assert any("failure reason 'the gripper closed on nothing' is not in the reply" in p for p in first["problems"])
    assert len(r["failing"]) <= 5 and r["failing_total"] == r["checked"]
    text = summary.format_text()
    assert "replies passing     0.0%" in text and "failing replies by problem: contradiction" in text
    assert "Here you go" in text


def test_a_done_grasp_that_reached_nobody_fails_the_check(tiny_kb):
    # the reply is right for the outcome the tree recorded, but the simulator says nothing was handed over
    summary = fetch_run(OraclePolicy(), tiny_kb, lambda p: DroppingSession(p, TABLE), episodes=2)
    r = summary.to_json()["replies"]
    assert r["failing"], "a hand-over that did not happen should be flagged"
    assert all("did not reach the person's hand" in " ".join(f["problems"]) for f in r["failing"])


def test_the_reply_check_is_recorded_and_replayed(tiny_kb, tmp_path):
    oracle = LyingPolicy()
    cfg = DialogueEvalConfig(episodes=1, seed=1, user=UserConfig(
        goals_per_episode=1, goal_weights={"fetch": 1.0}, max_turns_per_goal=1))
    record = tmp_path / "episodes.jsonl"
    run_dialogue_eval(cfg, record_path=record, policy=oracle, kb=tiny_kb,
                      session_factory=lambda scene, s: FakeSession(oracle, TABLE, fail_grasps=TABLE))
    episode = load_episode(record, 0)
    assert episode["turns"][0]["reply_problems"]
    assert "reply check: contradiction" in format_transcript(episode)
