"""The object catalogue, the scenes and seeded placement; bad files give errors with file:line."""

from __future__ import annotations

import numpy as np
import pytest

from manigpt_bt.errors import ConfigError
from manigpt_bt.robot.scenes import _separated, load_catalogue, load_scenes, place_scene

#: Labels the knowledge base and the dialogue data use; the catalogue must have every one.
KNOWLEDGE_LABELS = [
    "apple", "banana", "orange", "water bottle", "mug", "cup", "bowl", "fork", "spoon", "kitchen knife",
    "scissors", "screwdriver", "hammer", "wrench", "pliers", "tape measure", "tv remote", "phone", "book",
    "notebook", "pen", "marker", "stapler", "toothbrush", "toothpaste", "soap bar", "shampoo bottle", "sponge",
    "baby bottle", "pacifier", "teddy bear", "toy car", "rubber duck", "pill bottle", "thermometer", "tissue box",
    "glasses case", "wallet", "candle", "lighter", "milk carton", "juice box", "soda can", "salt shaker",
    "pepper shaker", "hand sanitizer", "spray bottle", "tennis ball",
]


@pytest.fixture(scope="module")
def catalogue():
    return load_catalogue()


def test_catalogue_has_the_knowledge_labels_with_real_sizes(catalogue):
    assert len(catalogue) >= 40
    assert set(KNOWLEDGE_LABELS) <= set(catalogue.labels())
    for label in catalogue.labels():
        spec = catalogue.get(label)
        assert 0.004 <= spec.extent_m.min() and spec.extent_m.max() <= 0.35, label
        assert 0.005 <= spec.mass_kg <= 2.0, label
        if spec.graspable:
            assert spec.min_width_m <= 0.080, label  # fits the 85 mm stroke with room to spare
    assert not catalogue.get("tissue box").graspable and catalogue.get("mug").graspable
    # A few deliberately too wide, most graspable.
    assert 3 <= sum(not catalogue.get(x).graspable for x in catalogue.labels()) <= 8


def test_at_least_twelve_scenes_of_catalogue_objects(catalogue):
    scenes = load_scenes(catalogue=catalogue)
    assert len(scenes) >= 12
    for required in ("kitchen", "office", "bathroom", "workshop", "nursery", "living room", "dining room",
                     "bedroom", "garage", "sickroom", "study", "café"):
        assert scenes[required].description.startswith("a")
    for scene in scenes.values():
        assert all(entry.label in catalogue for entry in scene.objects)


def test_placement_is_seeded_inside_the_workspace_and_without_overlap(catalogue, robot):
    scenes = load_scenes(catalogue=catalogue)
    ws = robot.workspace
    for name, scene in scenes.items():
        for seed in range(5):
            placed = place_scene(scene, catalogue, robot, seed)
            assert len(placed) == (scene.choose or len(scene.objects))
            for i, a in enumerate(placed):
                assert ws.x_range_m[0] <= a.xy_m[0] <= ws.x_range_m[1] and ws.y_range_m[0] <= a.xy_m[1] <= ws.y_range_m[1]
                for b in placed[i + 1:]:
                    assert _separated(a.footprint_corners(ws.min_gap_m / 2 - 1e-6), b.footprint_corners(ws.min_gap_m / 2 - 1e-6)), \
                        (name, seed, a.label, b.label)
    kitchen = scenes["kitchen"]
    first = [(p.label, p.xy_m) for p in place_scene(kitchen, catalogue, robot, 7)]
    assert first == [(p.label, p.xy_m) for p in place_scene(kitchen, catalogue, robot, 7)]
    assert first != [(p.label, p.xy_m) for p in place_scene(kitchen, catalogue, robot, 8)]


def test_fixed_poses_are_kept(catalogue, robot, scene_file):
    path = scene_file("scenes:\n  t:\n    description: a test\n    objects:\n"
                      "      - {label: mug, xy_m: [0.40, 0.10], yaw_rad: 0.5}\n      - apple\n")
    scene = load_scenes(path, catalogue)["t"]
    placed = {p.label: p for p in place_scene(scene, catalogue, robot, 0)}
    assert placed["mug"].xy_m == (0.40, 0.10) and placed["mug"].yaw_rad == 0.5
    np.testing.assert_allclose(placed["mug"].base_T_object[:3, 3], [0.40, 0.10, 0.0475])


