"""The grasp skills: single skills on the blackboard, and the whole subtree in pybullet (DIRECT)."""

from __future__ import annotations

import numpy as np
import py_trees
import pytest
from manigpt_bt.skills.grasp import ChooseGrasp, LocateTarget
from py_trees.common import Access, Status

from manigpt_bt.motion.facade import Motion
from manigpt_bt.motion.fetch import fetch
from manigpt_bt.perception.detection import Detection
from manigpt_bt.perception.sim_detector import SimDetector
from manigpt_bt.robot.pybullet_backend import PyBulletBackend
from manigpt_bt.runtime.services import Services


def writer(**values):
    client = py_trees.blackboard.Client(name="test writer")
    for key, value in values.items():
        client.register_key(key=key, access=Access.WRITE)
        client.set(key, value, overwrite=True)
    return client


def reason():
    client = py_trees.blackboard.Client(name="test reader")
    client.register_key(key="/outcome/reason", access=Access.READ)
    return client.get("/outcome/reason")


def detection(label, position, oriented_extent, yaw_rad=0.0):
    extent = np.array([oriented_extent[0], oriented_extent[1], oriented_extent[2]])
    return Detection(label=label, score=0.9, bbox=(0, 0, 10, 10), mask=None, position=np.array(position),
                     extent=extent, yaw_rad=yaw_rad, oriented_extent=np.array(oriented_extent), visible_px=100)


class StillBackend:
    """Test double of a RobotBackend for the skills that plan but do not move: the arm rests at Home."""

    def __init__(self, robot):
        self.robot = robot

    def joint_positions(self):
        return self.robot.pose("home")


def tick_until_done(behaviour, limit=2000):
    # Expected trace of a SlowSkill: RUNNING while the worker plans, then SUCCESS or FAILURE.
    for _ in range(limit):
        behaviour.tick_once()
        if behaviour.status != Status.RUNNING:
            return behaviour.status
        import time

        time.sleep(0.005)
    raise AssertionError("the skill never finished")


def test_locate_target_fails_with_what_it_sees_when_the_target_is_not_there():
    writer(**{"/decision/target": "cup", "/scene/objects": [detection("apple", [0.5, 0, 0.04], [0.07, 0.07, 0.07])]})
    skill = LocateTarget("locate")
    skill.tick_once()
    assert skill.status == Status.FAILURE
    assert reason() == "I don't see the cup (I see apple)"


def test_locate_target_writes_the_detection():
    apple = detection("apple", [0.5, 0, 0.04], [0.07, 0.07, 0.07])
    writer(**{"/decision/target": "Apple", "/scene/objects": [apple]})
    client = py_trees.blackboard.Client(name="r")
    client.register_key(key="/grasp/detection", access=Access.READ)
    skill = LocateTarget("locate")
    skill.tick_once()
    assert skill.status == Status.SUCCESS and client.get("/grasp/detection") is apple


def test_an_object_too_wide_for_the_gripper_fails_with_that_reason(robot):
    box = detection("cereal box", [0.5, 0.0, 0.1], [0.2, 0.12, 0.2])
    writer(**{"/grasp/detection": box, "/scene/objects": [box]})
    still = StillBackend(robot)
    services = Services(robot=robot, backend=still, motion=Motion(robot, still))
    skill = ChooseGrasp("choose", services=services)
    skill.setup()
    assert tick_until_done(skill) == Status.FAILURE
    assert reason() == "the cereal box is too wide for my gripper"


