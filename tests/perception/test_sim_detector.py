"""SimDetector on seeded scenes: every visible object found, 3-D centres within 2 cm of ground truth."""

from __future__ import annotations

import numpy as np
import pytest

from manigpt_bt.errors import PerceptionError
from manigpt_bt.perception.detection import Detector
from manigpt_bt.perception.geometry import deproject, object_geometry
from manigpt_bt.perception.sim_detector import SimDetector


@pytest.mark.parametrize("scene, seed", [("kitchen", 0), ("workshop", 1), ("bathroom", 2), ("nursery", 3)])
def test_detections_cover_the_scene_with_accurate_positions(observed_scene, scene, seed):
    sim = observed_scene(scene, seed)
    detector = SimDetector(sim)
    assert isinstance(detector, Detector)
    frame = sim.capture()
    detections = detector.detect(frame)
    assert sorted(d.label for d in detections) == sim.scene_labels()
    truth = {o.label: o for o in sim.scene_objects()}
    for det in detections:
        obj = truth[det.label]
        error = np.linalg.norm(det.position - obj.base_T_object[:3, 3])
        assert error < 0.02, (det.label, error)
        assert det.oriented_extent[0] == pytest.approx(max(obj.extent_m[:2]), abs=0.02), det.label
        assert det.oriented_extent[2] == pytest.approx(obj.extent_m[2], abs=0.01), det.label
        x0, y0, x1, y1 = det.bbox
        assert 0 <= x0 < x1 <= frame.width_px and 0 <= y0 < y1 <= frame.height_px
        assert det.mask.shape == frame.depth.shape and det.mask.sum() == det.visible_px
        assert det.mask[y0:y1, x0:x1].sum() == det.visible_px  # the box holds the whole mask


def test_long_objects_report_their_orientation(observed_scene):
    sim = observed_scene("workshop", 1)
    for det in SimDetector(sim).detect(sim.capture()):
        pose = sim.object_pose(det.label)
        extent = next(o.extent_m for o in sim.scene_objects() if o.label == det.label)
        if extent[0] < 2 * extent[1]:
            continue  # squat objects have no clear long axis
        true_yaw = np.arctan2(pose[1, 0], pose[0, 0])
        diff = (det.yaw_rad - true_yaw + np.pi / 2) % np.pi - np.pi / 2
        assert abs(diff) < np.radians(5), det.label


def test_partly_hidden_object_is_reported_with_its_visible_box(observed_scene):
    sim = observed_scene("kitchen", 0)
    detector = SimDetector(sim)
    frame = sim.capture()
    full = {d.label: d for d in detector.detect(frame)}
    label = max(full, key=lambda k: full[k].visible_px)
    # Hide the right half of the object's pixels, as an occluder in front of it would.
    x0, y0, x1, y1 = full[label].bbox
    cut = (x0 + x1) // 2
    occluded = frame.segmentation.copy()
    ids = [i for i, name in frame.labels.items() if name == label]
    hidden = np.isin(occluded, ids)
    hidden[:, :cut] = False
    occluded[hidden] = -1
    frame.segmentation = occluded
    partial = {d.label: d for d in detector.detect(frame)}[label]
    assert partial.bbox[0] == x0 and partial.bbox[2] <= cut
    assert partial.visible_px < full[label].visible_px


def test_fragments_below_the_minimum_area_are_dropped(observed_scene):
    sim = observed_scene("office", 4)
    frame = sim.capture()
    biggest = max(SimDetector(sim).detect(frame), key=lambda d: d.visible_px)
    strict = SimDetector(sim, min_area_px=biggest.visible_px + 1).detect(frame)
    assert biggest.label not in {d.label for d in strict}


def test_removed_object_is_no_longer_seen(observed_scene):
    sim = observed_scene("study", 5)
    gone = sim.scene_labels()[0]
    sim.remove_object(gone)
    labels = {d.label for d in SimDetector(sim).detect(sim.capture())}
    assert gone not in labels and labels == set(sim.scene_labels())


def test_a_frame_without_segmentation_is_a_clear_error(observed_scene):
    sim = observed_scene("kitchen", 0)
    frame = sim.capture()
    frame.segmentation = None
    with pytest.raises(PerceptionError, match="segmentation"):
        SimDetector(sim).detect(frame)


def test_geometry_of_a_box_seen_from_above():
    # Synthetic points of a 0.2 × 0.1 × 0.05 m box top and one side, yawed 30°, resting on z = 0.
    rng = np.random.default_rng(0)
    yaw = np.radians(30)
    top = np.column_stack([rng.uniform(-0.1, 0.1, 2000), rng.uniform(-0.05, 0.05, 2000), np.full(2000, 0.05)])
    side = np.column_stack([rng.uniform(-0.1, 0.1, 500), np.full(500, -0.05), rng.uniform(0.0, 0.05, 500)])
    local = np.vstack([top, side])
    rot = np.array([[np.cos(yaw), -np.sin(yaw), 0], [np.sin(yaw), np.cos(yaw), 0], [0, 0, 1]])
    points = local @ rot.T + [0.5, -0.1, 0.0]
    geometry = object_geometry(points, support_z_m=0.0, trim=0.0)
    np.testing.assert_allclose(geometry.position, [0.5, -0.1, 0.025], atol=0.003)
    np.testing.assert_allclose(geometry.oriented_extent, [0.2, 0.1, 0.05], atol=0.004)
    assert geometry.yaw_rad == pytest.approx(yaw, abs=np.radians(1))
    assert object_geometry(points[:5]) is None


def test_deproject_inverts_the_pinhole(observed_scene):
    sim = observed_scene("kitchen", 0)
    frame = sim.capture()
    table = frame.segmentation == -1
    table[400:, :] = False  # the gripper is in the bottom of the view
    points = deproject(frame, table)
    assert np.median(points[:, 2]) == pytest.approx(0.0, abs=0.003)  # the table top is base z = 0
