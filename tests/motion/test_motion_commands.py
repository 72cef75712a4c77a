import json

import pytest

from manigpt_bt.cli import main


def test_bench_ik_prints_json_with_both_solvers(capsys):
    assert main(["bench", "ik", "--n", "5", "--seed", "3", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["n"] == 5
    assert 0.0 <= result["pinocchio_dls"]["success_rate"] <= 1.0
    assert result["pinocchio_dls"]["success_rate"] == 1.0  # every target is reachable by construction
    assert {"success_rate", "median_ms", "p95_ms", "p99_ms"} <= set(result["pybullet"])


def test_bench_plan_prints_json(capsys):
    assert main(["bench", "plan", "--n", "2", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["n"] == 2 and result["success_rate"] == 1.0
    assert result["median_path_length_rad"] > 0


def test_a_bad_count_is_a_usage_error(capsys):
    assert main(["bench", "ik", "--n", "0"]) == 2
    assert "--n must be at least 1, got 0" in capsys.readouterr().err


@pytest.mark.slow
def test_bench_grasp_is_reproducible_and_says_where_the_seconds_go(capsys):
    assert main(["bench", "grasp", "--scenes", "1", "--seed", "2", "--repeats", "2", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["repeats"]["identical_outcomes"] and result["repeats"]["identical_sim_s"]
    assert sum(result["phase_mean_sim_s"].values()) == pytest.approx(result["mean_sim_s"], abs=0.02)
