"""The daemon: the tree ticking in its thread, the HTTP API in its threads, the turn store, signals.

Lifecycle:

- start: lock the state directory (one daemon per directory), give the tree its history back,
  mark the turns a previous run left open ``interrupted`` (never re-run them), take the stop
  latch back if it was set, start ticking, start serving (HTTP and the stop socket).
- stop (``/v1/stop``, ``STATE_DIR/stop.sock``, SIGUSR1): latch, drop the queue, stop the arm,
  halt the tree; nothing moves until ``POST /v1/resume``.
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
import socket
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
from manigpt_bt.daemon.store import StorageError, TurnStore
from manigpt_bt.daemon.tick_loop import ReloadRequest, TickLoop
from manigpt_bt.errors import DaemonError, RobotError

log = logging.getLogger("manigpt_bt.daemon")

#: How long a backend health answer is reused: a health probe must not hammer the arm's controller.
BACKEND_HEALTH_TTL_S = 1.0
#: In the state directory: the stop socket (any connection stops the arm) and the latch's record.
STOP_SOCKET = "stop.sock"
LATCH_FILE = "stopped.json"
#: Backend calls that move the arm or the gripper; refused while the stop latch is set.
MOTION_CALLS = ("execute", "open_gripper", "close_gripper")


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


def gate_motions(backend: Any, latched: Any) -> bool:
    """Make the backend's motion calls refuse while ``latched()`` is true; False if it cannot be wrapped.

    The latch already keeps turns from the tree, and the halt cancels its work; this is the last
    line: a skill that somehow still runs cannot move the arm before someone resumes.
    """
    wrapped = False
    for name in MOTION_CALLS:
        call = getattr(backend, name, None)
        if not callable(call):
            continue
        call = getattr(call, "_latch_original", call)  # a second daemon in one process: wrap once

        def guarded(*args: Any, _call: Any = call, _name: str = name, **kwargs: Any) -> Any:
            if latched():
                raise RobotError(f"the robot is stopped: {_name} refused until someone resumes it",
                                 reason="the robot was stopped")
            return _call(*args, **kwargs)

        guarded._latch_original = call  # type: ignore[attr-defined]
        try:
            setattr(backend, name, guarded)
        except (AttributeError, TypeError):
            continue
        wrapped = True
    return wrapped


class StopSocket:
    """``STATE_DIR/stop.sock``: a Unix-domain socket on which any connection stops the arm.

    The stop path that needs no HTTP, no token and no free HTTP connection: ``manigpt-bt stop
    --state-dir DIR`` connects, the daemon stops (and latches) first and then writes one JSON
    line with the result. The socket is mode 0600: only the daemon's user (and root) may use it.
    """

    def __init__(self, path: Path, stop: Any):
        self.path = path
        self._stop = stop
        self._sock: socket.socket | None = None
        self._thread: threading.Thread | None = None
        self._closing = False

    def start(self) -> bool:
        try:
            self.path.unlink(missing_ok=True)  # left by a killed daemon; the state lock is ours
            sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            old = os.umask(0o177)
            try:
                sock.bind(str(self.path))
            finally:
                os.umask(old)
            sock.listen(16)
        except OSError as exc:  # e.g. a path over 107 bytes: SIGUSR1 still stops
            log_event(log, logging.WARNING, "stop_socket_failed", f"no stop socket at {self.path}: {exc}")
            return False
        self._sock = sock
        self._thread = threading.Thread(target=self._serve, name="stop-socket", daemon=True)
        self._thread.start()
        return True

    def _serve(self) -> None:
        while not self._closing:
            try:
                conn, _ = self._sock.accept()
            except OSError:
                return
            try:
                result = self._stop("unix socket")
                conn.settimeout(1.0)
                conn.sendall((json.dumps(result) + "\n").encode())
            except Exception:  # the stop itself has run (or logged why not); the answer is best effort
                log.warning("stop socket answer failed", exc_info=True)
            finally:
                conn.close()

    def close(self) -> None:
        self._closing = True
        if self._sock is not None:
            try:
                self._sock.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass
            self._sock.close()
        self.path.unlink(missing_ok=True)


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
        self._latch_info: dict | None = None  # who stopped the robot and when, while latched
        self.stop_socket = StopSocket(Path(config.state_dir) / STOP_SOCKET, self.stop_motion)
        backend = getattr(services, "backend", None)
        self.motions_gated = gate_motions(backend, lambda: self.latched) if backend is not None else False

    # -- start ----------------------------------------------------------------------------
    def start(self) -> None:
        """Lock the state dir, resume the conversation, start ticking and serving."""
        self._lock.acquire()
        try:
            # Bind first: a busy port fails before the store or the tree is touched.
            try:
                self.server = ApiServer(self.config.listen, self, self.auth, self.config.limits,
                                        self.config.allowed_hosts, self.config.allowed_origins)
            except OSError as exc:
                raise DaemonError(f"cannot listen on {self.config.listen}: {exc.strerror or exc}") from None
            self.store = TurnStore(self.config.state_dir)
            self.conversation = Conversation(self.store, self.services.inbox, self.hub,
                                             self.config.limits.max_pending_turns)
            self.services.outbox.subscribe(self.conversation.on_event)
            self.conversation.start_recorder()
            self._restore_latch()
            self.conversation.resume(self.app, self.config.resume_turns)
        except BaseException:
            if self.conversation is not None:
                self.conversation.stop_recorder()
            if self.server is not None:
                self.server.server_close()
            self._close_store_and_lock()
            raise
        self._started_at = time.time()
        self.tick_loop.start()
        self.stop_socket.start()
        try:
            self.server.start()
        except OSError as exc:
            self.shutdown()
            raise DaemonError(f"cannot serve on {self.config.listen}: {exc}") from None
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
        info = {"pid": os.getpid(), "url": self.url, "started_at": self._started_at,
                "stop_socket": str(self.stop_socket.path)}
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

    @property
    def latched(self) -> bool:
        """True from a stop until an explicit resume: no turn is taken and no motion starts."""
        return self._latch_info is not None

    def stop_motion(self, source: str = "") -> dict:
        """Stop the arm now and latch (any ``/v1/stop``, the stop socket, SIGUSR1); it holds where it is.

        First the latch: the queue is held and emptied, so no turn queued before the stop can
        start after it. Then the arm (through the backend, directly), then the tree's work. The
        turn in flight is closed as stopped by the person, the dropped ones as cancelled; none
        is ever run again. Nothing moves until :meth:`resume_motion`.
        """
        dropped = self.conversation.latch() if self.conversation else []
        first = self._latch_info is None
        if first:
            self._latch_info = {"since": time.time(), "source": source}
        log_event(log, logging.WARNING, "stop", "stop requested: halting motion and latching", source=source,
                  dropped=dropped)
        # Which turn is being stopped, read before the halt: right after it the tree may take
        # the next utterance.
        turn_id = self.conversation.last_taken() if self.conversation else None
        errors = [self._stop_arm()]
        # The decision of the turn being stopped, for its record (the arm is already stopping).
        ok, snapshot = _bounded(self.app.snapshot, 0.5)
        action = snapshot.get("action") if ok and isinstance(snapshot, dict) else None
        errors.append(self._halt_tree(timeout_s=1.0))
        if first:
            self._write_latch()
        error = "; ".join(e for e in errors if e) or None
        stopped_turn, cancelled = None, []
        if self.conversation is not None:
            # A reply the tree gave just before the halt may still be on its way to the store; once
            # it is there, close_stopped leaves that answered turn alone.
            self.conversation.flush()
            try:
                if error is None and turn_id is not None and self.conversation.close_stopped(turn_id, self.app, action):
                    stopped_turn = turn_id
            except StorageError as exc:  # the arm is stopped either way; the record waits for the disk
                log_event(log, logging.ERROR, "stop_record_failed", "could not record the stopped turn",
                          turn_id=turn_id, error=str(exc))
            cancelled = self.conversation.cancel_dropped(dropped)
        result = {"stopped": error is None, "latched": True, "error": error, "turn_id": stopped_turn,
                  "cancelled": cancelled, "resume": "POST /v1/resume (or manigpt-bt resume) to move again"}
        self.hub.publish("stop", {"source": source, "ok": error is None, "error": error, "turn_id": stopped_turn,
                                  "cancelled": cancelled, "latched": True})
        return result

    def resume_motion(self, source: str = "") -> dict:
        """Release the stop latch (``POST /v1/resume``): turns are taken again, motions allowed."""
        was = self._latch_info
        self._latch_info = None
        (Path(self.config.state_dir) / LATCH_FILE).unlink(missing_ok=True)
        if self.conversation is not None:
            self.conversation.unlatch()
        log_event(log, logging.WARNING, "resume", "resumed by request", source=source, was_stopped=was is not None)
        self.hub.publish("resume", {"source": source, "was_stopped": was is not None})
        return {"resumed": True, "was_stopped": was is not None, "stopped_since": was and was["since"]}

    def _write_latch(self) -> None:
        """Keep the latch across a restart: a stopped robot does not start moving because it rebooted."""
        path = Path(self.config.state_dir) / LATCH_FILE
        try:
            tmp = path.with_suffix(".tmp")
            with open(tmp, "w") as f:
                json.dump(self._latch_info or {}, f)
                f.flush()
                os.fsync(f.fileno())
            tmp.replace(path)
        except OSError as exc:  # the latch holds in memory; only a restart would forget it
            log_event(log, logging.ERROR, "latch_write_failed", f"could not record the stop in {path}: {exc}")

    def _restore_latch(self) -> None:
        path = Path(self.config.state_dir) / LATCH_FILE
        if not path.exists():
            return
        try:
            info = json.loads(path.read_text() or "{}")
        except (OSError, ValueError):
            info = {}
        self._latch_info = {"since": info.get("since") if isinstance(info, dict) else None,
                            "source": f"before the restart: {info.get('source') if isinstance(info, dict) else '?'}"}
        self.conversation.latch()
        log_event(log, logging.WARNING, "latched", "the robot was stopped before this start; it stays stopped "
                                                   "until POST /v1/resume", **self._latch_info)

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
            "stopped": self._latch_info,  # null, or since when and by whom the robot is stopped
            "store_epoch": self.store.epoch if self.store else None,
            "storage_error": self.conversation.storage_error if self.conversation else None,
        }
        return body

    def health(self) -> tuple[bool, dict]:
        """``GET /healthz``: ticking recently, no tick errors, backend healthy."""
        age = self.tick_loop.tick_age_s()
        stale_after = max(1.0, 10 * self.tick_loop.period_s)
        ticking = self.tick_loop.alive and age < stale_after
        backend_ok, backend = self._backend_health()
        storage_error = self.conversation.storage_error if self.conversation else None
        ok = ticking and backend_ok and self.tick_loop.stats.consecutive_errors == 0 and storage_error is None
        return ok, {
            "ok": ok,
            "ticking": ticking,
            "tick_age_s": round(age, 3) if age != float("inf") else None,
            "tick_errors": self.tick_loop.stats.consecutive_errors,
            "backend": backend,
            "storage": {"ok": storage_error is None, "error": storage_error},
            "stopped": self.latched,  # a stopped robot is healthy: it holds, waiting for a resume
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
            # The stop without HTTP or a socket (manigpt-bt stop falls back to it): on a thread, so
            # that the handler returns at once and the main loop keeps watching the tick thread.
            signal.SIGUSR1: signal.signal(signal.SIGUSR1, lambda *_: threading.Thread(
                target=self.stop_motion, args=("signal SIGUSR1",), name="stop-signal", daemon=True).start()),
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
        if self.server is not None:
            self.server.request_exit()  # the arm is halted: the HTTP side closes while the rest winds down
        if not self.tick_loop.stop(timeout_s=grace / 3):
            log_event(log, logging.WARNING, "tick_stuck", "a tick did not end in time; leaving it")
        if self.conversation and not self.conversation.stop_recorder(timeout_s=grace / 3):
            log_event(log, logging.WARNING, "recorder_stuck", "the store did not take the last events in time")
        if self.conversation is not None:
            # What was running or waiting will not run after a restart either: say so now.
            try:
                self.conversation.interrupt_pending()
            except StorageError as exc:  # the next start marks them
                log_event(log, logging.WARNING, "interrupt_failed", f"open turns not closed: {exc}")
        self.stop_socket.close()
        self.hub.close()
        if self.server is not None:
            self.server.shutdown(timeout_s=grace / 3)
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
