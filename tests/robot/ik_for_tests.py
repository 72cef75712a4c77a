"""A small damped-least-squares IK used only by the robot tests, so they do not depend on the
motion package; the project's IK lives in manigpt_bt.motion."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from manigpt_bt.robot.config import RobotConfig


class TestArmIK:
    """Pinocchio model of the arm (fingers locked) with FK and a DLS solve from a seed."""

    __test__ = False  # not a test class, despite the name

    def __init__(self, robot: RobotConfig):
        full = pin.buildModelFromUrdf(str(robot.urdf))
        locked = [full.getJointId(name) for name in robot.gripper.joints]
        self.model = pin.buildReducedModel(full, locked, pin.neutral(full))
        self.data = self.model.createData()
        self.robot = robot

    def fk(self, q: np.ndarray, frame: str) -> pin.SE3:
        pin.framesForwardKinematics(self.model, self.data, np.asarray(q, float))
        return self.data.oMf[self.model.getFrameId(frame)].copy()

    def solve(self, base_T_target: pin.SE3, seed: np.ndarray, frame: str | None = None,
              iterations: int = 400) -> np.ndarray:
        frame_id = self.model.getFrameId(frame or self.robot.tool_frame)
        q = np.array(seed, float)
        for _ in range(iterations):
            pin.framesForwardKinematics(self.model, self.data, q)
            err = pin.log6(self.data.oMf[frame_id].actInv(base_T_target)).vector
            if np.linalg.norm(err) < 1e-6:
                return q
            jac = pin.computeFrameJacobian(self.model, self.data, q, frame_id, pin.LOCAL)
            q = np.clip(q + jac.T @ np.linalg.solve(jac @ jac.T + 1e-4 * np.eye(6), err),
                        self.model.lowerPositionLimit, self.model.upperPositionLimit)
        raise AssertionError(f"test IK did not converge for {base_T_target}")


def top_down(position_m) -> pin.SE3:
    """Tool pose pointing straight down at ``position_m`` (base frame), fingers closing along base y."""
    rotation = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    return pin.SE3(rotation, np.asarray(position_m, float))
