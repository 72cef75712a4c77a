"""Shared fixtures of the motion tests: the Gen3 settings and its model, built once per module."""

from __future__ import annotations

import numpy as np
import pytest

from manigpt_bt.motion.collision import CollisionWorld
from manigpt_bt.motion.kinematics import ArmModel
from manigpt_bt.robot.config import load_robot_config


@pytest.fixture(scope="session")
def robot():
    return load_robot_config()


@pytest.fixture(scope="module")
def arm(robot):
    return ArmModel.from_robot_config(robot)


@pytest.fixture(scope="module")
def world(arm):
    return CollisionWorld(arm, seed=0)


@pytest.fixture
def rng():
    return np.random.default_rng(1234)
