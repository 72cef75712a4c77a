"""The ``sim`` backend's entry in the runtime registry (:mod:`manigpt_bt.runtime.factory`).

The simulator itself is :class:`~manigpt_bt.robot.pybullet_backend.PyBulletBackend`; this module
is what the factory calls: :func:`check_backend_config` before anything loads (an unknown scene
fails at once, listing the scenes), :func:`backend_from_config` to build it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from manigpt_bt.config import did_you_mean
from manigpt_bt.errors import UsageError

if TYPE_CHECKING:
    from manigpt_bt.robot.config import RobotConfig
    from manigpt_bt.robot.pybullet_backend import PyBulletBackend
    from manigpt_bt.runtime.config import RuntimeConfig


def check_backend_config(config: RuntimeConfig) -> None:
    """The scene is one of the scenes file's (read without starting pybullet)."""
    from manigpt_bt.robot.scenes import load_scenes

    scenes = load_scenes(config.scenes_file)
    if config.scene not in scenes:
        raise UsageError(f"unknown scene {config.scene!r}{did_you_mean(config.scene, scenes)}; "
                         f"scenes: {', '.join(scenes)}")


def backend_from_config(config: RuntimeConfig, robot: RobotConfig) -> PyBulletBackend:
    """The simulator with ``config``'s scene, seed, window and pace (not yet entered)."""
    from manigpt_bt.robot.pybullet_backend import PyBulletBackend

    return PyBulletBackend(robot, config.scene, seed=config.seed, gui=config.gui,
                           real_time_factor=config.real_time_factor, scenes_file=config.scenes_file)
