"""The robot application: a behaviour tree from YAML, ticked with the runtime's services.

    services = factory.build_services(RuntimeConfig(backend="sim", scene="kitchen"))
    try:
        app = Application(services, resources.default_tree())
        app.run(rate_hz=30, stop_event=stop)
    finally:
        app.close()
        factory.close_services(services)

One thread ticks (``tick``/``run``); others may call ``snapshot``, ``reload``, ``halt`` and
``history`` — a lock keeps them from interleaving with a tick. Slow work (the model, the
planner, the arm) runs in ``services.executor``; a tick never waits for it.
"""

from __future__ import annotations

import logging
import threading
import time
from pathlib import Path
from typing import Any

import py_trees
from py_trees.common import Access, Status

from manigpt_bt import resources
from manigpt_bt.actions import Action
from manigpt_bt.dialogue import Turn
from manigpt_bt.errors import UsageError
from manigpt_bt.runtime import factory
from manigpt_bt.runtime.config import RuntimeConfig
from manigpt_bt.runtime.services import Services
from manigpt_bt.tree.loader import build_tree, parse_tree
from manigpt_bt.tree.registry import Registry, default_registry
from manigpt_bt.tree.treespec import TreeSpec

log = logging.getLogger(__name__)

#: The tree the robot runs unless told otherwise.
DEFAULT_TREE = resources.default_tree()
#: Backends :func:`build_services` knows (the registry of :mod:`manigpt_bt.runtime.factory`).
BACKENDS = tuple(factory.BACKENDS)

_SCENE_KEY = "/scene/description"
_OBJECTS_KEY = "/scene/objects"
_HISTORY_KEY = "/dialogue/history"
_ACTION_KEY = "/decision/action"


def _node_snapshot(node: py_trees.behaviour.Behaviour) -> dict:
    spec = getattr(node, "spec", None)
    out = {
        "name": node.name,
        "type": spec.id if spec is not None else type(node).__name__,
        "status": node.status.value,
        "feedback": node.feedback_message,
        "children": [_node_snapshot(c) for c in node.children],
    }
    # For the web console's node details: a stable id (names repeat across subtrees), and a
    # skill's parameters (declared defaults filled in) and blackboard ports (port, key after
    # remapping, read or write).
    out["id"] = str(node.id)
    params = getattr(node, "params", None)
    if isinstance(params, dict):
        declared = getattr(spec, "params", None) or ()
        out["params"] = {p.name: p.default for p in declared if not getattr(p, "required", True)} | params
    keys = getattr(node, "keys", None)
    if isinstance(keys, dict):
        written = {*(getattr(spec, "writes", None) or ()), "reason"}
        out["keys"] = [{"port": port, "key": key, "access": "write" if port in written else "read"}
                       for port, key in keys.items()]
    return out


