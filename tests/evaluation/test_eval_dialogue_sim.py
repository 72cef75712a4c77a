"""Closed-loop dialogues through the whole tree in the pybullet simulation.

The fast test uses the oracle double (it decides what the person expects), so what it checks
is the loop: utterances into the inbox, the tree ticked until the reply event, grasps and
hand-overs in the simulator, what reached the person's hand read back from the scene.
"""

from __future__ import annotations

import json

import pytest

from manigpt_bt.errors import ModelError
from manigpt_bt.evaluation.dialogue_eval import DialogueEvalConfig, OraclePolicy, run_dialogue_eval
from manigpt_bt.evaluation.simulated_user import UserConfig

pytest.importorskip("pybullet")


def test_one_episode_through_the_tree_in_simulation(tmp_path):
    # picnic, seed 1: two objects fetched and one absent request (checked when the test was written)
    cfg = DialogueEvalConfig(episodes=1, seed=1, scenes=["picnic"], turn_timeout_s=45.0, max_turns=8,
                             user=UserConfig(goals_per_episode=3, goal_weights={"fetch": 2.0, "absent": 1.0},
                                             max_turns_per_goal=2))
    summary = run_dialogue_eval(cfg, record_path=tmp_path / "episodes.jsonl", policy=OraclePolicy())
    s = summary.to_json()
    episode = summary.episodes[0]
    assert episode.error == "" and s["episode_errors"] == []
    # every decision made it through the tree and out of the outbox unchanged
    assert s["turn_accuracy"] == 1.0
    grasps = [t for t in episode.turns if t.action == "grasp"]
    assert grasps, "the agenda should include fetching"
    for t in grasps:
        # a grasp either ends in the person's hand or says why not
        assert t.handed_over == t.objects or t.outcome != "done"
    handed = [lb for t in episode.turns for lb in t.handed_over]
    assert handed and set(handed) <= set(episode.objects)
    assert s["task_success"] == 1.0
    # every reply went through the reply checker, against the outcome and what reached the hand
    assert s["replies"]["checked"] == s["turns"] and s["replies"]["pass_rate"] == 1.0, s["replies"]["failing"]
    assert json.loads((tmp_path / "episodes.jsonl").read_text())["turns"][0]["user"] == episode.turns[0].user


@pytest.mark.slow
def test_two_episodes_with_the_shipped_model(tmp_path):
    from manigpt_bt.evaluation.commands import load_model_policy

    try:
        policy = load_model_policy(None)
    except ModelError as exc:
        pytest.skip(f"no shipped model: {exc}")
    cfg = DialogueEvalConfig(episodes=2, seed=0, turn_timeout_s=60.0)
    summary = run_dialogue_eval(cfg, record_path=tmp_path / "episodes.jsonl", policy=policy)
    s = summary.to_json()
    assert s["episodes"] == 2 and s["turns"] >= 4 and s["episode_errors"] == []
    assert s["turn_failures"].get("hallucination", 0) == 0
    assert len((tmp_path / "episodes.jsonl").read_text().splitlines()) == 2
