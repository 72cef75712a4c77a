"""The console's routes on a real daemon (the FakeApplication tree, a fake arm, camera and detector):
the page and its files, the token rule, the camera image with its boxes, detections, robot state,
and every bad request answered with one clear JSON line."""

from __future__ import annotations

import http.client
import json
import os
import threading
from urllib.parse import urlsplit

import cv2
import numpy as np
import pytest
from doubles import FakeApplication

from manigpt_bt.daemon import console_routes
from manigpt_bt.daemon.config import ApiLimits, DaemonConfig, ListenAddress
from manigpt_bt.daemon.conversation import DaemonInbox
from manigpt_bt.daemon.server import Daemon
from manigpt_bt.errors import RobotError
from manigpt_bt.perception.detection import Detection
from manigpt_bt.robot.backend import BackendHealth, CameraFrame, GripperState
from manigpt_bt.runtime.services import Services

TOKEN = "console-test-token-0123456789"
GREY = 90  # the fake camera's flat background (each channel)


def flat_frame(width: int = 320, height: int = 240, value: int = GREY) -> CameraFrame:
    return CameraFrame(rgb=np.full((height, width, 3), value, np.uint8), depth=np.zeros((height, width), np.float32),
                       K=np.eye(3), base_T_camera=np.eye(4), stamp_s=1.5)


def detection(label: str, bbox: tuple[int, int, int, int], score: float = 1.0) -> Detection:
    h, w = 240, 320
    return Detection(label=label, score=score, bbox=bbox, mask=np.zeros((h, w), bool),
                     position=np.array([0.5, 0.1, 0.05]), extent=np.array([0.05, 0.05, 0.1]))


class FakeArm:
    """joint_positions, gripper_state, capture and health, with switches to make each fail."""

    def __init__(self):
        self.captures = 0
        self.fail_capture: Exception | None = None
        self.fail_joints: Exception | None = None

    def joint_positions(self):
        if self.fail_joints is not None:
            raise self.fail_joints
        return np.array([0.1, -0.2, 3.1, -1.0, 0.0, 1.2, 1.57])

    def gripper_state(self):
        return GripperState(width_m=0.042, grasped=True, holding="mug")

    def capture(self):
        self.captures += 1
        if self.fail_capture is not None:
            raise self.fail_capture
        return flat_frame()

    def health(self):
        return BackendHealth(ok=True, details={"moving": True})

    def stop(self):
        pass


class FakeDetector:
    """Reports the same two objects in every frame."""

    def __init__(self):
        self.calls = 0

    def detect(self, frame):
        self.calls += 1
        return [detection("mug", (40, 50, 120, 130)), detection("apple", (200, 20, 260, 80), score=0.81)]


class FakeRobotSettings:
    arm_joints = [f"joint_{i}" for i in range(1, 8)]
    lower_rad = (-np.inf, -2.24, -np.inf, -2.57, -np.inf, -2.09, -np.inf)
    upper_rad = (np.inf, 2.24, np.inf, 2.57, np.inf, 2.09, np.inf)

    class gripper:  # noqa: N801 - stands in for GripperConfig
        stroke_m = (0.0, 0.085)


@pytest.fixture
def console_daemon(tmp_path):
    """``console_daemon(token=False)`` -> (daemon, arm, detector, url); shut down after the test."""
    started = []

    def start(token: bool = False):
        token_file = None
        if token:
            token_file = tmp_path / "token"
            token_file.write_text(TOKEN + "\n")
            os.chmod(token_file, 0o600)
        arm, detector = FakeArm(), FakeDetector()
        services = Services(executor=None, inbox=DaemonInbox(), backend=arm, detector=detector,
                            robot=FakeRobotSettings())
        app = FakeApplication(services, tmp_path / "tree.yaml")
        config = DaemonConfig(listen=ListenAddress("127.0.0.1", 0), state_dir=tmp_path / f"state{len(started)}",
                              tree_path=tmp_path / "tree.yaml", rate_hz=100.0, token_file=token_file,
                              limits=ApiLimits(utterances_per_s=1000.0, utterance_burst=1000))
        daemon = Daemon(config, app, services, backend_name="fake")
        daemon.start()
        started.append(daemon)
        return daemon, arm, detector, daemon.url

    yield start
    for daemon in started:
        daemon.shutdown()


