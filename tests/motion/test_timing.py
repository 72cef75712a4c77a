import numpy as np
import pytest

from manigpt_bt.errors import MotionError
from manigpt_bt.motion.timing import (
    LIMIT_MARGIN,
    Trapezoid,
    off_path_samples,
    time_optimal,
    time_parameterize,
    time_parameterize_curve,
)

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
    # Joint 1 moves 1 rad at 0.8727 rad/s and 1 rad/s²: the time-optimal motion is the trapezoid
    # (1.146 s cruising + accelerations); TOPP-RA gets within its grid of it, at 98 % of the limits.
    trajectory = time_parameterize([np.zeros(7), np.eye(7)[0]], V, A)
    profile = Trapezoid(1.0, 0.8727 * LIMIT_MARGIN, 1.0 * LIMIT_MARGIN)
    assert profile.duration <= trajectory.duration_s <= profile.duration * 1.02
    assert Trapezoid(1.0, 0.8727, 1.0).duration == pytest.approx(1.0 / 0.8727 + 0.8727, rel=1e-6)


def test_blending_rounds_corners_faster_within_the_limits():
    path = [np.zeros(7), np.array([1.5, 0, 0, 0, 0, 0, 0.0]), np.array([1.5, 1.5, 0, 0, 0, 0, 0.0]),
            np.array([0.5, 1.5, 1.0, 0, 0, 0, 0.0])]
    stops = time_optimal(path, V, A)
    blended = time_optimal(path, V, A, blend_radius_rad=0.4)
    assert blended.duration_s < 0.9 * stops.duration_s
    velocity, finite_velocity, acceleration = _max_rates(blended)
    assert np.all(velocity <= V + 1e-9) and np.all(finite_velocity <= V * 1.001)
    assert np.all(acceleration <= A * 1.01)
    assert np.allclose(blended.positions[0], path[0]) and np.allclose(blended.positions[-1], path[-1])
    assert np.allclose(blended.velocities[[0, -1]], 0)
    # It leaves the checked segments (by more than 1 mm-rad) only near the corners: the spline's
    # ripple past the blends dies out within another radius.
    off = off_path_samples(blended, path)
    assert len(off) > 0
    corners = np.array(path[1:-1])
    assert np.all(np.min(np.linalg.norm(off[:, None] - corners[None], axis=2), axis=1) <= 2 * 0.4)
    assert len(off_path_samples(stops, path)) == 0


def test_straight_and_rest_to_rest_trajectories_stay_on_the_segments():
    path = [np.zeros(7), np.full(7, 0.7)]
    trajectory = time_optimal(path, V, A, blend_radius_rad=0.5)
    assert len(off_path_samples(trajectory, path, tolerance_rad=1e-9)) == 0


def test_acceleration_scale_is_separate_from_the_velocity_scale():
    path = [np.zeros(7), np.eye(7)[0] * 2.0]
    slow_start = time_optimal(path, V, A, velocity_scale=1.0, acceleration_scale=0.25)
    _, _, acceleration = _max_rates(slow_start)
    assert acceleration[0] <= 0.25 * 1.01
    assert np.abs(slow_start.velocities).max() > 0.5  # faster than a 0.25 velocity scale allows


def test_short_moves_use_a_triangular_profile():
    profile = Trapezoid(0.1, 0.8727, 1.0)
    assert profile.t_cruise == 0.0
    assert profile.duration == pytest.approx(2 * np.sqrt(0.1))


def test_dense_curve_does_not_stop_between_points():
    path = [np.full(7, s) for s in np.linspace(0.0, 0.6, 61)]
    trajectory = time_parameterize_curve(path, V, A)
    # Along the diagonal every joint moves 1/sqrt(7) per unit of path: one trapezoid over it all.
    root7 = np.sqrt(7.0)
    assert trajectory.duration_s == pytest.approx(Trapezoid(0.6 * root7, 0.8727 * root7, 1.0 * root7).duration,
                                                  rel=1e-6)
    velocity, _, _ = _max_rates(trajectory)
    assert np.all(velocity <= V + 1e-9)
    assert np.allclose(trajectory.positions[-1], path[-1])


def test_bad_inputs_say_what_was_expected():
    with pytest.raises(MotionError, match="velocity_scale"):
        time_parameterize([np.zeros(7)], V, A, velocity_scale=0.0)
    with pytest.raises(MotionError, match="empty path"):
        time_parameterize([], V, A)
