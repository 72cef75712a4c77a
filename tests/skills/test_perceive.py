"""The perceive skill in simulation: it moves to the observation pose, looks, and writes the scene."""

from __future__ import annotations

import time

import numpy as np
import py_trees
import pytest
from manigpt_bt.skills.perceive import Perceive
from py_trees.common import Access, Status

from manigpt_bt.errors import TreeError
from manigpt_bt.robot.backend import joint_interpolation
from manigpt_bt.robot.pybullet_backend import PyBulletBackend
from manigpt_bt.runtime.services import Services


@pytest.fixture
def sim(robot):
    backend = PyBulletBackend(robot, "bathroom", seed=2, real_time_factor=0.0)
    yield backend
    backend.close()


def reader():
    client = py_trees.blackboard.Client(name="test reader")
    for key in ("/scene/objects", "/scene/description", "/outcome/reason"):
        client.register_key(key=key, access=Access.READ)
    return client


def tick_until_done(behaviour, timeout_s=60.0):
    """Tick like a tree does until the skill leaves RUNNING; returns the statuses seen."""
    statuses = []
    deadline = time.monotonic() + timeout_s
    while True:
        behaviour.tick_once()
        statuses.append(behaviour.status)
        if behaviour.status != Status.RUNNING or time.monotonic() > deadline:
            return statuses
        time.sleep(0.01)


class MotionPlannerDouble:
    """Stands in for the motion service: records the request, plans the straight joint line."""

    def __init__(self, robot):
        self.robot = robot
        self.requests = []

    def plan_to_joints(self, q_start, q_goal):
        self.requests.append((np.array(q_start), np.array(q_goal)))
        return joint_interpolation(q_start, q_goal, self.robot)


def test_perceive_moves_to_observe_and_writes_the_scene(sim, robot):
    skill = Perceive("Look at the table", services=Services(backend=sim, robot=robot))
    skill.setup()
    # Expected trace: RUNNING while the arm moves and the camera looks (several ticks), then SUCCESS.
    statuses = tick_until_done(skill)
    assert statuses[0] == Status.RUNNING and statuses[-1] == Status.SUCCESS
    assert len(statuses) > 2  # the tick never waited for the arm
    np.testing.assert_allclose(sim.joint_positions(), robot.pose("observe"), atol=0.01)
    bb = reader()
    objects = bb.get("/scene/objects")
    assert sorted(d.label for d in objects) == sim.scene_labels()
    assert bb.get("/scene/description") == "a bathroom"
    for det in objects:
        assert np.linalg.norm(det.position - sim.object_pose(det.label)[:3, 3]) < 0.02


def test_perceive_uses_the_motion_service_when_there_is_one(sim, robot):
    motion = MotionPlannerDouble(robot)
    skill = Perceive("look", services=Services(backend=sim, robot=robot, motion=motion))
    skill.setup()
    assert tick_until_done(skill)[-1] == Status.SUCCESS
    assert len(motion.requests) == 1
    np.testing.assert_allclose(motion.requests[0][1], robot.pose("observe"))


def test_halting_perceive_stops_the_arm(sim, robot):
    skill = Perceive("look", services=Services(backend=sim, robot=robot))
    skill.setup()
    skill.tick_once()
    assert skill.status == Status.RUNNING
    sim.advance(1.0)
    skill.stop(Status.INVALID)  # what a parent does when it pre-empts the branch
    sim.advance(0.5)
    assert np.all(np.abs(sim.joint_velocities()) < 0.05)
    assert np.linalg.norm(sim.joint_positions() - robot.pose("observe")) > 0.1


def test_a_failed_move_gives_failure_with_a_reason(sim, robot):
    sim.close()  # a backend that can no longer move
    skill = Perceive("look", services=Services(backend=sim, robot=robot))
    skill.setup()
    assert tick_until_done(skill)[-1] == Status.FAILURE
    assert "closed" in reader().get("/outcome/reason")


def test_unknown_pose_and_missing_services_fail_at_setup(sim, robot):
    with pytest.raises(Exception, match="no named pose 'obsreve'"):
        Perceive("look", services=Services(backend=sim, robot=robot), pose="obsreve").setup()
    with pytest.raises(TreeError, match="backend"):
        Perceive("look", services=Services()).setup()
