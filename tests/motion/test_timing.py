import numpy as np
import pytest

from manigpt_bt.errors import MotionError
from manigpt_bt.motion.timing import Trapezoid, time_parameterize, time_parameterize_curve

V = np.full(7, 0.8727)
A = np.array([1.0, 1, 1, 1, 10, 10, 10])


def _max_rates(trajectory):
    dt = np.diff(trajectory.times)
    velocity = np.abs(trajectory.velocities).max(axis=0)
    finite_velocity = (np.abs(np.diff(trajectory.positions, axis=0)) / dt[:, None]).max(axis=0)
    acceleration = (np.abs(np.diff(trajectory.velocities, axis=0)) / dt[:, None]).max(axis=0)
    return velocity, finite_velocity, acceleration


def test_waypoint_path_stays_within_the_gen3_limits_and_hits_every_waypoint():
    path = [np.zeros(7), np.full(7, 0.5), np.array([1.0, 0, 0, 0, 0, 0, 2.0])]
    trajectory = time_parameterize(path, V, A)
    velocity, finite_velocity, acceleration = _max_rates(trajectory)
    assert np.all(velocity <= V + 1e-9)
    assert np.all(finite_velocity <= V * 1.001)
    assert np.all(acceleration <= A * 1.001)
    for waypoint in path:
        assert np.min(np.linalg.norm(trajectory.positions - waypoint, axis=1)) < 1e-12
    assert np.allclose(trajectory.velocities[0], 0) and np.allclose(trajectory.velocities[-1], 0)
    assert np.all(np.diff(trajectory.times) > 0)


def test_the_limiting_joint_sets_the_duration():
    # Joint 1 moves 1 rad at 0.8727 rad/s and 1 rad/s²: 1.146 s cruising + accelerations.
    trajectory = time_parameterize([np.zeros(7), np.eye(7)[0]], V, A)
    profile = Trapezoid(1.0, 0.8727, 1.0)
    assert trajectory.duration_s == pytest.approx(profile.duration)
    assert profile.duration == pytest.approx(1.0 / 0.8727 + 0.8727, rel=1e-6)


def test_short_moves_use_a_triangular_profile():
    profile = Trapezoid(0.1, 0.8727, 1.0)
    assert profile.t_cruise == 0.0
    assert profile.duration == pytest.approx(2 * np.sqrt(0.1))


def test_dense_curve_does_not_stop_between_points():
    path = [np.full(7, s) for s in np.linspace(0.0, 0.6, 61)]
    trajectory = time_parameterize_curve(path, V, A)
    one_segment = time_parameterize([path[0], path[-1]], V, A)
    assert trajectory.duration_s == pytest.approx(one_segment.duration_s, rel=1e-6)
    velocity, _, _ = _max_rates(trajectory)
    assert np.all(velocity <= V + 1e-9)
    assert np.allclose(trajectory.positions[-1], path[-1])


def test_bad_inputs_say_what_was_expected():
    with pytest.raises(MotionError, match="velocity_scale"):
        time_parameterize([np.zeros(7)], V, A, velocity_scale=0.0)
    with pytest.raises(MotionError, match="empty path"):
        time_parameterize([], V, A)
