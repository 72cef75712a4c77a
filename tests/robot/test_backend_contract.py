"""One set of tests every RobotBackend must pass, run against the pybullet backend and against
KortexBackend on a double of the kortex_api session; then what is particular to the Kortex one.

Motions are short joint-space moves from the current position (about a second of arm time);
the simulator runs in real time here so that "stop during a motion" means what it says.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from kortex_double import FakeCameraDouble, FakeGen3Double, FakeKortexApiDouble  # noqa: E402

from manigpt_bt.errors import PerceptionError, RobotError, UsageError  # noqa: E402
from manigpt_bt.motion.trajectory import JointTrajectory  # noqa: E402
from manigpt_bt.robot.backend import GripperState, RobotBackend, joint_interpolation  # noqa: E402
from manigpt_bt.robot.config import load_robot_config  # noqa: E402
from manigpt_bt.robot.kortex_backend import KortexBackend, KortexConfig, wrap_near  # noqa: E402

ROBOT = load_robot_config()


def make_pybullet():
    from manigpt_bt.robot.pybullet_backend import PyBulletBackend

    return PyBulletBackend(ROBOT, "kitchen", 0, real_time_factor=1.0)


def make_kortex(arm: FakeGen3Double | None = None, camera=None):
    arm = arm or FakeGen3Double(ROBOT.pose("home"))
    backend = KortexBackend(ROBOT, KortexConfig(), api=FakeKortexApiDouble(arm),
                            camera=camera or FakeCameraDouble(ROBOT.camera.width_px, ROBOT.camera.height_px))
    backend.arm_double = arm
    return backend


@pytest.fixture(params=["pybullet", "kortex"])
def backend(request):
    factory = make_pybullet if request.param == "pybullet" else make_kortex
    with factory() as b:
        yield b


def move(backend, joint: int, delta_rad: float, speed_fraction: float = 0.5) -> tuple[JointTrajectory, np.ndarray]:
    start = backend.joint_positions()
    goal = start.copy()
    goal[joint] += delta_rad
    return joint_interpolation(start, goal, ROBOT, speed_fraction=speed_fraction), goal


# -- the contract -----------------------------------------------------------------------------
def test_is_a_robot_backend_with_seven_joints_within_limits(backend):
    assert isinstance(backend, RobotBackend)
    q = backend.joint_positions()
    assert q.shape == (7,)
    assert np.all(q >= ROBOT.lower_limits_rad - 1e-6) and np.all(q <= ROBOT.upper_limits_rad + 1e-6)
    np.testing.assert_allclose(q, ROBOT.pose("home"), atol=0.02)
    assert backend.health().ok


def test_execute_returns_at_once_and_reaches_the_goal(backend):
    trajectory, goal = move(backend, 0, 0.25)
    started = time.monotonic()
    handle = backend.execute(trajectory)
    assert time.monotonic() - started < 0.2 and not handle.done()
    assert handle.wait(trajectory.duration_s + 5.0)
    assert handle.error is None
    np.testing.assert_allclose(backend.joint_positions(), goal, atol=0.02)


def test_trajectories_outside_the_limits_or_not_from_here_are_refused_before_moving(backend):
    q0 = backend.joint_positions()
    too_far, _ = move(backend, 1, 5.0)  # joint_2 is limited to about ±2.41 rad
    with pytest.raises(RobotError, match="outside its limits"):
        backend.execute(too_far)
    elsewhere = joint_interpolation(q0 + 0.3, q0 + 0.4, ROBOT)
    with pytest.raises(RobotError, match="away from the current position"):
        backend.execute(elsewhere)
    too_fast = JointTrajectory(np.array([0.0, 0.1]), np.stack([q0, q0 + [0.5, 0, 0, 0, 0, 0, 0]]), np.zeros((2, 7)))
    with pytest.raises(RobotError, match="exceeds the limit"):
        backend.execute(too_fast)
    np.testing.assert_allclose(backend.joint_positions(), q0, atol=0.01)


def test_stop_during_a_motion_holds_the_arm_where_it_is(backend):
    trajectory, goal = move(backend, 0, 0.8)
    handle = backend.execute(trajectory)
    time.sleep(0.6)
    backend.stop()
    assert handle.wait(2.0) and handle.error == "stopped"
    time.sleep(0.3)
    held = backend.joint_positions()
    time.sleep(0.3)
    np.testing.assert_allclose(backend.joint_positions(), held, atol=0.01)
    assert abs(held[0] - goal[0]) > 0.1  # it did not carry on to the goal


def test_cancel_ends_only_that_motion(backend):
    trajectory, _ = move(backend, 0, 0.6)
    handle = backend.execute(trajectory)
    time.sleep(0.3)
    handle.cancel()
    assert handle.wait(2.0) and handle.error == "cancelled"
    trajectory, goal = move(backend, 0, 0.1)
    second = backend.execute(trajectory)
    assert second.wait(trajectory.duration_s + 5.0) and second.error is None


def test_a_new_trajectory_preempts_the_one_in_flight(backend):
    first_trajectory, _ = move(backend, 0, 0.6)
    first = backend.execute(first_trajectory)
    time.sleep(0.3)
    trajectory, goal = move(backend, 0, -0.1)
    second = backend.execute(trajectory)
    assert first.wait(1.0) and first.error == "preempted"
    assert second.wait(trajectory.duration_s + 5.0) and second.error is None
    np.testing.assert_allclose(backend.joint_positions(), goal, atol=0.03)


def test_gripper_opens_and_closes_on_nothing(backend):
    opened = backend.open_gripper()
    assert isinstance(opened, GripperState)
    assert opened.width_m == pytest.approx(ROBOT.gripper.max_width_m, abs=0.004)
    closed = backend.close_gripper()
    assert closed.width_m < 0.01 and not closed.grasped
    assert backend.gripper_state().width_m == pytest.approx(closed.width_m, abs=0.002)
    with pytest.raises(RobotError, match="outside the stroke"):
        backend.open_gripper(0.5)


def test_capture_gives_an_rgbd_frame_with_the_camera_pose(backend):
    frame = backend.capture()
    h, w = ROBOT.camera.height_px, ROBOT.camera.width_px
    assert frame.rgb.shape == (h, w, 3) and frame.rgb.dtype == np.uint8
    assert frame.depth.shape == (h, w) and frame.depth.dtype == np.float32
    assert frame.K.shape == (3, 3) and frame.base_T_camera.shape == (4, 4)
    np.testing.assert_allclose(frame.base_T_camera[3], [0, 0, 0, 1])
    assert 0.1 < frame.base_T_camera[2, 3] < 1.5  # the wrist camera is above the table at home


def test_close_twice_is_safe(backend):
    backend.close()
    backend.close()
    with pytest.raises(RobotError):
        backend.joint_positions()


# -- Kortex only ------------------------------------------------------------------------------
def test_missing_kortex_api_says_how_to_install_it(monkeypatch):
    monkeypatch.setitem(sys.modules, "kortex_api", None)  # import kortex_api now raises ImportError
    with pytest.raises(RobotError, match="not on PyPI.*pip install kortex_api"):
        KortexBackend(ROBOT).connect()


def test_wrong_credentials_or_no_route_are_robot_errors():
    arm = FakeGen3Double(ROBOT.pose("home"), password="s3cret")
    with pytest.raises(RobotError, match="cannot open a Kortex session"):
        make_kortex(arm).connect()
    arm = FakeGen3Double(ROBOT.pose("home"))
    arm.reachable = False
    with pytest.raises(RobotError, match="192.168.1.10:10000"):
        make_kortex(arm).connect()


def test_credentials_file(tmp_path):
    path = tmp_path / "arm"
    path.write_text("operator:pa:ss\n")
    config = KortexConfig.from_args("10.0.0.5", path, "realsense")
    assert (config.address, config.username, config.password, config.camera) == ("10.0.0.5", "operator", "pa:ss",
                                                                                  "realsense")
    path.write_text("no separator\n")
    with pytest.raises(UsageError, match="user:password"):
        KortexConfig.from_args("10.0.0.5", path)


def test_session_is_closed_and_notifications_unsubscribed_on_exit():
    arm = FakeGen3Double(ROBOT.pose("home"))
    with make_kortex(arm):
        assert arm.sessions_open == 1 and len(arm.listeners) == 1
    assert arm.sessions_open == 0 and not arm.listeners and arm.stops == 1


def test_angles_are_unwrapped_near_the_home_branch():
    # The arm reports joint_3 at 181° (home is ~180°): that is +3.159 rad, not -3.124 rad.
    assert wrap_near(np.radians(181.0), 3.14) == pytest.approx(np.radians(181.0))
    assert wrap_near(np.radians(330.0), 0.0) == pytest.approx(np.radians(-30.0))
    arm = FakeGen3Double(ROBOT.pose("home"))
    arm.angles_deg[2] = 181.0
    arm.angles_deg[3] = 230.0  # joint_4 at -130°
    with make_kortex(arm) as backend:
        q = backend.joint_positions()
    assert q[2] == pytest.approx(np.radians(181.0)) and q[3] == pytest.approx(np.radians(-130.0))


def test_waypoints_are_degrees_in_0_360_with_durations_that_add_up():
    with make_kortex() as backend:
        trajectory, goal = move(backend, 3, 0.3)
        handle = backend.execute(trajectory)
        assert handle.wait(trajectory.duration_s + 5)
        sent = backend.arm_double.executed[0]
    durations = [wp.angular_waypoint.duration for wp in sent.waypoints]
    assert sum(durations) == pytest.approx(trajectory.duration_s, abs=1e-6)
    assert all(d >= 0.1 - 1e-9 for d in durations[:-1])  # resampled to at most one per 0.1 s
    last = np.asarray(sent.waypoints[-1].angular_waypoint.angles)
    assert np.all((last >= 0) & (last < 360))
    np.testing.assert_allclose(last, np.degrees(goal) % 360, atol=1e-6)


def test_a_trajectory_the_arm_rejects_is_a_robot_error_and_nothing_moves():
    arm = FakeGen3Double(ROBOT.pose("home"))
    arm.reject_next_trajectory = True
    with make_kortex(arm) as backend:
        trajectory, _ = move(backend, 0, 0.2)
        with pytest.raises(RobotError, match="collide with the base"):
            backend.execute(trajectory)
    assert arm.executed == []


def test_an_arm_in_fault_is_unhealthy_and_refuses_motions():
    arm = FakeGen3Double(ROBOT.pose("home"))
    with make_kortex(arm) as backend:
        arm.fault = True
        health = backend.health()
        assert not health.ok and health.details["arm_state"] == "ARMSTATE_IN_FAULT"
        trajectory, _ = move(backend, 0, 0.2)
        with pytest.raises(RobotError, match="in fault"):
            backend.execute(trajectory)


def test_losing_the_link_ends_motions_and_fails_later_calls():
    arm = FakeGen3Double(ROBOT.pose("home"))
    backend = make_kortex(arm)
    with backend:
        trajectory, _ = move(backend, 0, 0.6)
        handle = backend.execute(trajectory)
        backend._api.router_error_callback(RuntimeError("connection reset"))
        assert handle.wait(1.0) and handle.error == "the connection to the arm was lost"
        with pytest.raises(RobotError, match="link to the arm failed"):
            backend.joint_positions()


def test_closing_on_an_object_reports_a_grasp():
    arm = FakeGen3Double(ROBOT.pose("home"))
    with make_kortex(arm) as backend:
        backend.open_gripper()
        arm.object_width_m = 0.04
        state = backend.close_gripper()
    assert state.grasped and state.width_m == pytest.approx(0.04, abs=0.003)


def test_no_camera_is_a_perception_error():
    arm = FakeGen3Double(ROBOT.pose("home"))
    backend = KortexBackend(ROBOT, KortexConfig(), api=FakeKortexApiDouble(arm))
    with backend:
        with pytest.raises(PerceptionError, match="--camera realsense"):
            backend.capture()


def test_closing_on_an_object_already_held_returns_at_once():
    arm = FakeGen3Double(ROBOT.pose("home"))
    with make_kortex(arm) as backend:
        arm.gripper = 1.0 - 0.03 / ROBOT.gripper.max_width_m  # fingers already on a 3 cm object
        arm.object_width_m = 0.03
        started = time.monotonic()
        state = backend.close_gripper()
    assert time.monotonic() - started < 2.0
    assert state.grasped and state.width_m == pytest.approx(0.03, abs=0.002)
