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
