import numpy as np
import pinocchio as pin
import pytest

from manigpt_bt.errors import IKError, ManiGptError
from manigpt_bt.motion.collision import Obstacle
from manigpt_bt.motion.ik import IKOptions, IKSolver
from manigpt_bt.motion.pose import pose_error, pose_from_xyz_rpy


def test_forward_kinematics_matches_the_published_figures(arm, robot):
    # docs: tool frame at about (0, -0.025, 1.307) m at zero, (0.576, 0.002, 0.434) m at Home.
    assert np.allclose(arm.forward_kinematics(np.zeros(7)).translation, [0.0, -0.025, 1.307], atol=2e-3)
    assert np.allclose(arm.forward_kinematics(robot.pose("home")).translation, [0.576, 0.002, 0.434], atol=2e-3)


def test_round_trip_on_random_reachable_poses(arm, world, robot, rng):
    solver = IKSolver(arm, is_collision_free=world.is_valid, describe_collision=world.describe)
    home = robot.pose("home")
    for _ in range(40):
        q_true = arm.random_configuration(rng)
        if not world.is_valid(q_true):
            continue
        target = arm.forward_kinematics(q_true)
        result = solver.solve(target, home, rng)
        pos, rot = pose_error(arm.forward_kinematics(result.q), target)
        assert pos <= solver.options.position_tolerance_m
        assert rot <= solver.options.orientation_tolerance_rad
        assert arm.within_limits(result.q)
        assert result.collision_free is True and world.is_valid(result.q)


def test_the_current_configuration_is_tried_first(arm, robot, rng):
    # A pose reached from Home by a small motion is solved in the first attempt, near Home.
    home = robot.pose("home")
    target = arm.forward_kinematics(home + 0.05)
    result = IKSolver(arm).solve(target, home, rng)
    assert result.attempts == 1
    assert np.max(np.abs(result.q - home)) < 0.3


def test_unreachable_pose_raises_ik_error_saying_out_of_reach(arm, rng):
    with pytest.raises(IKError) as info:
        IKSolver(arm).solve(pose_from_xyz_rpy([2.0, 0.0, 0.5]), np.zeros(7), rng)
    assert "beyond the arm's reach" in str(info.value)
    assert info.value.reason == "that is out of my reach"


def test_pose_within_reach_but_infeasible_reports_the_residual(arm, rng):
    # Inside the reach sphere but in the base link's own column: no orientation fits there.
    solver = IKSolver(arm, IKOptions(max_attempts=5, time_budget_s=0.05))
    with pytest.raises(IKError) as info:
        solver.solve(pose_from_xyz_rpy([0.0, 0.0, -0.6]), np.zeros(7), rng)
    assert "no IK solution" in str(info.value) and "best residual" in str(info.value)


def test_every_solution_colliding_is_reported_with_what_it_hits(arm, robot, rng):
    from manigpt_bt.motion.collision import CollisionWorld

    world = CollisionWorld(arm)
    target = arm.forward_kinematics(robot.pose("home"))
    # A box around the target tool pose: every solution puts the hand inside it.
    world.set_obstacles([Obstacle("box", "box", pin.SE3(np.eye(3), target.translation), (0.1, 0.1, 0.1))])
    solver = IKSolver(arm, IKOptions(max_attempts=5), is_collision_free=world.is_valid,
                      describe_collision=world.describe)
    with pytest.raises(IKError) as info:
        solver.solve(target, robot.pose("home"), rng)
    assert "collides" in str(info.value) and "box" in str(info.value)
    assert isinstance(info.value, ManiGptError)
