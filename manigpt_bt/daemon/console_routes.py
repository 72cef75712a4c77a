"""The web console's side of the daemon: the page, its static files, the camera and the robot.

The console (``manigpt_bt/daemon/console/``: plain HTML, CSS and JavaScript, nothing fetched
from elsewhere) talks to the same JSON API as every other client; this module adds what only
a browser needs:

    GET /                          the single-page console (no token needed: it holds no data)
    GET /console/console.css       its style sheet
    GET /console/console.js        its script
    GET /v1/camera.png             the robot's latest wrist-camera view with the detections drawn
    GET /v1/detections             what the robot saw last, as JSON (no masks)
    GET /v1/robot                  joint positions, gripper, the skill running now, backend health
    GET /v1/blackboard?key=K...    a short, bounded preview of the current value of each key K

The camera image is the frame the robot last *perceived*: :class:`CameraFeed` wraps the
detector's ``detect`` so that every frame the tree looks at is kept with the detections made
from it, and the boxes drawn always belong to the image they are drawn on. Rendering a
simulator frame holds the simulator for about half a second, so a fresh capture (``?live=1``)
is made at most once per :data:`LIVE_MIN_INTERVAL_S` and shared by every viewer.

:func:`handle` is called by :class:`manigpt_bt.daemon.api.Api` before its own routes (after the
Host and Origin checks); it answers the paths above and leaves every other path to the API. The token rule is the API's:
with a token configured, everything but the page and its static files needs the bearer header.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import threading
import time
import zlib
from dataclasses import dataclass
from importlib import resources
from typing import Any

import numpy as np

from manigpt_bt.daemon.responses import json_response

log = logging.getLogger("manigpt_bt.daemon.console")

#: Static files of the console: URL path → (file in ``manigpt_bt/daemon/console``, content type).
#: A fixed table, not a directory listing: no request path ever reaches the file system.
STATIC_FILES: dict[str, tuple[str, str]] = {
    "/": ("index.html", "text/html; charset=utf-8"),
    "/index.html": ("index.html", "text/html; charset=utf-8"),
    "/console/console.css": ("console.css", "text/css; charset=utf-8"),
    "/console/console.js": ("console.js", "text/javascript; charset=utf-8"),
}
#: The console's data routes (token rules as the API's).
DATA_ROUTES = ("/v1/camera.png", "/v1/detections", "/v1/robot", "/v1/blackboard")

#: The page may load only its own files and talk only to this daemon.
CONTENT_SECURITY_POLICY = ("default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' blob: data:; "
                           "connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'")
#: Fresh captures of the simulator's camera stall its physics for ~0.5 s each: at most this often (s).
LIVE_MIN_INTERVAL_S = 2.0
#: Query parameters each data route accepts; anything else is a 400 (a typo would otherwise be silent).
_QUERY_PARAMS = {"/v1/camera.png": {"live"}, "/v1/detections": set(), "/v1/robot": set(), "/v1/blackboard": {"key"}}
#: Bounds of ``GET /v1/blackboard``: keys per request, characters per key, and the preview's size.
MAX_KEYS = 64
MAX_KEY_CHARS = 256
PREVIEW_ITEMS = 20  # list items and mapping entries shown; the rest are counted
PREVIEW_CHARS = 300  # characters of a string or repr shown
PREVIEW_DEPTH = 4  # nesting shown; deeper values are abbreviated


class ConsoleError(Exception):
    """Ends a console request with ``status`` and ``{"error": message}``, as the API's errors do."""

    def __init__(self, status: int, message: str, headers: dict[str, str] | None = None):
        super().__init__(message)
        self.status = status
        self.message = message
        self.headers = headers or {}


# -- the camera ---------------------------------------------------------------------------
@dataclass(frozen=True)
class PerceivedFrame:
    """One camera frame and the detections made from it.

    ``seq`` counts frames over the daemon's life (1 is the first); ``captured_at`` is wall-clock
    time (s since the epoch); ``source`` is ``perceived`` (the tree looked) or ``live`` (a viewer
    asked for a fresh capture, detected with the same detector but not written anywhere).
    """

    seq: int
    frame: Any  # manigpt_bt.robot.backend.CameraFrame
    detections: tuple
    captured_at: float
    source: str

    def meta(self) -> dict:
        """What ``GET /v1/detections`` says about the frame."""
        return {"seq": self.seq, "source": self.source, "captured_at": round(self.captured_at, 3),
                "stamp_s": round(float(getattr(self.frame, "stamp_s", 0.0) or 0.0), 3),
                "width_px": int(self.frame.rgb.shape[1]), "height_px": int(self.frame.rgb.shape[0]),
                "objects": len(self.detections)}


