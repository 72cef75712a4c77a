"""Fixtures of the perception tests: simulated scenes seen from the observation pose."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def robot():
    from manigpt_bt.robot.config import load_robot_config

    return load_robot_config()


@pytest.fixture
def observed_scene(robot):
    """Open a DIRECT simulator already at the observation pose; closed after the test."""
    from manigpt_bt.robot.pybullet_backend import PyBulletBackend

    made = []

    def make(scene: str, seed: int, **kwargs):
        backend = PyBulletBackend(robot, scene, seed, real_time_factor=0.0, start_pose="observe", **kwargs)
        made.append(backend)
        return backend

    yield make
    for backend in made:
        backend.close()
