"""Inverse kinematics of the arm's tool frame: damped least squares on Pinocchio's frame Jacobian.

The solver is Levenberg-Marquardt with the damping tied to the error (Sugihara's rule,
lambda = e'e + lambda_min): large steps are damped far from the goal, Gauss-Newton steps near
it, so a solve from a nearby seed converges in a handful of iterations and a poor seed does
not diverge. Each attempt starts from the caller's current configuration first (the answer
nearest the arm's pose is the one a person expects), then from random configurations. A
converged answer that collides is kept only as a fallback; the solver goes on looking for a
collision-free one until its budget is spent.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from manigpt_bt.errors import IKError
from manigpt_bt.motion.kinematics import ArmModel
from manigpt_bt.motion.pose import Pose


@dataclass(frozen=True)
class IKOptions:
    """Tolerances and budgets of :class:`IKSolver`. Units are in the field names."""

    position_tolerance_m: float = 1e-3
    orientation_tolerance_rad: float = 1e-2
    max_iterations_per_attempt: int = 60
    max_attempts: int = 40
    time_budget_s: float = 0.1
    min_damping_m2: float = 1e-6  # lambda_min of the LM rule; keeps J J' + lambda I invertible at singularities
    max_step_rad: float = 0.6  # largest joint change per iteration; bigger steps leave the linearisation
    stall_progress_ratio: float = 0.999  # an iteration that shrinks the error less than this counts as a stall
    max_stalls: int = 4  # stalled iterations before an attempt restarts from a new seed
    require_collision_free: bool = True


@dataclass(frozen=True)
class IKResult:
    """A solution ``q`` (rad), its residual errors, and what the search cost."""

    q: np.ndarray
    position_error_m: float
    orientation_error_rad: float
    attempts: int
    iterations: int
    collision_free: bool | None  # None when no checker was given


class IKSolver:
    """Solves ``base_T_tool`` for the arm's joint angles within its joint limits.

    ``is_collision_free(q) -> bool`` (self and environment) is optional; with it, answers that
    collide are rejected (or, with ``require_collision_free=False``, returned only when no
    collision-free answer was found).
    """

    def __init__(self, arm: ArmModel, options: IKOptions | None = None,
                 is_collision_free: Callable[[np.ndarray], bool] | None = None,
                 describe_collision: Callable[[np.ndarray], str] | None = None):
        self.arm = arm
        self.options = options or IKOptions()
        self.is_collision_free = is_collision_free
        self.describe_collision = describe_collision
        self._lower = arm.limits.lower_rad
        self._upper = arm.limits.upper_rad
        self._eye6 = np.eye(6)
        self._q_pin = arm.to_pinocchio(np.zeros(arm.dof))

    def solve(self, base_T_tool: Pose, q_current: np.ndarray, rng: np.random.Generator | None = None) -> IKResult:
        """Joint angles (rad) that put the tool frame at ``base_T_tool``; raises :class:`IKError` with why not."""
        opts = self.options
        rng = rng if rng is not None else np.random.default_rng()
        q_current = np.asarray(q_current, dtype=float)
        self._check_reach(base_T_tool)
        deadline = time.perf_counter() + opts.time_budget_s
        best_residual = (np.inf, np.inf)
        colliding: IKResult | None = None
        iterations = 0
        attempt = 0
        for attempt in range(1, opts.max_attempts + 1):
            seed = q_current if attempt == 1 else self.arm.random_configuration(rng)
            q, pos_err, rot_err, n = self._descend(base_T_tool, np.clip(seed, self._lower, self._upper))
            iterations += n
            if pos_err <= opts.position_tolerance_m and rot_err <= opts.orientation_tolerance_rad:
                q = self._nearest_turn(q, q_current)
                free = None if self.is_collision_free is None else bool(self.is_collision_free(q))
                result = IKResult(q, pos_err, rot_err, attempt, iterations, free)
                if free is None or free:
                    return result
                if colliding is None:
                    colliding = result
            elif pos_err + rot_err < sum(best_residual):
                best_residual = (pos_err, rot_err)
            if time.perf_counter() > deadline:
                break
        if colliding is not None:
            if not opts.require_collision_free:
                return colliding
            what = self.describe_collision(colliding.q) if self.describe_collision else "an obstacle"
            error = IKError(f"every IK solution for the pose found in {attempt} attempts collides ({what})",
                            reason=f"I can only reach that position by hitting {what}")
            error.hit = what  # what the solutions hit ("the mug", "itself"), for the skills' messages
            raise error
        raise IKError(
            f"no IK solution within {opts.position_tolerance_m * 1e3:.1f} mm and "
            f"{np.degrees(opts.orientation_tolerance_rad):.1f} deg after {attempt} attempts "
            f"(best residual {best_residual[0] * 1e3:.1f} mm, {np.degrees(best_residual[1]):.1f} deg); "
            f"the pose is probably outside the arm's workspace or its joint limits",
            reason="I cannot reach that position")

    def refine(self, base_T_tool: Pose, q_near: np.ndarray) -> np.ndarray:
        """One descent from ``q_near`` only, no restarts (tracking a path: a restart could jump branch).

        Raises :class:`IKError` when it does not converge within the tolerances.
        """
        q, pos_err, rot_err, _ = self._descend(base_T_tool, np.clip(np.asarray(q_near, float), self._lower, self._upper))
        if pos_err > self.options.position_tolerance_m or rot_err > self.options.orientation_tolerance_rad:
            raise IKError(f"no solution near the previous point (residual {pos_err * 1e3:.1f} mm, "
                          f"{np.degrees(rot_err):.1f} deg)", reason="I cannot move my hand that way")
        return q

    def _check_reach(self, base_T_tool: Pose) -> None:
        # A cheap necessary condition that turns hopeless requests into a clear message at once.
        reach = self.arm.reach_m()
        distance = float(np.linalg.norm(base_T_tool.translation - self.arm.shoulder_position_m()))
        if distance > reach:
            raise IKError(f"the pose at {np.round(base_T_tool.translation, 3).tolist()} m is {distance:.3f} m "
                          f"from the shoulder, beyond the arm's reach of {reach:.3f} m",
                          reason="that is out of my reach")

    def _descend(self, target: Pose, q: np.ndarray) -> tuple[np.ndarray, float, float, int]:
        """One LM descent from ``q``; returns the end point, its errors (m, rad) and iterations used."""
        opts = self.options
        model, data, arm = self.arm.model, self.arm.data, self.arm
        fid, jid, joint_T_tool = arm.tool_frame_id, arm.tool_joint_id, arm.joint_T_tool
        q_pin = self._q_pin
        q = q.copy()
        stalls = 0
        last = np.inf
        pos_err = rot_err = np.inf
        for it in range(1, opts.max_iterations_per_attempt + 1):
            arm.to_pinocchio(q, out=q_pin)
            # computeJointJacobians runs forward kinematics too; the tool pose follows from its joint.
            pin.computeJointJacobians(model, data, q_pin)
            J = pin.getFrameJacobian(model, data, fid, pin.LOCAL)
            base_T_now = data.oMi[jid] * joint_T_tool
            err = pin.log6(base_T_now.actInv(target)).vector  # (6,) twist in the tool frame: [v m, w rad]
            pos_err = float(np.sqrt(err[0] ** 2 + err[1] ** 2 + err[2] ** 2))
            rot_err = float(np.sqrt(err[3] ** 2 + err[4] ** 2 + err[5] ** 2))
            if pos_err <= opts.position_tolerance_m and rot_err <= opts.orientation_tolerance_rad:
                return q, pos_err, rot_err, it
            e2 = float(err @ err)
            stalls = stalls + 1 if e2 > opts.stall_progress_ratio * last else 0
            if stalls >= opts.max_stalls:
                break
            last = e2
            # dq = J' (J J' + lambda I)^-1 e: a 6x6 solve instead of the 7x7 normal equations.
            dq = J.T @ np.linalg.solve(J @ J.T + (e2 + opts.min_damping_m2) * self._eye6, err)
            step = float(np.max(np.abs(dq)))
            if step > opts.max_step_rad:
                dq *= opts.max_step_rad / step
            q += dq
            np.clip(q, self._lower, self._upper, out=q)
        return q, pos_err, rot_err, opts.max_iterations_per_attempt

    def _nearest_turn(self, q: np.ndarray, q_ref: np.ndarray) -> np.ndarray:
        # An endless joint reaches the same pose every 2 pi: take the turn nearest the current angle,
        # so the planner is not asked for a needless full rotation.
        q = q.copy()
        for k in self.arm.continuous_joints:
            turns = np.round((q_ref[k] - q[k]) / (2 * np.pi))
            candidate = q[k] + turns * 2 * np.pi
            if self._lower[k] <= candidate <= self._upper[k]:
                q[k] = candidate
        return q