class CameraFeed:
    """Keeps the last frame the tree perceived, and renders it with its boxes as PNG.

    ``services`` is the runtime's :class:`~manigpt_bt.runtime.services.Services`. The detector's
    ``detect`` is wrapped on that one object (the skills hold the same object), which is how
    every frame the tree looks at passes through here without the skills knowing.
    """

    def __init__(self, services: Any, clock=time.time, monotonic=time.monotonic):
        self.services = services
        self._clock = clock
        self._monotonic = monotonic
        self._lock = threading.Lock()
        self._live_lock = threading.Lock()  # one capture at a time; the others wait and share it
        self._seq = 0
        self._perceived: PerceivedFrame | None = None
        self._live: PerceivedFrame | None = None
        self._live_at = -float("inf")
        self._png_cache: tuple[int, bytes] | None = None
        self.tapped = self._tap(getattr(services, "detector", None))

    def _tap(self, detector: Any) -> bool:
        detect = getattr(detector, "detect", None)
        if not callable(detect):
            return False
        if getattr(detect, "_console_feed", None) is not None:
            detect = detect._console_original  # a second daemon in one process: wrap the original once

        def detect_and_keep(frame: Any, *args: Any, **kwargs: Any) -> Any:
            detections = detect(frame, *args, **kwargs)
            try:
                self.record(frame, detections, source="perceived")
            except Exception:  # the console must never break the robot's perception
                log.warning("could not keep the perceived frame", exc_info=True)
            return detections

        detect_and_keep._console_feed = self  # type: ignore[attr-defined]
        detect_and_keep._console_original = detect  # type: ignore[attr-defined]
        try:
            detector.detect = detect_and_keep
        except (AttributeError, TypeError):  # a detector with __slots__ or a read-only method
            return False
        return True

    def record(self, frame: Any, detections: Any, source: str = "perceived") -> PerceivedFrame | None:
        """Keep ``frame`` (with an ``rgb`` (H, W, 3) uint8 array) and its detections; returns the record."""
        rgb = getattr(frame, "rgb", None)
        if not isinstance(rgb, np.ndarray) or rgb.ndim != 3 or rgb.shape[2] != 3:
            return None
        with self._lock:
            self._seq += 1
            record = PerceivedFrame(self._seq, frame, tuple(detections or ()), self._clock(), source)
            if source == "perceived":
                self._perceived = record
            else:
                self._live = record
        return record

    @property
    def perceived(self) -> PerceivedFrame | None:
        """The frame the tree looked at last, or None before its first look."""
        with self._lock:
            return self._perceived

    def live(self) -> PerceivedFrame:
        """A fresh capture, or the last one if it is younger than :data:`LIVE_MIN_INTERVAL_S`."""
        backend = getattr(self.services, "backend", None)
        capture = getattr(backend, "capture", None)
        if not callable(capture):
            raise ConsoleError(503, "this robot has no camera to show (the backend has no capture())")
        with self._live_lock:
            with self._lock:
                recent = self._live if self._monotonic() - self._live_at < LIVE_MIN_INTERVAL_S else None
            if recent is not None:
                return recent
            try:
                frame = capture()
            except Exception as exc:
                log.warning("live capture failed", exc_info=True)
                raise ConsoleError(503, f"the camera did not give an image: {_describe(exc)}") from None
            detections: Any = ()
            detector = getattr(self.services, "detector", None)
            detect = getattr(getattr(detector, "detect", None), "_console_original", None) or \
                getattr(detector, "detect", None)
            if callable(detect):
                try:
                    detections = detect(frame)
                except Exception:  # an image without boxes beats no image
                    log.warning("detection on the live frame failed", exc_info=True)
            record = self.record(frame, detections, source="live")
            if record is None:
                raise ConsoleError(503, "the camera gave no colour image")
            with self._lock:
                self._live_at = self._monotonic()
            return record

    def png(self, record: PerceivedFrame) -> bytes:
        """``record`` drawn with its boxes, PNG-encoded (cached per frame)."""
        cached = self._png_cache
        if cached is not None and cached[0] == record.seq:
            return cached[1]
        data = render_png(record.frame.rgb, record.detections)
        self._png_cache = (record.seq, data)
        return data


