"""The one error hierarchy of manigpt-bt.

Every error a user can cause or a skill can hit derives from :class:`ManiGptError`. The CLI
prints its message and exits with :attr:`ManiGptError.exit_code` (no traceback); skills turn
it into FAILURE and put :attr:`ManiGptError.reason` on the blackboard for the reply.
"""

from __future__ import annotations


class ManiGptError(Exception):
    """Base class. ``reason`` is a short, person-readable phrase ("no path to the cup")."""

    exit_code = 1

    def __init__(self, message: str, *, reason: str | None = None):
        super().__init__(message)
        self.reason = reason or message


class UsageError(ManiGptError):
    """Bad command-line arguments or input files given by the user."""

    exit_code = 2


class ConfigError(UsageError):
    """A configuration file (robot, scene, training, knowledge) is invalid.

    ``where`` is ``file:line:col`` when known.
    """

    def __init__(self, message: str, *, where: str | None = None, reason: str | None = None):
        self.where = where
        super().__init__(f"{message} at {where}" if where else message, reason=reason)


class TreeError(ConfigError):
    """A behaviour tree file is invalid (syntax, unknown id, parameter, include, blackboard)."""


class DataError(ConfigError):
    """Knowledge files, dialogue data or evaluation files are invalid."""


class ModelError(ManiGptError):
    """The model cannot be loaded or run (missing weights, wrong format)."""


class RobotError(ManiGptError):
    """The robot backend failed (connection, limits, execution)."""


class PerceptionError(ManiGptError):
    """The camera or detector failed, or a target cannot be located."""


class MotionError(ManiGptError):
    """Base of motion failures."""


class IKError(MotionError):
    """No inverse-kinematics solution within tolerances."""


class PlanningError(MotionError):
    """No collision-free path found."""


class GraspError(MotionError):
    """The grasp failed (object too wide, slipped, target moved or gone)."""


class DaemonError(ManiGptError):
    """The daemon cannot start or serve."""
