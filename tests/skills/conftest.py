"""Fixtures shared by the skill tests: a clean blackboard per test and the Gen3's settings."""

from __future__ import annotations

import py_trees
import pytest

from manigpt_bt.robot.config import load_robot_config


@pytest.fixture(autouse=True)
def fresh_blackboard():
    py_trees.blackboard.Blackboard.clear()
    yield
    py_trees.blackboard.Blackboard.clear()


@pytest.fixture(scope="module")
def robot():
    return load_robot_config()