#: Box colours (BGR), picked per label so that one object keeps its colour from frame to frame.
_PALETTE = [(48, 130, 245), (75, 180, 60), (60, 60, 230), (200, 130, 0), (180, 30, 145), (0, 190, 220),
            (140, 140, 40), (100, 70, 200), (40, 160, 160), (230, 90, 120)]


def _label_colours(labels: list[str]) -> dict[str, tuple[int, int, int]]:
    """A colour per label: stable across frames (a hash), moved on to the next free one when two
    labels of one frame would share it (up to the palette's size)."""
    colours: dict[str, tuple[int, int, int]] = {}
    used: set[int] = set()
    for label in sorted(set(labels)):
        index = zlib.crc32(label.encode()) % len(_PALETTE)
        for step in range(len(_PALETTE)):
            if (index + step) % len(_PALETTE) not in used:
                index = (index + step) % len(_PALETTE)
                break
        used.add(index)
        colours[label] = _PALETTE[index]
    return colours


def _box_of(detection: Any) -> tuple[str, float | None, tuple[int, int, int, int]] | None:
    """(label, score, [x0, y0, x1, y1]) from a Detection or its JSON summary; None if it has no box."""
    if isinstance(detection, dict):
        label, score, box = detection.get("label"), detection.get("score"), detection.get("bbox_px")
    else:
        label, score, box = getattr(detection, "label", None), getattr(detection, "score", None), \
            getattr(detection, "bbox", None)
    try:
        x0, y0, x1, y1 = (int(round(float(v))) for v in box)
    except (TypeError, ValueError):
        return None
    score_value = float(score) if isinstance(score, int | float | np.floating) else None
    return str(label if label is not None else "?"), score_value, (x0, y0, x1, y1)


def render_png(rgb: np.ndarray, detections: Any) -> bytes:
    """The (H, W, 3) RGB image with each detection's box and label drawn, as PNG bytes.

    Boxes are ``[x0, y0, x1, y1]`` px with x1, y1 exclusive (the Detection convention); boxes
    partly outside the image are clipped, boxes entirely outside or malformed are skipped.
    """
    import cv2  # the API itself never needs OpenCV; only this route does

    image = cv2.cvtColor(np.ascontiguousarray(rgb, dtype=np.uint8), cv2.COLOR_RGB2BGR)
    height, width = image.shape[:2]
    scale = max(0.4, min(width, height) / 960)
    thickness = max(2, round(3 * scale))
    boxes = [b for b in map(_box_of, detections or ()) if b is not None]
    colours = _label_colours([label for label, _, _ in boxes])
    for label, score, (x0, y0, x1, y1) in boxes:
        x0, y0 = max(0, x0), max(0, y0)
        x1, y1 = min(width, x1) - 1, min(height, y1) - 1
        if x1 < x0 or y1 < y0:
            continue
        colour = colours[label]
        cv2.rectangle(image, (x0, y0), (x1, y1), colour, thickness)
        text = label if score is None or score >= 0.995 else f"{label} {score:.2f}"
        (tw, th), baseline = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, scale, 1)
        # The label sits above the box, or inside its top edge when the box touches the image top.
        ty = y0 - 4 if y0 - th - baseline - 4 >= 0 else y0 + th + 4
        tx = min(x0, max(0, width - tw - 4))
        cv2.rectangle(image, (tx, ty - th - 3), (tx + tw + 4, ty + baseline - 1), colour, cv2.FILLED)
        cv2.putText(image, text, (tx + 2, ty - 1), cv2.FONT_HERSHEY_SIMPLEX, scale, (255, 255, 255), 1, cv2.LINE_AA)
    ok, encoded = cv2.imencode(".png", image)
    if not ok:
        raise ConsoleError(500, "could not encode the camera image as PNG")
    return encoded.tobytes()


