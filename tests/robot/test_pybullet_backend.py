"""PyBulletBackend: non-blocking tracking within limits, refusals, cancel, grasps, camera,
and every catalogue object resting on the table."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from manigpt_bt.errors import ConfigError, RobotError
from manigpt_bt.motion.trajectory import JointTrajectory
from manigpt_bt.robot.backend import CameraFrame, RobotBackend, joint_interpolation
from manigpt_bt.robot.config import load_robot_config
from manigpt_bt.robot.pybullet_backend import PyBulletBackend
from manigpt_bt.robot.scenes import load_catalogue

from .ik_for_tests import TestArmIK, top_down


def test_is_a_robot_backend_with_a_scene(make_sim):
    sim = make_sim("kitchen", seed=3)
    assert isinstance(sim, RobotBackend)
    assert sim.scene_description == "a kitchen"
    labels = sim.scene_labels()
    assert len(labels) == 6 and set(labels) <= set(load_catalogue().labels())
    objects = {o.label: o for o in sim.scene_objects()}
    assert sorted(objects) == labels
    ws = sim.robot.workspace
    for obj in objects.values():
        x, y, z = obj.base_T_object[:3, 3]
        assert ws.x_range_m[0] - 0.01 <= x <= ws.x_range_m[1] + 0.01 and ws.y_range_m[0] - 0.01 <= y <= ws.y_range_m[1] + 0.01
        assert z == pytest.approx(obj.extent_m[2] / 2, abs=0.005)  # resting on the table top
    assert sim.health().ok


def test_execute_is_non_blocking_and_reaches_the_goal(make_sim, robot):
    sim = make_sim()
    start = sim.joint_positions()
    np.testing.assert_allclose(start, robot.pose("home"), atol=1e-3)
    trajectory = joint_interpolation(start, robot.pose("observe"), robot)
    handle = sim.execute(trajectory)
    assert not handle.done()  # returned at once; the arm is still on its way
    assert handle.wait(60.0)
    assert handle.error is None
    np.testing.assert_allclose(sim.joint_positions(), robot.pose("observe"), atol=0.01)
    assert sim.sim_time_s >= trajectory.duration_s


def test_limits_and_start_are_checked_before_moving(make_sim, robot):
    sim = make_sim()
    q0 = sim.joint_positions()
    too_far = q0.copy()
    too_far[1] = 2.5  # joint_2 is limited to ±2.24 rad
    times = np.array([0.0, 10.0])
    with pytest.raises(RobotError, match="joint_2.*outside its limits"):
        sim.execute(JointTrajectory(times, np.stack([q0, too_far]), np.zeros((2, 7))))
    fast = q0.copy()
    fast[4] += 1.0  # 1 rad in 0.5 s is 2 rad/s, above 0.8727 rad/s
    with pytest.raises(RobotError, match="joint_5.*exceeds the limit"):
        sim.execute(JointTrajectory(np.array([0.0, 0.5]), np.stack([q0, fast]), np.zeros((2, 7))))
    elsewhere = robot.pose("retract")
    with pytest.raises(RobotError, match="starts .* away from the current position"):
        sim.execute(joint_interpolation(elsewhere, robot.pose("home"), robot))
    with pytest.raises(RobotError, match="shape"):
        sim.execute(JointTrajectory(times, np.zeros((2, 6)), np.zeros((2, 6))))
    np.testing.assert_allclose(sim.joint_positions(), q0, atol=1e-3)  # nothing moved


def test_cancel_stops_the_arm_part_way(make_sim, robot):
    sim = make_sim()
    start, goal = sim.joint_positions(), robot.pose("observe")
    handle = sim.execute(joint_interpolation(start, goal, robot))
    sim.advance(2.0)
    handle.cancel()
    assert handle.done() and handle.error == "cancelled"
    sim.advance(0.5)
    q = sim.joint_positions()
    assert np.all(np.abs(sim.joint_velocities()) < 0.05)
    progress = np.linalg.norm(q - start) / np.linalg.norm(goal - start)
    assert 0.05 < progress < 0.9


def test_new_trajectory_preempts_and_stop_ends(make_sim, robot):
    sim = make_sim()
    first = sim.execute(joint_interpolation(sim.joint_positions(), robot.pose("observe"), robot))
    sim.advance(0.5)
    second = sim.execute(joint_interpolation(sim.joint_positions(), robot.pose("home"), robot))
    assert first.done() and first.error == "preempted"
    sim.stop()
    assert second.done() and second.error == "stopped"


def test_grasp_lifts_and_releases_a_can(make_sim, robot, scene_file):
    path = scene_file("scenes:\n  test:\n    description: a test table\n    objects:\n"
                      "      - {label: soda can, xy_m: [0.45, 0.05], yaw_rad: 0.0}\n")
    sim = make_sim("test", scenes_file=path)
    ik = TestArmIK(robot)
    can = sim.object_pose("soda can")[:3, 3]
    grasp_at = can.copy()
    grasp_at[2] = 2 * can[2] - 0.025  # pads 25 mm below the rim: the palm stays above the can

    def move(q, speed=0.5):
        handle = sim.execute(joint_interpolation(sim.joint_positions(), q, robot, speed_fraction=speed))
        assert handle.wait(60.0) and handle.error is None, handle.error

    q_above = ik.solve(top_down(grasp_at + [0, 0, 0.15]), robot.pose("home"))
    move(q_above)
    move(ik.solve(top_down(grasp_at), q_above), speed=0.2)
    np.testing.assert_allclose(sim.tool_pose()[:3, 3], grasp_at, atol=0.01)
    state = sim.close_gripper()
    assert state.grasped and state.holding == "soda can"
    assert state.width_m == pytest.approx(0.066, abs=0.004)  # the can's diameter, pads pressed in a little
    move(q_above, speed=0.3)
    sim.advance(2.0)
    assert sim.gripper_state().holding == "soda can"
    assert sim.object_pose("soda can")[2, 3] > can[2] + 0.12  # lifted with the gripper, not slipping
    move(ik.solve(top_down(grasp_at + [0.0, -0.1, 0.002]), q_above), speed=0.2)  # set it down 10 cm over
    released = sim.open_gripper()
    assert not released.grasped and released.width_m > 0.08
    sim.advance(1.0)
    np.testing.assert_allclose(sim.object_pose("soda can")[:3, 3], can + [0.0, -0.1, 0.0], atol=0.01)


def test_a_grip_too_weak_for_the_weight_lets_the_object_slip(make_sim, robot, scene_file):
    weak = load_robot_config()
    # 1 N of grip holds at most 2 × 1.2 × 0.5 × 1 N = 1.2 N of a 3.6 N can.
    object.__setattr__(weak, "gripper", dataclasses.replace(weak.gripper, force_n=1.0))
    path = scene_file("scenes:\n  test:\n    description: a test table\n    objects:\n"
                      "      - {label: soda can, xy_m: [0.45, 0.05], yaw_rad: 0.0}\n")
    sim = PyBulletBackend(weak, "test", scenes_file=path, real_time_factor=0.0)
    try:
        ik = TestArmIK(weak)
        can = sim.object_pose("soda can")[:3, 3]
        grasp_at = np.array([can[0], can[1], 2 * can[2] - 0.025])
        q_above = ik.solve(top_down(grasp_at + [0, 0, 0.15]), weak.pose("home"))
        for q, speed in ((q_above, 0.5), (ik.solve(top_down(grasp_at), q_above), 0.2)):
            sim.execute(joint_interpolation(sim.joint_positions(), q, weak, speed_fraction=speed)).wait(60.0)
        assert sim.close_gripper().holding == "soda can"  # both pads touch it
        sim.execute(joint_interpolation(sim.joint_positions(), q_above, weak, speed_fraction=0.3)).wait(60.0)
        sim.advance(1.0)
        assert sim.gripper_state().holding is None  # it slipped out
        assert sim.object_pose("soda can")[2, 3] < can[2] + 0.05
    finally:
        sim.close()


def test_closing_on_nothing_reports_no_grasp(make_sim):
    sim = make_sim()
    state = sim.close_gripper()
    assert not state.grasped and state.holding is None and state.width_m < 0.002
    with pytest.raises(RobotError, match="outside the stroke"):
        sim.open_gripper(0.2)


def test_capture_gives_rgbd_and_segmentation_of_the_scene(make_sim, robot):
    sim = make_sim("office", seed=1)
    handle = sim.execute(joint_interpolation(sim.joint_positions(), robot.pose("observe"), robot))
    assert handle.wait(60.0) and handle.error is None
    frame = sim.capture()
    assert isinstance(frame, CameraFrame)
    assert frame.rgb.shape == (480, 640, 3) and frame.rgb.dtype == np.uint8
    assert frame.depth.shape == (480, 640) and frame.depth.dtype == np.float32
    np.testing.assert_allclose(frame.K, robot.camera.intrinsics())
    # Looking straight down from 0.66 m above the table top.
    np.testing.assert_allclose(frame.base_T_camera[:3, 2], [0, 0, -1], atol=0.01)
    assert frame.base_T_camera[2, 3] == pytest.approx(0.66, abs=0.01)
    table_pixels = frame.segmentation == -1
    assert np.median(frame.depth[table_pixels]) == pytest.approx(0.66, abs=0.05)
    seen = {frame.labels[i] for i in np.unique(frame.segmentation) if i >= 0}
    assert seen == set(sim.scene_labels())  # the observation pose sees every object


def test_every_catalogue_object_rests_on_the_table(make_sim):
    sim = make_sim("kitchen")
    for label in sim.scene_labels():
        sim.remove_object(label)
    catalogue = load_catalogue()
    for label in catalogue.labels():
        spec = catalogue.get(label)
        sim.add_object(label, (0.45, 0.0), yaw_rad=0.4)
        sim.advance(0.6)
        pose = sim.object_pose(label)
        assert pose[2, 3] == pytest.approx(spec.height_m / 2, abs=0.004), label
        assert np.linalg.norm(pose[:2, 3] - [0.45, 0.0]) < 0.01, label
        assert pose[2, 2] > 0.999, label  # still upright
        sim.remove_object(label)


def test_unknown_scene_and_object_are_clear_errors(make_sim):
    with pytest.raises(ConfigError, match="unknown scene 'kitchn'; did you mean 'kitchen'"):
        make_sim("kitchn")
    sim = make_sim()
    with pytest.raises(RobotError, match="no object 'unicorn' in the scene"):
        sim.object_pose("unicorn")


def test_close_is_idempotent_and_later_calls_fail_clearly(make_sim):
    sim = make_sim()
    sim.close()
    sim.close()
    assert not sim.health().ok
    with pytest.raises(RobotError, match="closed"):
        sim.joint_positions()


def _run_and_record(sim, robot) -> tuple[float, np.ndarray, float]:
    """One arm move, a close on nothing, an open: the simulated time, the arm and the width after."""
    handle = sim.execute(joint_interpolation(sim.joint_positions(), robot.pose("observe"), robot))
    assert handle.wait(60.0) and handle.error is None
    sim.close_gripper(0.0)
    state = sim.open_gripper()
    return sim.sim_time_s, sim.joint_positions(), state.width_m


def test_as_fast_as_possible_runs_are_lock_step_and_reproducible(make_sim, robot):
    # The controller's computing takes no simulated time and each command starts at an instant
    # that does not depend on the CPU: two runs of the same commands end in the same state.
    runs = [_run_and_record(make_sim("kitchen", seed=5), robot) for _ in range(2)]
    assert runs[0][0] == runs[1][0]
    np.testing.assert_array_equal(runs[0][1], runs[1][1])
    assert runs[0][2] == runs[1][2]
    sim = make_sim("kitchen", seed=5)
    before = sim.sim_time_s
    import time

    time.sleep(0.2)  # idle: nothing moves, so no simulated time passes
    assert sim.sim_time_s == before


def test_settling_after_a_command_ends_once_everything_is_at_rest(make_sim, robot):
    from manigpt_bt.robot.pybullet_backend import SETTLE_AFTER_S

    sim = make_sim("kitchen", seed=5)
    trajectory = joint_interpolation(sim.joint_positions(), robot.pose("observe"), robot)
    assert sim.execute(trajectory).wait(60.0)
    # Read once the settling has ended: well before its cap, the arm and the objects being at rest.
    assert trajectory.duration_s < sim.sim_time_s < trajectory.duration_s + SETTLE_AFTER_S
