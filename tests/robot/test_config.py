"""Robot settings: the shipped file loads with the published numbers; bad files say file:line."""

from __future__ import annotations

import math

import pytest

from manigpt_bt.errors import ConfigError
from manigpt_bt.robot.config import DEFAULT_ROBOT_YAML, load_robot_config


def test_shipped_settings(robot):
    assert robot.arm_joints == [f"joint_{i}" for i in range(1, 8)]
    assert robot.urdf.is_file() and robot.urdf.name == "kinova_gen3.urdf"
    assert list(robot.max_velocity_rad_s) == [0.8727] * 7
    assert list(robot.max_acceleration_rad_s2) == [1, 1, 1, 1, 10, 10, 10]
    assert robot.lower_rad[1] == -2.24 and robot.upper_rad[3] == 2.57  # joint_2 and joint_4 from the URDF
    assert robot.lower_rad[0] == pytest.approx(-2 * math.pi, abs=1e-5)  # continuous joints as ±2π
    assert {"home", "retract", "observe", "handover"} <= set(robot.named_poses)
    assert robot.gripper.stroke_m == (0.0, 0.085)
    K = robot.camera.intrinsics()
    assert K[0, 2] == 320 and K[1, 2] == 240
    assert 2 * math.degrees(math.atan(320 / K[0, 0])) == pytest.approx(65.0)


def edited(tmp_path, old: str, new: str):
    text = DEFAULT_ROBOT_YAML.read_text()
    assert old in text
    path = tmp_path / "robot.yaml"
    path.write_text(text.replace(old, new).replace("urdf: kinova_gen3.urdf", f"urdf: {DEFAULT_ROBOT_YAML.parent / 'kinova_gen3.urdf'}"))
    return path


def line_of(path, needle: str) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if needle in line)


def test_named_pose_with_wrong_length(tmp_path):
    path = edited(tmp_path, "home: [0.0, 0.26, 3.14, -2.27, 0.0, 0.96, 1.57]", "home: [0.0, 0.26, 3.14]")
    with pytest.raises(ConfigError, match=f"'home' has 3 values.* at {path}:{line_of(path, 'home:')}:"):
        load_robot_config(path)


def test_named_pose_outside_limits(tmp_path):
    path = edited(tmp_path, "home: [0.0, 0.26,", "home: [0.0, 2.5,")
    with pytest.raises(ConfigError, match=f"joint_2 = 2.5 rad is outside.* at {path}:{line_of(path, 'home:')}:"):
        load_robot_config(path)


def test_unknown_key_and_camera_frame(tmp_path):
    path = edited(tmp_path, "tool_frame: tool_frame", "tool_frame: tool_frame\ntool_frme: x")
    with pytest.raises(ConfigError, match="unknown key 'tool_frme'; did you mean 'tool_frame'"):
        load_robot_config(path)
    path = edited(tmp_path, "frame: camera_color_frame", "frame: camera_colour_frame")
    with pytest.raises(ConfigError, match="camera frame 'camera_colour_frame' is not a link.*did you mean 'camera_color_frame'"):
        load_robot_config(path)


def test_missing_urdf_and_file(tmp_path):
    path = edited(tmp_path, "name: kinova_gen3_2f85", "name: kinova_gen3_2f85")
    path.write_text(path.read_text().replace(str(DEFAULT_ROBOT_YAML.parent / "kinova_gen3.urdf"), "nowhere.urdf"))
    with pytest.raises(ConfigError, match=f"URDF not found: .*nowhere.urdf at {path}:"):
        load_robot_config(path)
    with pytest.raises(ConfigError, match="file not found"):
        load_robot_config(tmp_path / "absent.yaml")


def test_bad_velocity_limits(tmp_path):
    path = edited(tmp_path, "max_velocity_rad_s: [0.8727, 0.8727, 0.8727, 0.8727, 0.8727, 0.8727, 0.8727]",
                  "max_velocity_rad_s: [0.8727, 0.8727]")
    with pytest.raises(ConfigError, match="max_velocity_rad_s needs 7 positive values"):
        load_robot_config(path)