@pytest.mark.parametrize("body, message, line", [
    ("      - unicorn\n", "unknown object 'unicorn'", 5),
    ("      - mugg\n", "unknown object 'mugg'; did you mean 'mug'", 5),
    ("      - apple\n      - apple\n", "lists 'apple' twice", 6),
    ("      - {label: mug, xy_m: [0.4]}\n", "xy_m must be \\[x, y\\]", 5),
    ("      - {label: mug, where: here}\n", "unknown key 'where'", 5),
])
def test_bad_scene_objects_say_file_and_line(catalogue, scene_file, body, message, line):
    path = scene_file("scenes:\n  t:\n    description: a test\n    objects:\n" + body)
    with pytest.raises(ConfigError, match=message) as info:
        load_scenes(path, catalogue)
    assert f"{path}:{line}:" in str(info.value)


def test_bad_scene_keys_say_file_and_line(catalogue, scene_file):
    path = scene_file("scenes:\n  t:\n    descripton: a test\n    objects: [mug]\n")
    with pytest.raises(ConfigError, match=f"unknown key 'descripton'; did you mean 'description'.* at {path}:3:5"):
        load_scenes(path, catalogue)
    path = scene_file("scenes:\n  t:\n    description: a test\n    choose: 3\n    objects: [mug]\n")
    with pytest.raises(ConfigError, match=f"choose must be an integer from 1 to 1.* at {path}:4:5"):
        load_scenes(path, catalogue)
    path = scene_file("scenes:\n  t:\n    description: a test\n    objects: [mug\n")
    with pytest.raises(ConfigError, match=f"YAML syntax error.* at {path}:"):
        load_scenes(path, catalogue)


def test_overlapping_fixed_poses_are_an_error_with_the_line(catalogue, robot, scene_file):
    path = scene_file("scenes:\n  t:\n    description: a test\n    objects:\n"
                      "      - {label: mug, xy_m: [0.45, 0.0]}\n      - {label: cup, xy_m: [0.50, 0.0]}\n")
    scene = load_scenes(path, catalogue)["t"]
    with pytest.raises(ConfigError, match=f"fixed poses of 'cup' and 'mug' overlap.* at {path}:6:9"):
        place_scene(scene, catalogue, robot, 0)


def test_fixed_pose_off_the_table_is_an_error(catalogue, robot, scene_file):
    path = scene_file("scenes:\n  t:\n    description: a test\n    objects:\n      - {label: mug, xy_m: [2.0, 0.0]}\n")
    with pytest.raises(ConfigError, match="is not on the table"):
        place_scene(load_scenes(path, catalogue)["t"], catalogue, robot, 0)


def test_too_many_objects_is_an_error_not_a_hang(catalogue, robot, scene_file):
    wide = ["book", "tissue box", "plate", "bowl", "duct tape", "hairbrush", "kitchen knife", "hammer",
            "calculator", "scissors", "toothpaste", "tv remote", "glasses case", "stapler", "screwdriver"]
    path = scene_file("scenes:\n  t:\n    description: a crowded table\n    objects: [" + ", ".join(wide) + "]\n")
    with pytest.raises(ConfigError, match="no layout fits"):
        place_scene(load_scenes(path, catalogue)["t"], catalogue, robot, 0, attempts=50, restarts=3)


def test_bad_catalogue_entries_say_file_and_line(tmp_path):
    path = tmp_path / "catalogue.yaml"
    path.write_text("objects:\n  crate: {shape: box, size_m: [0.3, 0.3, 0.3], mass_kg: 1.0}\n")
    with pytest.raises(ConfigError, match=f"'crate' is 300 mm wide.*graspable: false.* at {path}:2:3"):
        load_catalogue(path)
    path.write_text("objects:\n  ball: {shape: cone, size_m: [0.05], mass_kg: 0.1}\n")
    with pytest.raises(ConfigError, match=f"shape 'cone' is not one of box, cylinder, sphere at {path}:2:10"):
        load_catalogue(path)
    path.write_text("objects:\n  ball: {shape: sphere, size_m: [0.05, 0.02], mass_kg: 0.1}\n")
    with pytest.raises(ConfigError, match="a sphere needs 1 positive sizes"):
        load_catalogue(path)
    path.write_text("objects:\n  Ball: {shape: sphere, size_m: [0.05], mass_kg: 0.1}\n")
    with pytest.raises(ConfigError, match="plain lowercase name"):
        load_catalogue(path)
    path.write_text("objects:\n  ball: {shape: sphere, size_m: [0.05], mass_kg: 0.1, colour: red}\n")
    with pytest.raises(ConfigError, match=f"unknown key 'colour'.* at {path}:2:"):
        load_catalogue(path)
