import numpy as np
import pinocchio as pin
import pytest

from manigpt_bt.errors import PlanningError
from manigpt_bt.motion.facade import Motion, obstacle_from
from manigpt_bt.perception.detection import Detection


@pytest.fixture(scope="module")
def motion(robot):
    return Motion(robot)


def test_plan_line_keeps_the_tool_on_the_straight_line_within_the_speed_limit(motion, robot):
    home = robot.pose("home")
    base_T_start = motion.forward_kinematics(home)
    base_T_goal = pin.SE3(base_T_start.rotation, base_T_start.translation + np.array([0.0, 0.0, -0.15]))
    trajectory = motion.plan_line(base_T_goal, home)
    points = np.array([motion.forward_kinematics(q).translation for q in trajectory.positions])
    offsets = points - base_T_start.translation
    assert np.max(np.linalg.norm(offsets[:, :2], axis=1)) < 2e-3  # no sideways drift
    assert points[-1] == pytest.approx(base_T_goal.translation, abs=1e-3)
    speeds = np.linalg.norm(np.diff(points, axis=0), axis=1) / np.diff(trajectory.times)
    assert speeds.max() <= motion.options.cartesian.max_speed_m_s * 1.05
    assert np.all(np.abs(trajectory.velocities) <= robot.max_velocity_rad_s + 1e-9)


def test_plan_line_into_the_table_says_so(motion, robot):
    home = robot.pose("home")
    base_T_start = motion.forward_kinematics(home)
    base_T_goal = pin.SE3(base_T_start.rotation, np.array([*base_T_start.translation[:2], -0.05]))
    with pytest.raises(PlanningError, match="hits the table"):
        motion.plan_line(base_T_goal, home)


def test_plan_to_pose_reaches_the_pose(motion, robot):
    home = robot.pose("home")
    target = motion.forward_kinematics(robot.pose("handover"))
    trajectory = motion.plan_to_pose(target, home)
    assert np.allclose(trajectory.positions[0], home)
    reached = motion.forward_kinematics(trajectory.positions[-1])
    assert np.linalg.norm(reached.translation - target.translation) < 1e-3


def test_detections_become_oriented_boxes():
    det = Detection(label="book", score=1.0, bbox=(0, 0, 1, 1), mask=None, position=np.array([0.5, 0.1, 0.02]),
                    extent=np.array([0.2, 0.2, 0.04]), yaw_rad=np.pi / 4,
                    oriented_extent=np.array([0.24, 0.16, 0.04]))
    ob = obstacle_from(det)
    assert ob.name == "book" and ob.kind == "box" and ob.size_m == pytest.approx((0.24, 0.16, 0.04))
    assert ob.base_T_obstacle.rotation[:, 0] == pytest.approx([np.sqrt(0.5), np.sqrt(0.5), 0.0])


def backed_away(robot, size_m: float) -> tuple[Motion, np.ndarray, list[np.ndarray]]:
    """Plan home → retract with a box of ``size_m`` around the fingers at home.

    Returns the motion, the tool position at home and the path.
    """
    from manigpt_bt.motion.collision import Obstacle

    motion = Motion(robot)
    home = robot.pose("home")
    base_T_tool = motion.forward_kinematics(home)
    motion.world.set_obstacles([motion._table_obstacle(),
                                Obstacle("sponge", "box", pin.SE3(np.eye(3), base_T_tool.translation), (size_m,) * 3)])
    assert not motion.world.is_valid(home)
    return motion, base_T_tool.translation, motion.plan_path(robot.pose("retract"), home)


def test_an_arm_touching_an_object_backs_away_before_planning(robot):
    # A box the open fingers straddle and touch, as after a grasp that failed around it.
    motion, tool_at_home, path = backed_away(robot, 0.08)
    assert np.allclose(path[0], robot.pose("home")) and np.allclose(path[-1], robot.pose("retract"))
    away = motion.forward_kinematics(path[1]).translation
    assert np.linalg.norm(away - tool_at_home) == pytest.approx(0.08, abs=2e-3)
    assert all(motion.world.is_valid(q) for q in path[1:])


def test_backing_away_goes_farther_when_the_first_distance_is_not_enough(robot):
    # A big box around the fingers (a pushed object pressed against them): 8 cm back is still inside it.
    motion, tool_at_home, path = backed_away(robot, 0.2)
    away = motion.forward_kinematics(path[1]).translation
    assert np.linalg.norm(away - tool_at_home) > 0.1
    assert all(motion.world.is_valid(q) for q in path[1:])


def test_planned_corners_are_blended_and_the_timed_trajectory_is_checked(robot):
    from manigpt_bt.motion.timing import off_path_samples, time_optimal

    motion = Motion(robot)
    home, handover = robot.pose("home"), robot.pose("handover")
    corner = (home + handover) / 2 + np.array([0.4, -0.3, 0.0, 0.3, 0.0, 0.0, 0.0])
    path = [home, corner, handover]
    assert all(motion.world.is_valid(q) for q in path)
    blended = motion.time_path(path)
    stops = time_optimal(path, robot.max_velocity_rad_s, robot.max_acceleration_rad_s2)
    assert motion.last_timing["blend_radius_rad"] > 0 and motion.last_timing["checked_samples"] > 0
    assert blended.duration_s < stops.duration_s
    # Every sample off the checked segments was checked: make them all collide, and the
    # trajectory falls back to stopping at the corner, exactly on the segments.
    checked = []
    real = motion.world.is_valid
    motion.world.is_valid = lambda q: checked.append(q) or False
    try:
        fallback = motion.time_path(path)
    finally:
        motion.world.is_valid = real
    assert motion.last_timing["blend_radius_rad"] == 0.0
    assert len(checked) == motion.options.blend_attempts  # one failing sample per radius tried
    assert len(off_path_samples(fallback, path, tolerance_rad=1e-9)) == 0
    assert fallback.duration_s == pytest.approx(stops.duration_s)
