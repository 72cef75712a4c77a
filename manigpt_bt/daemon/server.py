"""The daemon: the tree ticking in its thread, the HTTP API in its threads, the turn store, signals.

Lifecycle:

- start: lock the state directory (one daemon per directory), give the tree its history back,
  re-queue the turns a previous run acknowledged, start ticking, start serving.
- SIGTERM / SIGINT: take no new turns, halt the arm (it holds where it is), stop ticking,
  close the API and the event streams, close the store; exit 0 within ``shutdown_grace_s``.
- SIGHUP: reload the tree file between two ticks; an invalid file is rejected and logged and
  the running tree goes on.
"""

from __future__ import annotations

import dataclasses
import fcntl
import json
import logging
import os
import signal
import threading
import time
from pathlib import Path
from typing import Any, Protocol

from manigpt_bt.daemon.api import ApiServer, handling_figures
from manigpt_bt.daemon.auth import BearerAuth, load_token
from manigpt_bt.daemon.config import DaemonConfig
from manigpt_bt.daemon.conversation import Conversation
from manigpt_bt.daemon.events import EventHub
from manigpt_bt.daemon.logs import log_event
from manigpt_bt.daemon.store import TurnStore
from manigpt_bt.daemon.tick_loop import ReloadRequest, TickLoop
from manigpt_bt.errors import DaemonError

log = logging.getLogger("manigpt_bt.daemon")

#: How long a backend health answer is reused: a health probe must not hammer the arm's controller.
BACKEND_HEALTH_TTL_S = 1.0


class TreeRuntime(Protocol):
    """What the daemon needs of :class:`manigpt_bt.runtime.app.Application`."""

    def tick(self) -> None: ...
    def snapshot(self) -> dict: ...
    def reload(self, tree_path: Any) -> None: ...
    def halt(self) -> None: ...
    def restore_history(self, turns: list) -> None: ...


