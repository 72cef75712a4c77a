"""What the runtime hands every behaviour: the robot, the model, the person, and a worker pool.

Behaviours receive this object at construction and take what they need in ``setup()``;
a field left ``None`` is a service this run does not have (a tree that needs it fails setup
with a clear message).
"""

from __future__ import annotations

import concurrent.futures
import queue
import threading
from dataclasses import dataclass, field
from typing import Any


class Inbox:
    """Utterances from the person, in order. The daemon and the terminal put; a skill takes."""

    def __init__(self) -> None:
        self._q: queue.Queue[tuple[Any, str]] = queue.Queue()

    def put(self, text: str, turn_id: Any = None) -> None:
        self._q.put((turn_id, text))

    def get_nowait(self) -> tuple[Any, str] | None:
        try:
            return self._q.get_nowait()
        except queue.Empty:
            return None

    def __len__(self) -> int:
        return self._q.qsize()


class Outbox:
    """What the robot says, with the turn it answers; listeners (terminal, daemon) subscribe."""

    def __init__(self) -> None:
        self._listeners: list[Any] = []
        self._lock = threading.Lock()

    def subscribe(self, fn: Any) -> None:
        with self._lock:
            self._listeners.append(fn)

    def emit(self, event: dict) -> None:
        with self._lock:
            listeners = list(self._listeners)
        for fn in listeners:
            fn(event)


@dataclass
class Services:
    """Shared services. ``backend`` is a RobotBackend, ``policy`` a Mani-GPT Policy."""

    backend: Any = None
    policy: Any = None
    detector: Any = None
    robot: Any = None  # the robot's settings (RobotConfig)
    motion: Any = None  # IK + planner facade for the grasp skills
    scene: Any = None  # the scene description / spec in use
    inbox: Inbox = field(default_factory=Inbox)
    outbox: Outbox = field(default_factory=Outbox)
    executor: concurrent.futures.Executor = field(
        default_factory=lambda: concurrent.futures.ThreadPoolExecutor(max_workers=4, thread_name_prefix="skill"))
    settings: dict = field(default_factory=dict)  # free-form run options (e.g. handover wait)

    def require(self, name: str, who: str) -> Any:
        value = getattr(self, name)
        if value is None:
            from manigpt_bt.errors import TreeError

            raise TreeError(f"{who} needs the {name!r} service, which this run does not provide")
        return value
