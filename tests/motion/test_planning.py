import numpy as np
import pinocchio as pin
import pytest

from manigpt_bt.errors import PlanningError
from manigpt_bt.motion.collision import CollisionOptions, CollisionWorld, Obstacle
from manigpt_bt.motion.planning import JointPlanner, PlannerOptions, _segment_valid, plan_joint_path


def _wall(state):
    # A wall x in [-0.1, 0.1] with a gap only near y = 0.9 (toy 2-D space).
    x, y = state
    return not (abs(x) < 0.1 and y < 0.8)


def test_ompl_wrapper_goes_around_a_wall_on_a_toy_space():
    lo, hi = np.full(2, -1.0), np.full(2, 1.0)
    # The toy wall has no padding, so the planner checks edges as finely as the test does.
    options = PlannerOptions(validity_resolution_rad=0.005)
    path = plan_joint_path(np.array([-0.8, 0.0]), np.array([0.8, 0.0]), _wall, lo, hi, options, seed=3)
    assert np.allclose(path[0], [-0.8, 0.0]) and np.allclose(path[-1], [0.8, 0.0])
    assert len(path) >= 3  # the straight line is blocked
    for a, b in zip(path[:-1], path[1:], strict=False):
        assert _segment_valid(a, b, _wall, 0.01)
    assert max(p[1] for p in path) > 0.8  # it went through the gap


def test_ompl_wrapper_reports_an_unsolvable_query():
    closed = lambda s: abs(s[0]) >= 0.1  # noqa: E731 - a wall with no gap
    with pytest.raises(PlanningError, match="no collision-free path"):
        plan_joint_path(np.array([-0.8, 0.0]), np.array([0.8, 0.0]), closed, np.full(2, -1.0), np.full(2, 1.0),
                        seed=3)


@pytest.fixture
def blocked(arm, robot):
    """Home and a goal on the other side of a box that the straight joint line passes through."""
    world = CollisionWorld(arm)
    exact = CollisionWorld(arm, CollisionOptions(obstacle_padding_m=0.0))  # the true shapes, for checking
    start = robot.pose("home")
    goal = start.copy()
    goal[0] += 1.6  # swing joint 1: the hand sweeps an arc over the table
    mid = start.copy()
    mid[0] += 0.8
    hand = arm.forward_kinematics(mid).translation
    box = Obstacle("box", "box", pin.SE3(np.eye(3), hand), (0.12, 0.12, 0.12))
    world.set_obstacles([box])
    exact.set_obstacles([box])
    return world, exact, start, goal


def test_planner_goes_around_an_obstacle_that_blocks_the_straight_line(blocked):
    world, exact, start, goal = blocked
    assert world.is_valid(start) and world.is_valid(goal)
    assert not _segment_valid(start, goal, exact.is_valid, 0.02)
    path = JointPlanner(world).plan(start, goal, seed=7)
    assert np.allclose(path[0], start) and np.allclose(path[-1], goal)
    assert len(path) >= 3
    # Checked against the unpadded shapes 4x finer than the planner's resolution: the padding
    # is what covers the motion between the planner's checks.
    for a, b in zip(path[:-1], path[1:], strict=False):
        assert _segment_valid(a, b, exact.is_valid, 0.01)


def test_start_in_collision_is_reported_with_what_it_hits(blocked, arm):
    world, _, start, goal = blocked
    inside = next(q for q in (start + (goal - start) * k / 20 for k in range(21)) if not world.is_valid(q))
    with pytest.raises(PlanningError, match="start configuration collides with the box"):
        JointPlanner(world).plan(inside, goal)


def test_goal_outside_the_joint_limits_names_the_joint(world, robot):
    goal = robot.pose("home")
    goal[1] = 3.0  # joint_2 is limited to +-2.24 rad
    with pytest.raises(PlanningError, match=r"limits of joints \[2\]"):
        JointPlanner(world).plan(robot.pose("home"), goal)


def test_a_query_plans_the_same_path_whatever_ran_before(blocked):
    # OMPL's seed generator is reseeded from the query's seed: history does not change the path.
    world, _, start, goal = blocked
    planner = JointPlanner(world)
    first = planner.plan(start, goal, seed=11)
    planner.plan(goal, start, seed=12)  # another query in between draws other numbers
    again = planner.plan(start, goal, seed=11)
    assert len(first) == len(again)
    for a, b in zip(first, again, strict=True):
        np.testing.assert_array_equal(a, b)