class Application:
    """A tree built from ``tree_path`` with ``services``; see the module docstring.

    ``registry`` defaults to every skill in ``manigpt_bt.skills``; tests pass one with doubles.
    """

    def __init__(self, services: Services, tree_path: str | Path = DEFAULT_TREE, registry: Registry | None = None):
        self.services = services
        self.registry = registry if registry is not None else default_registry()
        self._lock = threading.RLock()
        self._bb = py_trees.blackboard.Client(name="Application")
        for key in (_SCENE_KEY, _OBJECTS_KEY, _HISTORY_KEY, _ACTION_KEY):
            self._bb.register_key(key=key, access=Access.WRITE)
        self._bb.set(_HISTORY_KEY, [])  # a new application starts a new dialogue (restore_history resumes one)
        self._bb.set(_SCENE_KEY, self._scene_description())
        self.ticks = 0
        self.spec, self.tree = self._build(Path(tree_path))
        self.tree_path = Path(tree_path)
        self._emit_status("started")

    # -- building ----------------------------------------------------------------------------
    def _scene_description(self) -> str:
        scene = self.services.scene
        if isinstance(scene, str):
            return scene
        described = getattr(self.services.backend, "scene_description", None)
        return described if isinstance(described, str) else "a room"

    def _build(self, path: Path) -> tuple[TreeSpec, py_trees.trees.BehaviourTree]:
        spec = parse_tree(path, self.registry)
        tree = py_trees.trees.BehaviourTree(build_tree(spec, self.services))
        try:
            # INFINITE: a finite timeout installs a signal handler, which only the main thread may do.
            tree.setup(timeout=py_trees.common.Duration.INFINITE.value)
        except Exception:
            tree.shutdown()
            _unregister(tree.root)
            raise
        return spec, tree

    def _emit_status(self, event: str, **fields: Any) -> None:
        self.services.outbox.emit({"type": "status", "event": event, "tree": str(self.tree_path), **fields})

    # -- running -----------------------------------------------------------------------------
    def tick(self) -> Status:
        """Tick the tree once; returns the root's status."""
        with self._lock:
            self.tree.tick()
            self.ticks += 1
            return self.tree.root.status

    def run(self, rate_hz: float, stop_event: threading.Event) -> None:
        """Tick at ``rate_hz`` until ``stop_event`` is set; a slow tick is not made up for."""
        if rate_hz <= 0:
            raise UsageError(f"tick rate must be > 0 Hz, got {rate_hz}")
        period = 1.0 / rate_hz
        next_at = time.monotonic()
        while not stop_event.is_set():
            self.tick()
            next_at += period
            now = time.monotonic()
            if next_at < now:  # fell behind: start the schedule again rather than burst
                next_at = now
            stop_event.wait(next_at - now)

    def halt(self) -> None:
        """Stop what is running: cancel the tree's work in flight and stop the arm.

        The next tick starts a fresh turn (waiting for the person).
        """
        with self._lock:
            self.tree.root.stop(Status.INVALID)
        stop = getattr(self.services.backend, "stop", None)
        if callable(stop):
            stop()
        self._emit_status("halted")

    def reload(self, tree_path: str | Path) -> None:
        """Switch to the tree in ``tree_path``; an invalid tree raises and the running one stays."""
        path = Path(tree_path)
        spec, tree = self._build(path)  # raises TreeError before anything is touched
        with self._lock:
            old = self.tree
            old.root.stop(Status.INVALID)
            old.shutdown()
            _unregister(old.root)
            self.spec, self.tree, self.tree_path = spec, tree, path
        self._emit_status("reloaded")

    def close(self) -> None:
        """Cancel work in flight and shut the tree's behaviours down (services stay open).

        ``history`` and ``snapshot`` still answer afterwards; ticking again is not supported.
        """
        with self._lock:
            self.tree.root.stop(Status.INVALID)
            self.tree.shutdown()
            _unregister(self.tree.root)
        # The application's own client stays: history and snapshot still answer after close.

    # -- looking -----------------------------------------------------------------------------
    def snapshot(self) -> dict:
        """Each node's name, type, status, feedback and children; the current action; the objects."""
        with self._lock:
            action = self._get(_ACTION_KEY)
            objects = self._get(_OBJECTS_KEY) or []
            return {
                "tree": _node_snapshot(self.tree.root),
                "tree_path": str(self.tree_path),
                "ticks": self.ticks,
                "tip": self.tree.tip().name if self.tree.tip() is not None else None,
                "action": str(action) if isinstance(action, Action) else None,
                "scene": self._get(_SCENE_KEY),
                "objects": [_object_summary(o) for o in objects],
                "turns": len(self._get(_HISTORY_KEY) or []),
            }

    def _get(self, key: str) -> Any:
        try:
            return self._bb.get(key)
        except KeyError:
            return None

    @property
    def history(self) -> list[Turn]:
        """The finished turns of this dialogue, oldest first (a copy)."""
        with self._lock:
            return list(self._get(_HISTORY_KEY) or [])

    def restore_history(self, turns: list[Turn]) -> None:
        """Resume a dialogue: the model sees ``turns`` as the history from the next decision on."""
        if not all(isinstance(t, Turn) for t in turns):
            raise UsageError("restore_history needs a list of Turn")
        with self._lock:
            self._bb.set(_HISTORY_KEY, list(turns))


def _object_summary(obj: Any) -> dict:
    to_dict = getattr(obj, "to_dict", None)
    if callable(to_dict):  # a Detection knows its own JSON-ready summary (no mask)
        return to_dict()
    out: dict[str, Any] = {"label": getattr(obj, "label", str(obj))}
    for attr in ("bbox", "score", "position", "extent"):
        value = getattr(obj, attr, None)
        if value is not None:
            out[attr] = value.tolist() if hasattr(value, "tolist") else value
    return out


def _unregister(root: py_trees.behaviour.Behaviour) -> None:
    # The blackboard is process-wide; a replaced tree's clients would otherwise stay listed.
    for node in root.iterate():
        for client in getattr(node, "blackboards", []):
            client.unregister(clear=False)


def build_services(backend: str = "sim", scene: str = "kitchen", seed: int = 0, model_dir: str | None = None,
                   robot_path: str | Path | None = None, gui: bool = False, policy: Any = None,
                   real_time_factor: float = 1.0, scenes_file: str | Path | None = None,
                   detector: str | None = None) -> Services:
    """Services for a run, from keywords: a shorthand for
    ``factory.build_services(RuntimeConfig(...), policy=policy)`` — the one path every backend
    takes (see :mod:`manigpt_bt.runtime.factory`). Call :func:`close_services` when done.

    The factories are imported there, not at module level, so loading and validating trees never
    needs a simulator or a model.
    """
    config = RuntimeConfig(backend=backend, detector=detector, scene=scene, seed=seed,
                           model_dir=Path(model_dir) if model_dir else None,
                           robot_path=Path(robot_path) if robot_path else None,
                           scenes_file=Path(scenes_file) if scenes_file else None, gui=gui,
                           real_time_factor=real_time_factor)
    return factory.build_services(config, policy=policy)


def close_services(services: Services) -> None:
    """Stop the worker pool and leave the backend's context (disconnects the simulator)."""
    factory.close_services(services)
