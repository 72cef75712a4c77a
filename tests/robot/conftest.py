"""Fixtures of the robot tests: a headless pybullet client that is always disconnected."""

from __future__ import annotations

import pybullet as pb
import pytest


@pytest.fixture
def pybullet_client():
    """A fresh DIRECT physics client id; disconnected after the test whatever happens."""
    client = pb.connect(pb.DIRECT)
    try:
        yield client
    finally:
        pb.disconnect(physicsClientId=client)


@pytest.fixture(scope="session")
def robot():
    """The shipped Gen3 settings."""
    from manigpt_bt.robot.config import load_robot_config

    return load_robot_config()


@pytest.fixture
def make_sim(robot):
    """Build PyBulletBackends (as fast as possible, DIRECT) that are closed after the test."""
    from manigpt_bt.robot.pybullet_backend import PyBulletBackend

    made = []

    def make(scene: str = "kitchen", seed: int = 0, **kwargs):
        kwargs.setdefault("real_time_factor", 0.0)
        backend = PyBulletBackend(robot, scene, seed, **kwargs)
        made.append(backend)
        return backend

    yield make
    for backend in made:
        backend.close()


@pytest.fixture
def scene_file(tmp_path):
    """Write a scenes YAML file from text and return its path."""

    def write(text: str, name: str = "scenes.yaml"):
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        return path

    return write
