"""Base classes of every registered behaviour.

Lifecycle (py_trees'): ``__init__`` needs no simulator or model, so a tree can be loaded and
drawn offline; ``setup()`` connects to services; ``initialise()`` starts work; ``update()``
polls and returns RUNNING while it goes on; ``terminate()`` cancels and may run twice
(SUCCESS then INVALID), so it is idempotent.

:class:`SlowSkill` is the one pattern for slow work (the model, IK and planning, the arm
moving): ``begin()`` reads the blackboard on the tick thread and returns a callable that runs
in a worker thread; ``finish(result)`` writes the result back on the tick thread. The tree
keeps ticking while the work is in flight.
"""

from __future__ import annotations

import concurrent.futures
import threading
from collections.abc import Callable
from typing import Any, ClassVar

import py_trees
from py_trees.common import Access, Status

from manigpt_bt.errors import ManiGptError, TreeError

#: Where every skill puts the person-readable reason of its FAILURE, for the reply generator.
REASON_KEY = "/outcome/reason"


class Skill(py_trees.behaviour.Behaviour):
    """A registered behaviour: parameters checked by the loader, blackboard ports from the spec.

    ``services`` is the runtime's :class:`~manigpt_bt.runtime.services.Services` (backend,
    policy, inbox …); ``keys`` maps each declared port to its (possibly remapped) key.
    """

    spec: ClassVar[Any]  # set by @register

    def __init__(self, name: str, services: Any = None, keys: dict[str, str] | None = None, *,
                 spec: Any = None, **params: Any):
        super().__init__(name=name)
        self.services = services
        self.params = params
        # ``spec`` is passed by the loader only for a class that was not registered itself
        # (a test double substituted for a registered id); registered classes carry theirs.
        spec = spec if spec is not None else type(self).spec
        self.spec = spec
        self.keys = dict(spec.reads) | dict(spec.writes) | {"reason": REASON_KEY}
        self.keys.update(keys or {})
        self.bb = self.attach_blackboard_client(name=name)
        written = {self.keys[port] for port in [*spec.writes, "reason"]}
        # WRITE access also reads; a key registered both ways breaks py_trees' unregister.
        for port in spec.reads:
            if self.keys[port] not in written:
                self.bb.register_key(key=self.keys[port], access=Access.READ)
        for key in written:
            self.bb.register_key(key=key, access=Access.WRITE)
        self.last_error: str = ""

    def service(self, name: str) -> Any:
        """The runtime service ``name``; a :class:`TreeError` saying so when this run lacks it."""
        if self.services is None:
            raise TreeError(f"behaviour {self.name!r} needs the runtime's services (none were given to the tree)")
        return self.services.require(name, repr(self.name))

    def robot_settings(self) -> Any:
        """The robot's settings: ``services.robot``, else the backend's own."""
        robot = getattr(self.services, "robot", None) or getattr(self.service("backend"), "robot", None)
        if robot is None:
            raise TreeError(f"behaviour {self.name!r} needs the robot settings (services.robot)")
        return robot

    # Blackboard access by port name, so remapping stays invisible to skill code.
    def read(self, port: str, default: Any = None) -> Any:
        try:
            return self.bb.get(self.keys[port])
        except KeyError:
            return default

    def write(self, port: str, value: Any) -> None:
        self.bb.set(self.keys[port], value, overwrite=True)

    def fail(self, reason: str) -> Status:
        """Record ``reason`` for the reply and return FAILURE."""
        self.last_error = reason
        self.feedback_message = reason
        self.write("reason", reason)
        self.logger.debug(f"{self.name}: {reason}")
        return Status.FAILURE


class SlowSkill(Skill):
    """A skill whose work runs in a worker thread; the tick never blocks on it."""

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._future: concurrent.futures.Future | None = None
        self._cancel = threading.Event()
        self._lock = threading.Lock()

    # -- to override -------------------------------------------------------------------
    def begin(self) -> Callable[[threading.Event], Any]:
        """Read inputs on the tick thread; return the work, called as ``work(cancel_event)``."""
        raise NotImplementedError

    def finish(self, result: Any) -> Status:
        """Write the result back (tick thread); return SUCCESS or FAILURE."""
        return Status.SUCCESS

    def cancel(self) -> None:
        """Stop the work in flight (e.g. halt the arm). Called at most once per start."""

    # -- lifecycle -----------------------------------------------------------------------
    def _executor(self) -> concurrent.futures.Executor:
        executor = getattr(self.services, "executor", None)
        if executor is None:
            executor = _fallback_executor()
        return executor

    def initialise(self) -> None:
        self._cancel = threading.Event()
        self._future = None
        self.feedback_message = "starting"
        try:
            work = self.begin()
        except ManiGptError as exc:
            self._start_error = exc.reason
            return
        self._start_error = None
        cancel = self._cancel
        self._future = self._executor().submit(work, cancel)

    def update(self) -> Status:
        if self._future is None:
            return self.fail(self._start_error or "could not start")
        if not self._future.done():
            self.feedback_message = "running"
            return Status.RUNNING
        future, self._future = self._future, None
        try:
            result = future.result()
        except ManiGptError as exc:
            return self.fail(exc.reason)
        except Exception as exc:  # a bug in a worker must not kill the tick loop
            self.logger.error(f"{self.name}: unexpected {type(exc).__name__}: {exc}")
            return self.fail(f"internal error in {self.name}: {exc}")
        try:
            return self.finish(result)
        except ManiGptError as exc:
            return self.fail(exc.reason)

    def terminate(self, new_status: Status) -> None:
        with self._lock:
            future, self._future = self._future, None
            if future is not None and not future.done():
                self._cancel.set()
                future.cancel()
                self.cancel()


_FALLBACK: concurrent.futures.ThreadPoolExecutor | None = None
_FALLBACK_LOCK = threading.Lock()


def _fallback_executor() -> concurrent.futures.ThreadPoolExecutor:
    # Used only when a tree runs without Services (tests that tick a bare tree).
    global _FALLBACK
    with _FALLBACK_LOCK:
        if _FALLBACK is None:
            _FALLBACK = concurrent.futures.ThreadPoolExecutor(max_workers=4, thread_name_prefix="skill")
        return _FALLBACK