# -- the robot ----------------------------------------------------------------------------
def running_skill(node: Any) -> dict | None:
    """The deepest RUNNING node of a tree snapshot (what the robot is doing now), or None."""
    if not isinstance(node, dict) or node.get("status") != "RUNNING":
        return None
    for child in node.get("children") or ():
        deeper = running_skill(child)
        if deeper is not None:
            return deeper
    return {"name": node.get("name"), "type": node.get("type"), "feedback": node.get("feedback") or ""}


def robot_state(core: Any) -> dict:
    """``GET /v1/robot``: joints (rad), gripper (m), the running skill and the backend's health.

    A part the backend cannot give is ``null`` with a line in ``errors``; the rest still answers.
    """
    services = getattr(core, "services", None)
    backend = getattr(services, "backend", None)
    robot = getattr(services, "robot", None) or getattr(backend, "robot", None)
    errors: list[str] = []
    status = core.status()
    body: dict[str, Any] = {
        "joints": None, "gripper": None, "moving": None,
        "skill": running_skill(status.get("tree")), "action": status.get("action"), "tip": status.get("tip"),
        "backend": (status.get("daemon") or {}).get("backend"), "errors": errors,
    }
    if backend is None:
        errors.append("this daemon has no robot backend")
        return body
    names = list(getattr(robot, "arm_joints", []) or [])
    lower = list(getattr(robot, "lower_rad", ()) or ())
    upper = list(getattr(robot, "upper_rad", ()) or ())
    try:
        positions = [float(v) for v in np.asarray(backend.joint_positions(), dtype=float).ravel()]
    except Exception as exc:
        errors.append(f"joint positions: {_describe(exc)}")
    else:
        body["joints"] = [{
            "name": names[i] if i < len(names) else f"joint_{i + 1}",
            "position_rad": round(q, 5),
            "lower_rad": _finite(lower[i]) if i < len(lower) else None,
            "upper_rad": _finite(upper[i]) if i < len(upper) else None,
        } for i, q in enumerate(positions)]
    try:
        gripper = backend.gripper_state()
    except Exception as exc:
        errors.append(f"gripper: {_describe(exc)}")
    else:
        stroke = getattr(getattr(robot, "gripper", None), "stroke_m", None)
        body["gripper"] = {"width_m": round(float(gripper.width_m), 5), "grasped": bool(gripper.grasped),
                           "holding": gripper.holding,
                           "max_width_m": float(stroke[1]) if stroke is not None and len(stroke) > 1 else None}
    try:
        health = core.health()[1].get("backend")
    except Exception as exc:
        errors.append(f"health: {_describe(exc)}")
    else:
        details = (health or {}).get("details") if isinstance(health, dict) else None
        body["moving"] = bool(details.get("moving")) if isinstance(details, dict) and "moving" in details else None
        body["health"] = health
    return body


# -- the blackboard ------------------------------------------------------------------------
def _clip(text: str) -> str:
    return text if len(text) <= PREVIEW_CHARS else text[:PREVIEW_CHARS] + f"… ({len(text)} characters)"


def preview(value: Any, depth: int = 0) -> Any:
    """A JSON-ready, bounded picture of a blackboard value, for people (not for parsing).

    Strings and reprs are clipped, lists and mappings show their first :data:`PREVIEW_ITEMS`
    and count the rest, arrays larger than 16 values show their shape, a value with
    ``to_dict()`` (a Detection) shows that (no mask), a class with its own ``__str__`` (an
    Action) shows that, other dataclasses their fields; nesting stops at :data:`PREVIEW_DEPTH`.
    """
    if value is None or isinstance(value, bool | int):
        return value
    if isinstance(value, float):
        return round(value, 6) if math.isfinite(value) else str(value)
    if isinstance(value, str):
        return _clip(value)
    if isinstance(value, np.generic):
        return preview(value.item(), depth)
    if isinstance(value, np.ndarray):
        if value.size > 16:
            return f"array of shape {tuple(value.shape)}, {value.dtype}"
        return preview(value.tolist(), depth)
    if depth >= PREVIEW_DEPTH:
        return _clip(repr(value))
    to_dict = getattr(value, "to_dict", None)
    if callable(to_dict):
        try:
            return preview(to_dict(), depth)
        except Exception:  # a broken to_dict: fall back to the repr below
            pass
    if type(value).__str__ is not object.__str__ and not isinstance(value, dict | list | tuple | set | frozenset):
        return _clip(str(value))
    if isinstance(value, dict):
        items = list(value.items())
        out = {str(k): preview(v, depth + 1) for k, v in items[:PREVIEW_ITEMS]}
        if len(items) > PREVIEW_ITEMS:
            out["…"] = f"{len(items) - PREVIEW_ITEMS} more"
        return out
    if isinstance(value, list | tuple | set | frozenset):
        items = list(value)
        out = [preview(v, depth + 1) for v in items[:PREVIEW_ITEMS]]
        if len(items) > PREVIEW_ITEMS:
            out.append(f"… {len(items) - PREVIEW_ITEMS} more")
        return out
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: preview(getattr(value, f.name, None), depth + 1) for f in dataclasses.fields(value)}
    return _clip(repr(value))