def fetch(url: str, path: str, method: str = "GET", headers: dict | None = None, body: bytes | None = None):
    """(status, headers with lower-case names, body bytes) of one request on a fresh connection."""
    parts = urlsplit(url)
    conn = http.client.HTTPConnection(parts.hostname, parts.port, timeout=10)
    try:
        conn.request(method, path, body=body, headers=headers or {})
        response = conn.getresponse()
        return response.status, {k.lower(): v for k, v in response.getheaders()}, response.read()
    finally:
        conn.close()


def error_of(body: bytes) -> str:
    data = json.loads(body)
    assert set(data) == {"error"}, data
    assert "Traceback" not in data["error"] and "\n" not in data["error"]
    return data["error"]


# -- the page ---------------------------------------------------------------------------
def test_the_page_and_its_files_are_served_with_a_strict_content_policy(console_daemon):
    _, _, _, url = console_daemon()
    status, headers, body = fetch(url, "/")
    assert status == 200 and headers["content-type"].startswith("text/html")
    assert b'<script src="/console/console.js"' in body and b"<link rel=\"stylesheet\" href=\"/console/console.css\">" in body
    policy = headers["content-security-policy"]
    assert "default-src 'none'" in policy and "script-src 'self'" in policy and "connect-src 'self'" in policy
    assert headers["x-frame-options"] == "DENY" and headers["x-content-type-options"] == "nosniff"
    for path, kind in (("/console/console.js", "text/javascript"), ("/console/console.css", "text/css"),
                       ("/index.html", "text/html")):
        status, headers, body = fetch(url, path)
        assert status == 200 and headers["content-type"].startswith(kind) and len(body) > 500, path
    # Nothing on the page comes from anywhere else.
    for path in ("/", "/console/console.js", "/console/console.css"):
        text = fetch(url, path)[2].decode()
        assert "http://" not in text and "https://" not in text, path


def test_one_kept_alive_connection_serves_the_page_files_and_data(console_daemon):
    _, _, _, url = console_daemon()
    parts = urlsplit(url)
    conn = http.client.HTTPConnection(parts.hostname, parts.port, timeout=10)
    try:
        for path in ("/", "/console/console.css", "/v1/robot", "/v1/camera.png", "/console/console.js", "/v1/status"):
            conn.request("GET", path)
            response = conn.getresponse()
            response.read()
            assert response.status in (200, 404) and response.getheader("Connection") != "close", path
    finally:
        conn.close()


@pytest.mark.parametrize("path", ["/console/nope.js", "/console/../manigpt_bt/daemon/api.py", "/console/%2e%2e/api.py",
                                  "/console/console.js/x", "/console", "/console.js", "/etc/passwd"])
def test_no_other_path_reaches_the_file_system(console_daemon, path):
    _, _, _, url = console_daemon()
    status, headers, body = fetch(url, path)
    assert status == 404 and headers["content-type"] == "application/json"
    assert "no such endpoint" in error_of(body)


@pytest.mark.parametrize("path", ["/", "/console/console.js", "/v1/camera.png", "/v1/detections", "/v1/robot"])
def test_other_methods_are_405_with_allow(console_daemon, path):
    _, _, _, url = console_daemon()
    parts = urlsplit(url)
    conn = http.client.HTTPConnection(parts.hostname, parts.port, timeout=10)
    try:
        conn.request("POST", path, body=b"{}", headers={"Content-Type": "application/json"})
        response = conn.getresponse()
        status, headers, body = response.status, {k.lower(): v for k, v in response.getheaders()}, response.read()
        assert status == 405 and headers["allow"] == "GET"
        assert error_of(body) == f"POST is not allowed on {path}; use GET"
        # The unread body is framed by the HTTP parser: it never becomes the next request.
        conn.request("GET", "/healthz")
        assert conn.getresponse().status == 200
    finally:
        conn.close()


def test_with_a_token_the_page_is_open_and_the_data_is_not(console_daemon):
    _, _, _, url = console_daemon(token=True)
    assert fetch(url, "/")[0] == 200 and fetch(url, "/console/console.js")[0] == 200  # it holds no data
    for path in console_routes.DATA_ROUTES:
        status, headers, body = fetch(url, path)
        assert status == 401 and headers["www-authenticate"].startswith("Bearer"), path
        assert error_of(body) == "missing or wrong bearer token"
        assert fetch(url, path, headers={"Authorization": "Bearer wrong-token-0123456789"})[0] == 401
    assert fetch(url, "/v1/robot", headers={"Authorization": f"Bearer {TOKEN}"})[0] == 200
    assert fetch(url, "/v1/detections", headers={"Authorization": f"Bearer {TOKEN}"})[0] == 200