def jsonable(value: Any) -> Any:
    """Dataclasses, enums and numpy scalars to plain JSON values (for health and status bodies)."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return jsonable(dataclasses.asdict(value))
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple | set | frozenset):
        return [jsonable(v) for v in value]
    if isinstance(value, str | int | float | bool) or value is None:
        return value
    if hasattr(value, "item"):  # numpy scalar
        try:
            return value.item()
        except (TypeError, ValueError):
            pass
    if hasattr(value, "value") and hasattr(value, "name"):  # enum (py_trees Status)
        return str(value.value)
    return str(value)


def _bounded(fn: Any, timeout_s: float) -> tuple[bool, Any]:
    """Run ``fn()`` in a helper thread for at most ``timeout_s``: ``(True, result)`` or ``(False, why)``."""
    box: dict[str, Any] = {}

    def run() -> None:
        try:
            box["result"] = fn()
        except Exception as exc:
            box["error"] = f"{type(exc).__name__}: {exc}"

    thread = threading.Thread(target=run, name=f"bounded-{getattr(fn, '__name__', 'call')}", daemon=True)
    thread.start()
    thread.join(timeout_s)
    if thread.is_alive():
        return False, f"{getattr(fn, '__qualname__', 'the call')} did not return within {timeout_s} s"
    if "error" in box:
        return False, box["error"]
    return True, box.get("result")


class StateDirLock:
    """An exclusive ``flock`` on ``state_dir/daemon.lock``: two daemons must not share one store."""

    def __init__(self, state_dir: Path):
        self.path = Path(state_dir) / "daemon.lock"
        self._fd: int | None = None

    def acquire(self) -> None:
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o600)
        except OSError as exc:
            raise DaemonError(f"cannot use the state directory {self.path.parent}: {exc.strerror or exc}") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.read(fd, 32).decode(errors="replace").strip() or "?"
            os.close(fd)
            raise DaemonError(f"another daemon (pid {holder}) already uses the state directory "
                              f"{self.path.parent}; stop it or give another --state-dir") from None
        os.ftruncate(fd, 0)
        os.write(fd, str(os.getpid()).encode())
        self._fd = fd

    def release(self) -> None:
        if self._fd is not None:
            fcntl.flock(self._fd, fcntl.LOCK_UN)
            os.close(self._fd)
            self._fd = None


class Daemon:
    """Runs one tree runtime behind the HTTP API.

    ``app`` is the tree runtime, ``services`` its :class:`~manigpt_bt.runtime.services.Services`
    (the daemon puts utterances in ``services.inbox`` and listens on ``services.outbox``).
    ``backend_name`` is only reported; ``on_close`` callables run last on shutdown (closing the
    robot backend, for instance).
    """

    def __init__(self, config: DaemonConfig, app: TreeRuntime, services: Any, *, backend_name: str = "",
                 on_close: list | None = None):
        config.validate()
        self.config = config
        self.app = app
        self.services = services
        self.backend_name = backend_name
        self._on_close = list(on_close or [])
        self.auth = BearerAuth(load_token(config.token_file) if config.token_file else None)
        self.hub = EventHub()
        self._lock = StateDirLock(config.state_dir)
        self.store: TurnStore | None = None
        self.conversation: Conversation | None = None
        self.tick_loop = TickLoop(app, config.rate_hz)
        self.server: ApiServer | None = None
        self._serve_thread: threading.Thread | None = None
        self._stop_requested = threading.Event()
        self._stopped = False
        self._started_at = 0.0
        self._health_cache: tuple[float, bool, Any] = (0.0, True, None)
        self._health_lock = threading.Lock()
        self._status_cache: tuple[Any, dict] = (None, {})

    # -- start ----------------------------------------------------------------------------
    def start(self) -> None:
        """Lock the state dir, resume the conversation, start ticking and serving."""
        self._lock.acquire()
        try:
            # Bind first: a busy port fails before the store or the tree is touched.
            try:
                self.server = ApiServer(self.config.listen, self, self.auth, self.config.limits)
            except OSError as exc:
                raise DaemonError(f"cannot listen on {self.config.listen}: {exc.strerror or exc}") from None
            self.store = TurnStore(self.config.state_dir)
            self.conversation = Conversation(self.store, self.services.inbox, self.hub,
                                             self.config.limits.max_pending_turns)
            self.services.outbox.subscribe(self.conversation.on_event)
            self.conversation.start_recorder()
            self.conversation.resume(self.app, self.config.resume_turns, self.config.requeue_max_age_s)
        except BaseException:
            if self.conversation is not None:
                self.conversation.stop_recorder()
            if self.server is not None:
                self.server.server_close()
            self._close_store_and_lock()
            raise
        self._started_at = time.time()
        self.tick_loop.start()
        self._serve_thread = threading.Thread(target=self.server.serve_forever, kwargs={"poll_interval": 0.05},
                                              name="http", daemon=True)
        self._serve_thread.start()
        self._write_info_file()
        log_event(log, logging.INFO, "started", f"daemon listening on {self.url}", url=self.url,
                  backend=self.backend_name, tree=str(self.config.tree_path), rate_hz=self.config.rate_hz,
                  state_dir=str(self.config.state_dir), auth=self.auth.enabled, pid=os.getpid())

    @property
    def url(self) -> str:
        bound = self.server.bound if self.server else self.config.listen
        host = f"[{bound.host}]" if ":" in bound.host else bound.host
        return f"http://{host}:{bound.port}"

    def _write_info_file(self) -> None:
        # Where a client or the benchmark finds a daemon started with port 0.
        info = {"pid": os.getpid(), "url": self.url, "started_at": self._started_at}
        path = Path(self.config.state_dir) / "daemon.json"
        tmp = path.with_suffix(".tmp")
        tmp.write_text(json.dumps(info))
        tmp.replace(path)

    # -- requests from signals and the API ------------------------------------------------
    def request_stop(self) -> None:
        self._stop_requested.set()

    def request_reload(self) -> ReloadRequest:
        log_event(log, logging.INFO, "reload_requested", "reloading the tree", tree=str(self.config.tree_path))
        return self.tick_loop.request_reload(self.config.tree_path)

    def stop_motion(self, source: str = "") -> dict:
        """Halt the arm now (``POST /v1/stop``); it holds where it is.

        The tree drops the turn it was in without a reply, so the daemon closes that turn as
        stopped by the person: it must not stay pending and be run again after a restart.
        """
        log_event(log, logging.WARNING, "stop", "stop requested: halting motion", source=source)
        # Which turn is being stopped, read before the halt: right after it the tree may take
        # the next utterance.
        turn_id = self.conversation.last_taken()
        errors = [self._stop_arm()]
        # The decision of the turn being stopped, for its record (the arm is already stopping).
        ok, snapshot = _bounded(self.app.snapshot, 0.5)
        action = snapshot.get("action") if ok and isinstance(snapshot, dict) else None
        errors.append(self._halt_tree(timeout_s=1.0))
        error = "; ".join(e for e in errors if e) or None
        # A reply the tree gave just before the halt may still be on its way to the store; once
        # it is there, close_stopped leaves that answered turn alone.
        self.conversation.flush()
        stopped_turn = None
        if error is None and turn_id is not None and self.conversation.close_stopped(turn_id, self.app, action):
            stopped_turn = turn_id
        self.hub.publish("stop", {"source": source, "ok": error is None, "error": error, "turn_id": stopped_turn})
        return {"stopped": error is None, "error": error, "turn_id": stopped_turn}

    def _halt(self, timeout_s: float) -> str | None:
        """Stop the arm, then the tree's work; None when both went, else what failed."""
        errors = [self._stop_arm(), self._halt_tree(timeout_s)]
        return "; ".join(e for e in errors if e) or None

    def _stop_arm(self) -> str | None:
        """Stop the arm through the backend, directly.

        ``Application.halt`` stops it too, but only after the tick in progress: a wedged tick
        must not keep the arm moving.
        """
        backend = getattr(self.services, "backend", None)
        if backend is None or not callable(getattr(backend, "stop", None)):
            return None
        try:
            backend.stop()
        except Exception as exc:
            message = f"stopping the arm failed: {type(exc).__name__}: {exc}"
            log_event(log, logging.CRITICAL, "halt_failed", message)
            return message
        return None

    def _halt_tree(self, timeout_s: float) -> str | None:
        """``Application.halt()`` (cancel the tree's work), waited for ``timeout_s`` at most."""
        ok, result = _bounded(self.app.halt, timeout_s)
        if ok:
            return None
        log_event(log, logging.ERROR, "halt_failed", f"halting the tree failed: {result}")
        return f"halting the tree failed: {result}"

    def status(self) -> dict:
        """``GET /v1/status``: the last tree snapshot plus the daemon's own figures."""
        snapshot = self.tick_loop.snapshot()
        cached_for, converted = self._status_cache
        if cached_for is not snapshot:  # converted once per snapshot (10 Hz), not once per request
            converted = jsonable(dict(snapshot))
            self._status_cache = (snapshot, converted)
        body = dict(converted)
        body["daemon"] = {
            "pid": os.getpid(),
            "url": self.url,
            "backend": self.backend_name,
            "tree_path": str(self.config.tree_path),
            "uptime_s": round(time.time() - self._started_at, 3) if self._started_at else 0.0,
            "rate_hz": self.config.rate_hz,
            "tick": self.tick_loop.stats.to_json(),
            "pending_turns": self.conversation.pending_count if self.conversation else 0,
            "inbox": len(self.services.inbox),
            "event_streams": self.hub.subscriber_count,
            "api_handling": handling_figures(self.server.handling_s) if self.server else {"requests": 0},
            "stopping": self._stop_requested.is_set(),
        }
        return body

    def health(self) -> tuple[bool, dict]:
        """``GET /healthz``: ticking recently, no tick errors, backend healthy."""
        age = self.tick_loop.tick_age_s()
        stale_after = max(1.0, 10 * self.tick_loop.period_s)
        ticking = self.tick_loop.alive and age < stale_after
        backend_ok, backend = self._backend_health()
        ok = ticking and backend_ok and self.tick_loop.stats.consecutive_errors == 0
        return ok, {
            "ok": ok,
            "ticking": ticking,
            "tick_age_s": round(age, 3) if age != float("inf") else None,
            "tick_errors": self.tick_loop.stats.consecutive_errors,
            "backend": backend,
            "stopping": self._stop_requested.is_set(),
        }

    def _backend_health(self) -> tuple[bool, Any]:
        backend = getattr(self.services, "backend", None)
        if backend is None or not hasattr(backend, "health"):
            return True, None
        with self._health_lock:
            stamp, ok, body = self._health_cache
            if time.monotonic() - stamp < BACKEND_HEALTH_TTL_S:
                return ok, body
            try:
                body = jsonable(backend.health())
                ok = bool(body.get("ok", True)) if isinstance(body, dict) else bool(body)
            except Exception as exc:
                ok, body = False, {"ok": False, "error": f"{type(exc).__name__}: {exc}"}
            self._health_cache = (time.monotonic(), ok, body)
            return ok, body

    # -- run and stop ---------------------------------------------------------------------
    def serve_until_signalled(self) -> int:
        """Block until SIGTERM/SIGINT (or :meth:`request_stop`), then shut down; the exit status."""
        previous = {
            signal.SIGTERM: signal.signal(signal.SIGTERM, lambda *_: self.request_stop()),
            signal.SIGINT: signal.signal(signal.SIGINT, lambda *_: self.request_stop()),
            signal.SIGHUP: signal.signal(signal.SIGHUP, lambda *_: self.request_reload()),
        }
        status = 0
        try:
            while not self._stop_requested.wait(0.25):
                if not self.tick_loop.alive:
                    log_event(log, logging.CRITICAL, "tick_loop_died", "the tick loop ended; stopping")
                    status = 1
                    break
        finally:
            self.shutdown()
            for signum, handler in previous.items():
                signal.signal(signum, handler)
        return status

    def shutdown(self) -> None:
        """Stop safely: no new turns, arm halted and holding, ticks stopped, API closed, store closed."""
        if self._stopped:
            return
        self._stopped = True
        started = time.monotonic()
        self._stop_requested.set()
        log_event(log, logging.INFO, "stopping", "stopping: halting the arm")
        if self.conversation:
            self.conversation.stop_accepting()
        self.hub.publish("daemon", {"state": "stopping"})
        grace = self.config.shutdown_grace_s
        self._halt(timeout_s=grace / 3)
        if not self.tick_loop.stop(timeout_s=grace / 3):
            log_event(log, logging.WARNING, "tick_stuck", "a tick did not end in time; leaving it")
        if self.conversation and not self.conversation.stop_recorder(timeout_s=grace / 3):
            log_event(log, logging.WARNING, "recorder_stuck", "the store did not take the last events in time")
        self.hub.close()
        if self.server is not None:
            self.server.shutdown()
            self.server.server_close()
        for fn in self._on_close:
            try:
                fn()
            except Exception:
                log.error("close hook failed", exc_info=True, extra={"fields": {"event": "close_failed"}})
        self._close_store_and_lock()
        (Path(self.config.state_dir) / "daemon.json").unlink(missing_ok=True)
        log_event(log, logging.INFO, "stopped", "daemon stopped",
                  shutdown_ms=round((time.monotonic() - started) * 1e3, 1))

    def _close_store_and_lock(self) -> None:
        if self.store is not None:
            self.store.close()
        self._lock.release()
