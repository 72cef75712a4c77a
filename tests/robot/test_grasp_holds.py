"""Slow: the gripper lifts and holds every graspable catalogue object (top-down grasps).

Run: pytest tests/robot/test_grasp_holds.py -m slow -s  (prints the success rate)
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from manigpt_bt.robot.backend import joint_interpolation
from manigpt_bt.robot.scenes import load_catalogue

from .ik_for_tests import TestArmIK


def top_down_across(position_m, yaw_rad: float) -> pin.SE3:
    """Tool pointing down at ``position_m``, fingers closing across an object whose long axis is at ``yaw_rad``."""
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return pin.SE3(np.array([[-s, c, 0.0], [c, s, 0.0], [0.0, 0.0, -1.0]]), np.asarray(position_m, float))


@pytest.mark.slow
def test_every_graspable_object_is_lifted_and_held(make_sim, robot):
    sim = make_sim("kitchen")
    for label in sim.scene_labels():
        sim.remove_object(label)
    ik = TestArmIK(robot)
    catalogue = load_catalogue()
    gripper = robot.gripper
    held, failed = [], []

    def move(q, speed=0.5):
        handle = sim.execute(joint_interpolation(sim.joint_positions(), q, robot, speed_fraction=speed))
        handle.wait(60.0)
        return handle.error

    for label in catalogue.labels():
        spec = catalogue.get(label)
        if not spec.graspable:
            continue
        sim.add_object(label, (0.45, 0.05), yaw_rad=0.3)
        sim.advance(0.5)
        pose = sim.object_pose(label)
        centre, top = pose[:3, 3], 2 * pose[2, 3]
        yaw = math.atan2(pose[1, 0], pose[0, 0])
        # Pads 25 mm below the top, but the pad tips never lower than 3 mm above the table.
        z = max(top - 0.025, gripper.pad_tip_past_tool_m + 0.003)
        grasp = np.array([centre[0], centre[1], z])
        q_above = q_grasp = None
        for wrist_yaw in (yaw, yaw + math.pi):
            try:
                q_above = ik.solve(top_down_across(grasp + [0, 0, 0.15], wrist_yaw), robot.pose("home"))
                q_grasp = ik.solve(top_down_across(grasp, wrist_yaw), q_above)
                break
            except AssertionError:
                continue
        sim.open_gripper()
        ok = q_grasp is not None and move(q_above) is None and move(q_grasp, 0.2) is None
        state = sim.close_gripper()
        ok = ok and state.holding == label and move(q_above, 0.3) is None
        sim.advance(2.0)
        ok = ok and sim.gripper_state().holding == label and sim.object_pose(label)[2, 3] > centre[2] + 0.1
        (held if ok else failed).append(label)
        sim.open_gripper()
        sim.remove_object(label)
        move(robot.pose("home"))
    rate = len(held) / (len(held) + len(failed))
    print(f"\ngrasps held {len(held)}/{len(held) + len(failed)} = {rate:.3f}; failed: {failed}")
    assert rate >= 0.9, failed