# -- the camera -------------------------------------------------------------------------
def test_camera_shows_the_frame_the_tree_perceived_with_its_boxes(console_daemon):
    daemon, arm, detector, url = console_daemon()
    status, _, body = fetch(url, "/v1/camera.png")
    assert status == 404 and "has not looked at the table yet" in error_of(body)

    # The tree looks: the skill calls the detector it was given, which the console taps.
    seen = daemon.services.detector.detect(flat_frame())
    assert [d.label for d in seen] == ["mug", "apple"] and detector.calls == 1

    status, headers, body = fetch(url, "/v1/camera.png")
    assert status == 200 and headers["content-type"] == "image/png"
    assert headers["x-frame-source"] == "perceived" and headers["x-frame-seq"] == "1"
    assert headers["x-frame-objects"] == "2"
    image = cv2.imdecode(np.frombuffer(body, np.uint8), cv2.IMREAD_COLOR)
    assert image.shape == (240, 320, 3)
    assert arm.captures == 0  # the perceived frame, not a new capture
    # The mug's box: its left edge is drawn, its inside and the far background are untouched.
    assert not np.all(image[90, 40] == GREY)
    assert np.all(image[90, 80] == GREY) and np.all(image[200, 300] == GREY)
    # Each label gets its own colour.
    assert not np.array_equal(image[90, 40], image[50, 200])

    # Unchanged frame: a conditional request is answered 304 without a body.
    status, headers304, body = fetch(url, "/v1/camera.png", headers={"If-None-Match": headers["etag"]})
    assert status == 304 and body == b""
    daemon.services.detector.detect(flat_frame())
    assert fetch(url, "/v1/camera.png", headers={"If-None-Match": headers["etag"]})[0] == 200