def test_choose_grasp_closes_across_the_narrow_side(robot):
    # A long object along base y (yaw 90 deg): the fingers (tool x) must close along base x.
    banana = detection("banana", [0.5, 0.05, 0.0175], [0.19, 0.04, 0.035], yaw_rad=np.pi / 2)
    writer(**{"/grasp/detection": banana, "/scene/objects": [banana]})
    client = py_trees.blackboard.Client(name="r")
    client.register_key(key="/grasp/plan", access=Access.READ)
    still = StillBackend(robot)
    services = Services(robot=robot, backend=still, motion=Motion(robot, still))
    skill = ChooseGrasp("choose", services=services)
    skill.setup()
    assert tick_until_done(skill) == Status.SUCCESS
    plan = client.get("/grasp/plan")
    closing_axis = plan.base_T_grasp.rotation[:, 0]
    assert abs(closing_axis[0]) > 0.99 and plan.kind == "top"
    assert plan.width_m == pytest.approx(0.04)
    assert plan.base_T_grasp.rotation[2, 2] == pytest.approx(-1.0)  # pointing down
    assert plan.base_T_pregrasp.translation[2] == pytest.approx(plan.base_T_grasp.translation[2] + 0.10)


@pytest.fixture
def kitchen(robot):
    backend = PyBulletBackend(robot, "kitchen", seed=1, real_time_factor=0.0)
    services = Services(backend=backend, robot=robot, motion=Motion(robot, backend, seed=1),
                        detector=SimDetector(backend), settings={"handover_wait_s": 0.5})
    yield backend, services
    services.executor.shutdown(wait=True)
    backend.close()


def test_a_seeded_object_is_grasped_and_handed_over(kitchen):
    backend, services = kitchen
    assert "salt shaker" in backend.scene_labels()
    outcome = fetch(services, "salt shaker", timeout_s=120)
    assert outcome.ok, outcome
    assert "salt shaker" not in backend.scene_labels()  # the simulated person took it
    assert not backend.gripper_state().grasped
    assert np.max(np.abs(backend.joint_positions() - services.robot.pose("home"))) < 0.05
    assert outcome.sim_s > 5.0  # it really moved: perceive, pre-grasp, approach, lift, carry, home
    # Where the simulated seconds went: every moving step has its share, and they add up (the
    # lock-step simulator stands still between the steps); the hand-over waits as the settings say.
    phases = outcome.phase_sim_s
    assert {"perceive", "pregrasp", "approach", "close", "lift", "carry", "handover", "home"} <= set(phases)
    assert all(phases[k] > 0 for k in ("perceive", "pregrasp", "approach", "close", "lift", "carry", "home"))
    assert sum(phases.values()) == pytest.approx(outcome.sim_s, abs=1e-3)
    assert 0.5 <= phases["handover"] < 1.0
    assert outcome.compute_s > 0.0 and set(outcome.phase_wall_s) >= set(phases)


def test_a_target_removed_during_the_approach_fails_with_its_reason(kitchen):
    backend, services = kitchen
    removed = []

    def take_it_away(tree, ticks):
        node = next(n for n in tree.root.iterate() if n.name == "approach")
        if node.status == Status.RUNNING and not removed:
            backend.remove_object("salt shaker")
            removed.append(ticks)

    outcome = fetch(services, "salt shaker", timeout_s=120, on_tick=take_it_away)
    assert removed, "the approach never ran"
    assert not outcome.ok
    assert outcome.failed_node in ("approach", "close_gripper")
    assert "salt shaker" in outcome.reason and "gone" in outcome.reason


def test_halting_a_motion_skill_stops_the_arm(kitchen):
    from manigpt_bt.skills.grasp import MoveHome

    backend, services = kitchen
    goal = services.robot.pose("handover")
    skill = MoveHome("go to hand-over", services=services, pose="handover")
    skill.setup()
    # Expected trace: RUNNING while the arm moves; the halt (INVALID) cancels the motion.
    for _ in range(2000):
        skill.tick_once()
        assert skill.status == Status.RUNNING
        if skill._handle is not None and backend.sim_time_s > 0.5:
            break
        import time

        time.sleep(0.005)
    handle = skill._handle
    skill.stop(Status.INVALID)
    assert handle.wait(5.0) and handle.error in ("cancelled", "stopped")
    backend.advance(1.0)
    assert np.max(np.abs(backend.joint_velocities())) < 0.05
    assert np.max(np.abs(backend.joint_positions() - goal)) > 0.1  # it did not carry on to the goal