def blackboard_values(keys: list[str], storage: Any = None) -> list[dict]:
    """``[{"key", "set", "value"}]`` for each key, read from py_trees' blackboard (or ``storage``).

    The tree writes while this reads; a value that cannot be read this instant says so.
    """
    if storage is None:
        import py_trees

        storage = py_trees.blackboard.Blackboard.storage
    out = []
    for key in keys:
        entry: dict[str, Any] = {"key": key, "set": key in storage}
        if entry["set"]:
            try:
                entry["value"] = preview(storage[key])
            except Exception as exc:  # changed under us (a mapping resized while read), or gone
                entry["value"] = f"(could not read it just now: {_describe(exc)})"
        out.append(entry)
    return out


def _blackboard_keys(query: dict[str, list[str]]) -> list[str]:
    keys = query.get("key") or []
    if not keys:
        raise ConsoleError(400, "name the keys to read: /v1/blackboard?key=/scene/objects&key=/decision/action")
    if len(keys) > MAX_KEYS:
        raise ConsoleError(400, f"{len(keys)} keys asked for; at most {MAX_KEYS} per request")
    for key in keys:
        if not key.startswith("/") or len(key) > MAX_KEY_CHARS:
            raise ConsoleError(400, f"key {key[:40]!r}: expected a blackboard key like /scene/objects "
                                    f"(starting with '/', at most {MAX_KEY_CHARS} characters)")
    return list(dict.fromkeys(keys))  # each once, in the order asked


def _finite(value: Any) -> float | None:
    value = float(value)
    return round(value, 5) if np.isfinite(value) else None


def _describe(exc: BaseException) -> str:
    """One line for a person: the error's message, never a traceback."""
    message = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
    return f"{type(exc).__name__}: {message}" if message else type(exc).__name__


def detection_summary(obj: Any) -> dict:
    """A scene object from the status snapshot as the console's JSON (a bare label becomes ``{"label"}``)."""
    if isinstance(obj, dict):
        return {k: v for k, v in obj.items() if k != "mask"}
    return {"label": str(obj)}


# -- the routes ---------------------------------------------------------------------------
class Console:
    """The console's state in one daemon: its static files (read once) and its camera feed."""

    def __init__(self, core: Any):
        self.core = core
        self.feed = CameraFeed(getattr(core, "services", None))
        self._files: dict[str, bytes] = {}
        self._files_lock = threading.Lock()

    def static(self, name: str) -> bytes:
        with self._files_lock:
            data = self._files.get(name)
            if data is None:
                try:
                    data = resources.files("manigpt_bt.daemon").joinpath("console", name).read_bytes()
                except (FileNotFoundError, OSError):
                    raise ConsoleError(404, f"the console's file {name} is missing from this installation; "
                                            "reinstall manigpt-bt") from None
                self._files[name] = data
        return data


def attach(server: Any) -> Console:
    """Give ``server`` (an :class:`~manigpt_bt.daemon.api.ApiServer`) its console; call once, at construction.

    The camera feed has to be in place before the tree's first look, so this is not left to the
    first request.
    """
    console = Console(server.core)
    server.console = console
    return console


