"""The Gen3 URDF: loads in Pinocchio and pybullet, matches Kinova's published forward kinematics,
and both libraries agree on where the tool frame is."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pybullet as pb
import pytest


@pytest.fixture(scope="module")
def pin_arm(robot):
    """Pinocchio model of the arm alone (finger joints locked open)."""
    full = pin.buildModelFromUrdf(str(robot.urdf))
    locked = [full.getJointId(name) for name in robot.gripper.joints]
    model = pin.buildReducedModel(full, locked, pin.neutral(full))
    return model, model.createData()


def tool_position_pin(pin_arm, frame, q):
    model, data = pin_arm
    pin.framesForwardKinematics(model, data, np.asarray(q, float))
    return data.oMf[model.getFrameId(frame)].translation.copy()


def test_pinocchio_sees_seven_arm_joints_and_a_mimic_finger(robot):
    model = pin.buildModelFromUrdf(str(robot.urdf), mimic=True)
    assert model.nq == 8  # 7 arm joints + the left finger; the right finger mimics it
    names = [model.names[i] for i in range(1, 8)]
    assert names == robot.arm_joints


@pytest.mark.parametrize("q, expected", [
    ([0.0] * 7, (0.0, -0.025, 1.307)),
    ([0, 0.26, 3.14, -2.27, 0, 0.96, 1.57], (0.576, 0.002, 0.434)),
])
def test_published_tool_positions(pin_arm, robot, q, expected):
    position = tool_position_pin(pin_arm, robot.tool_frame, q)
    assert np.linalg.norm(position - np.array(expected)) < 0.005, position


def test_pinocchio_and_pybullet_agree_on_tool_frame(pin_arm, robot, pybullet_client):
    body = pb.loadURDF(str(robot.urdf), useFixedBase=True, physicsClientId=pybullet_client)
    index = {pb.getJointInfo(body, i, physicsClientId=pybullet_client)[1].decode(): i
             for i in range(pb.getNumJoints(body, physicsClientId=pybullet_client))}
    tool_link = next(i for i in range(pb.getNumJoints(body, physicsClientId=pybullet_client))
                     if pb.getJointInfo(body, i, physicsClientId=pybullet_client)[12].decode() == robot.tool_frame)
    rng = np.random.default_rng(7)
    lower, upper = robot.lower_limits_rad, robot.upper_limits_rad
    for _ in range(25):
        q = rng.uniform(np.maximum(lower, -np.pi), np.minimum(upper, np.pi))
        for name, value in zip(robot.arm_joints, q, strict=True):
            pb.resetJointState(body, index[name], value, physicsClientId=pybullet_client)
        state = pb.getLinkState(body, tool_link, computeForwardKinematics=True, physicsClientId=pybullet_client)
        assert np.allclose(state[4], tool_position_pin(pin_arm, robot.tool_frame, q), atol=1e-5)


def test_named_poses_are_within_limits(robot):
    for name in robot.named_poses:
        q = robot.pose(name)
        assert np.all(q >= robot.lower_limits_rad) and np.all(q <= robot.upper_limits_rad), name