def test_live_captures_are_shared_and_rate_limited(console_daemon, monkeypatch):
    _, arm, detector, url = console_daemon()
    status, headers, body = fetch(url, "/v1/camera.png?live=1")
    assert status == 200 and headers["x-frame-source"] == "live" and arm.captures == 1
    assert headers["x-frame-objects"] == "2" and detector.calls == 1  # boxes detected on the live frame
    results = []
    threads = [threading.Thread(target=lambda: results.append(fetch(url, "/v1/camera.png?live=1")[0]))
               for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == [200] * 4 and arm.captures == 1  # within LIVE_MIN_INTERVAL_S: the same frame
    # A live frame is not what the tree perceived: the plain image still says nothing was looked at.
    assert fetch(url, "/v1/camera.png")[0] == 404
    monkeypatch.setattr(console_routes, "LIVE_MIN_INTERVAL_S", 0.0)
    assert fetch(url, "/v1/camera.png?live=true")[0] == 200 and arm.captures == 2


def test_a_failing_camera_is_one_clear_line(console_daemon):
    _, arm, _, url = console_daemon()
    arm.fail_capture = RobotError("the simulator is closed\n  (second line that must not show)")
    status, _, body = fetch(url, "/v1/camera.png?live=1")
    assert status == 503
    assert error_of(body) == "the camera did not give an image: RobotError: the simulator is closed"


@pytest.mark.parametrize(("query", "message"), [
    ("?live=maybe", "?live='maybe': expected 1 or 0"),
    ("?size=big", "unknown query parameter(s) 'size' on /v1/camera.png; allowed: ?live="),
])
def test_bad_camera_queries_are_400(console_daemon, query, message):
    _, _, _, url = console_daemon()
    status, _, body = fetch(url, "/v1/camera.png" + query)
    assert status == 400 and error_of(body) == message


def test_a_broken_detector_still_detects_as_before(console_daemon):
    daemon, _, detector, _ = console_daemon()

    def broken(frame):
        raise RobotError("no segmentation")

    feed = console_routes.CameraFeed(Services(detector=type("D", (), {"detect": staticmethod(broken)})()))
    with pytest.raises(RobotError, match="no segmentation"):
        feed.services.detector.detect(flat_frame())  # the tap changes nothing about errors
    assert feed.perceived is None
    # A frame the console cannot show (no colour image) is passed through, just not kept.
    assert len(daemon.services.detector.detect(object())) == 2
    # A second feed on the same detector wraps the original once, not the first wrapper.
    console_routes.CameraFeed(daemon.services)
    daemon.services.detector.detect(flat_frame())
    assert detector.calls == 2


# -- detections and the robot -------------------------------------------------------------
def test_detections_are_json_without_masks(console_daemon):
    daemon, _, _, url = console_daemon()
    status, _, body = fetch(url, "/v1/detections")
    data = json.loads(body)
    assert status == 200 and data["frame"] is None and data["perceived_frames"] is True
    # The FakeApplication's scene objects are bare labels.
    assert data["detections"] == [{"label": "apple"}, {"label": "cup"}, {"label": "knife"}]
    daemon.services.detector.detect(flat_frame())
    frame = json.loads(fetch(url, "/v1/detections")[2])["frame"]
    assert frame["seq"] == 1 and frame["source"] == "perceived" and frame["objects"] == 2
    assert (frame["width_px"], frame["height_px"], frame["stamp_s"]) == (320, 240, 1.5)
    assert console_routes.detection_summary({"label": "x", "mask": [[1]], "bbox_px": [1, 2, 3, 4]}) == \
        {"label": "x", "bbox_px": [1, 2, 3, 4]}
    assert "mask" not in detection("mug", (1, 2, 3, 4)).to_dict()


def test_robot_state_has_joints_gripper_motion_and_the_running_skill(console_daemon):
    _, _, _, url = console_daemon()
    status, _, body = fetch(url, "/v1/robot")
    data = json.loads(body)
    assert status == 200 and data["errors"] == []
    assert [j["name"] for j in data["joints"]] == FakeRobotSettings.arm_joints
    assert data["joints"][1] == {"name": "joint_2", "position_rad": -0.2, "lower_rad": -2.24, "upper_rad": 2.24}
    assert data["joints"][0]["lower_rad"] is None  # continuous joint: no limits
    assert data["gripper"] == {"width_m": 0.042, "grasped": True, "holding": "mug", "max_width_m": 0.085}
    assert data["moving"] is True and data["backend"] == "fake"
    assert data["skill"] is None  # the fake tree is idle (SUCCESS)


def test_robot_state_reports_a_failing_part_and_answers_the_rest(console_daemon):
    _, arm, _, url = console_daemon()
    arm.fail_joints = RobotError("the arm stopped answering")
    status, _, body = fetch(url, "/v1/robot")
    data = json.loads(body)
    assert status == 200 and data["joints"] is None and data["gripper"]["holding"] == "mug"
    assert data["errors"] == ["joint positions: RobotError: the arm stopped answering"]


def test_running_skill_is_the_deepest_running_node():
    tree = {"name": "Turn", "type": "Sequence", "status": "RUNNING", "children": [
        {"name": "First look", "type": "OneShot", "status": "SUCCESS", "children": []},
        {"name": "Act", "type": "Selector", "status": "RUNNING", "children": [
            {"name": "Grasp", "type": "Sequence", "status": "RUNNING", "children": [
                {"name": "locate_target", "type": "locate_target", "status": "SUCCESS", "children": []},
                {"name": "approach", "type": "approach", "status": "RUNNING", "feedback": "running", "children": []},
            ]}]}]}
    assert console_routes.running_skill(tree) == {"name": "approach", "type": "approach", "feedback": "running"}
    assert console_routes.running_skill({**tree, "status": "SUCCESS"}) is None
    assert console_routes.running_skill(None) is None


# -- drawing ------------------------------------------------------------------------------
def test_render_png_clips_boxes_and_skips_what_it_cannot_draw():
    rgb = np.full((100, 100, 3), GREY, np.uint8)
    boxes = [{"label": "plate", "bbox_px": [-20, -20, 50, 50]},  # partly outside: clipped
             {"label": "ghost", "bbox_px": [200, 200, 300, 300]},  # entirely outside: skipped
             {"label": "broken", "bbox_px": "not a box"},  # malformed: skipped
             {"label": "no box"}]
    image = cv2.imdecode(np.frombuffer(console_routes.render_png(rgb, boxes), np.uint8), cv2.IMREAD_COLOR)
    assert image.shape == (100, 100, 3)
    assert not np.all(image[30, 49] == GREY)  # the clipped box's right edge
    assert np.all(image[90, 90] == GREY)
    plain = cv2.imdecode(np.frombuffer(console_routes.render_png(rgb, []), np.uint8), cv2.IMREAD_COLOR)
    assert np.all(plain == GREY)


def test_labels_of_one_frame_get_different_colours():
    labels = [f"object {i}" for i in range(len(console_routes._PALETTE))]
    colours = console_routes._label_colours(labels)
    assert len(set(colours.values())) == len(labels)


def test_the_console_files_install_with_the_package():
    # setuptools only ships package data of packages; the console folder must be one.
    from setuptools import find_packages

    repo = console_routes.__file__.rsplit("/manigpt_bt/", 1)[0]
    assert "manigpt_bt.daemon.console" in find_packages(repo, include=["manigpt_bt", "manigpt_bt.*"])
    console = console_routes.Console(core=None)
    for name, _ in console_routes.STATIC_FILES.values():
        assert len(console.static(name)) > 500


# -- blackboard values ---------------------------------------------------------------------
def test_blackboard_values_are_bounded_previews(console_daemon):
    import py_trees

    from manigpt_bt.actions import Action
    from manigpt_bt.dialogue import Turn

    _, _, _, url = console_daemon()
    storage = py_trees.blackboard.Blackboard.storage
    storage["/scene/objects"] = [detection("mug", (1, 2, 3, 4))]
    storage["/decision/action"] = Action("grasp", ("mug",))
    storage["/dialogue/history"] = [Turn("hi", "respond()", "hello")] * 25
    storage["/grasp/trajectory"] = np.zeros((400, 7))
    storage["/reply/text"] = "x" * 1000
    keys = ["/scene/objects", "/decision/action", "/dialogue/history", "/grasp/trajectory", "/reply/text", "/nothing/here"]
    status, _, body = fetch(url, "/v1/blackboard?" + "&".join(f"key={k}" for k in keys + ["/decision/action"]))
    values = {v["key"]: v for v in json.loads(body)["values"]}
    assert status == 200 and list(values) == keys  # in the order asked, each once
    objects = values["/scene/objects"]["value"]
    assert objects[0]["label"] == "mug" and objects[0]["bbox_px"] == [1, 2, 3, 4] and "mask" not in objects[0]
    assert values["/decision/action"]["value"] == "grasp(mug)"
    history = values["/dialogue/history"]["value"]
    assert len(history) == 21 and history[-1] == "… 5 more"
    assert history[0] == {"human": "hi", "action": "respond()", "ai": "hello", "outcome": "done"}
    assert values["/grasp/trajectory"]["value"] == "array of shape (400, 7), float64"
    assert values["/reply/text"]["value"].endswith("… (1000 characters)")
    assert len(values["/reply/text"]["value"]) < 350
    assert values["/nothing/here"] == {"key": "/nothing/here", "set": False}


def test_a_value_that_cannot_be_read_says_so():
    class Unreadable:
        def __repr__(self):
            raise RuntimeError("dictionary changed size during iteration")

    class BrokenToDict:
        def to_dict(self):
            raise ValueError("no")

        def __repr__(self):
            return "BrokenToDict()"

    values = console_routes.blackboard_values(["/a", "/b", "/c"], {"/a": Unreadable(), "/b": BrokenToDict(),
                                                                   "/c": {"deep": [[[["x"]]]]}})
    assert values[0]["value"] == "(could not read it just now: RuntimeError: dictionary changed size during iteration)"
    assert values[1]["value"] == "BrokenToDict()"
    assert values[2]["value"] == {"deep": [[["['x']"]]]}  # nesting abbreviated past PREVIEW_DEPTH


@pytest.mark.parametrize(("query", "message"), [
    ("", "name the keys to read: /v1/blackboard?key=/scene/objects&key=/decision/action"),
    ("?key=scene", "key 'scene': expected a blackboard key like /scene/objects (starting with '/', at most 256 characters)"),
    ("?" + "&".join(f"key=/k{i}" for i in range(65)), "65 keys asked for; at most 64 per request"),
    ("?keys=/a", "unknown query parameter(s) 'keys' on /v1/blackboard; allowed: ?key="),
])
def test_bad_blackboard_queries_are_400(console_daemon, query, message):
    _, _, _, url = console_daemon()
    status, _, body = fetch(url, "/v1/blackboard" + query)
    assert status == 400 and error_of(body) == message