def handle(api: Any, request: Any, method: str, path: str) -> Any:
    """An awaitable answer if ``path`` is the console's; None leaves the request to the API's routes.

    ``api`` is the :class:`~manigpt_bt.daemon.api.Api` (its server, auth and answers);
    ``request`` a Starlette request. The Host and Origin checks have run already.
    """
    if path not in STATIC_FILES and path not in DATA_ROUTES:
        return None
    return _answer(api, request, method, path)


async def _answer(api: Any, request: Any, method: str, path: str) -> Any:

    server = api.server
    console = getattr(server, "console", None) or attach(server)
    try:
        if method != "GET":
            raise ConsoleError(405, f"{method} is not allowed on {path}; use GET", {"Allow": "GET"})
        if path in STATIC_FILES:
            name, content_type = STATIC_FILES[path]
            headers = {"Cache-Control": "no-cache"}
            if name == "index.html":
                headers |= {"Content-Security-Policy": CONTENT_SECURITY_POLICY, "X-Frame-Options": "DENY",
                            "Referrer-Policy": "no-referrer"}
            return _bytes(200, content_type, console.static(name), headers)
        if not server.auth.allows(request.headers.get("authorization")):
            raise ConsoleError(401, "missing or wrong bearer token", {"WWW-Authenticate": 'Bearer realm="manigpt-bt"'})
        query = {key: request.query_params.getlist(key) for key in request.query_params}
        unknown = sorted(set(query) - _QUERY_PARAMS[path])
        if unknown:
            allowed = ", ".join(f"?{p}=" for p in sorted(_QUERY_PARAMS[path])) or "none"
            raise ConsoleError(400, f"unknown query parameter(s) {', '.join(repr(u[:40]) for u in unknown)} on "
                                    f"{path}; allowed: {allowed}")
        import anyio.to_thread

        # Rendering and the robot's state touch the simulator or the arm: off the event loop.
        if path == "/v1/camera.png":
            return await anyio.to_thread.run_sync(_camera, request.headers.get("if-none-match"), console, query)
        if path == "/v1/detections":
            return json_response(200, await anyio.to_thread.run_sync(_detections, console))
        if path == "/v1/blackboard":
            keys = _blackboard_keys(query)
            return json_response(200, {"values": await anyio.to_thread.run_sync(blackboard_values, keys)})
        return json_response(200, await anyio.to_thread.run_sync(robot_state, console.core))
    except ConsoleError as exc:
        return json_response(exc.status, {"error": exc.message}, exc.headers)


def _camera(if_none_match: str | None, console: Console, query: dict[str, list[str]]) -> Any:
    live_values = query.get("live") or ["0"]
    if live_values[0] not in ("0", "1", "true", "false"):
        raise ConsoleError(400, f"?live={live_values[0][:40]!r}: expected 1 or 0")
    live = live_values[0] in ("1", "true")
    record = console.feed.live() if live else console.feed.perceived
    if record is None and not console.feed.tapped:
        raise ConsoleError(404, "this daemon keeps no perceived frames (it has no detector service); "
                                "ask for a fresh capture with ?live=1")
    if record is None:
        raise ConsoleError(404, "the robot has not looked at the table yet; ask again after its first look, "
                                "or ask for a fresh capture with ?live=1")
    etag = f'"frame-{record.seq}"'
    headers = {"Cache-Control": "no-cache", "ETag": etag, "X-Frame-Seq": str(record.seq),
               "X-Frame-Source": record.source, "X-Frame-Objects": str(len(record.detections))}
    if if_none_match == etag:
        return _bytes(304, None, b"", headers)
    return _bytes(200, "image/png", console.feed.png(record), headers)


def _detections(console: Console) -> dict:
    status = console.core.status()
    perceived = console.feed.perceived
    return {
        "detections": [detection_summary(o) for o in status.get("objects") or []],
        "scene": status.get("scene"),
        "frame": perceived.meta() if perceived is not None else None,
        # False: the tree's looks cannot be kept (no detector service); only ?live=1 images exist.
        "perceived_frames": console.feed.tapped,
    }


def _bytes(status: int, content_type: str | None, data: bytes, headers: dict[str, str]) -> Any:
    from starlette.responses import Response

    # A 304 has no body, and no length of one.
    return Response(data if status != 304 else b"", status_code=status, media_type=content_type,
                    headers={"X-Content-Type-Options": "nosniff", **headers})
