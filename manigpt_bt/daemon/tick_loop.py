"""The thread that ticks the tree at a fixed rate.

Everything that touches the tree runs here: ticks, reloads and snapshots. HTTP threads read
the last snapshot (a plain dict, replaced whole), so a status request never walks the tree
while it ticks and never waits for a tick.
"""

from __future__ import annotations

import logging
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from manigpt_bt.daemon.logs import log_event
from manigpt_bt.errors import ManiGptError

log = logging.getLogger("manigpt_bt.daemon.tick")


@dataclass
class TickStats:
    """How the loop keeps up. Durations in seconds."""

    ticks: int = 0
    overruns: int = 0  # ticks that took longer than one period
    errors: int = 0
    consecutive_errors: int = 0
    last_tick_at: float = 0.0  # monotonic clock
    last_tick_s: float = 0.0
    max_tick_s: float = 0.0
    last_error: str = ""

    def to_json(self) -> dict:
        return {
            "ticks": self.ticks, "overruns": self.overruns, "errors": self.errors,
            "last_tick_ms": round(self.last_tick_s * 1e3, 3), "max_tick_ms": round(self.max_tick_s * 1e3, 3),
            "last_error": self.last_error,
        }


@dataclass
class ReloadRequest:
    """A tree reload asked for from another thread (SIGHUP); ``done`` is set once it was tried."""

    tree_path: Path
    done: threading.Event = field(default_factory=threading.Event)
    error: str | None = None  # why the new tree was rejected; None when it runs now


class TickLoop:
    """Ticks ``app`` at ``rate_hz`` in its own thread; reloads are run between ticks.

    ``snapshot_interval_s`` bounds how stale ``GET /v1/status`` can be, and what walking the
    tree for it costs the tick thread.
    """

    def __init__(self, app: Any, rate_hz: float, snapshot_interval_s: float = 0.1):
        self.app = app
        self.period_s = 1.0 / rate_hz
        self.snapshot_interval_s = snapshot_interval_s
        self.stats = TickStats()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._reload_lock = threading.Lock()
        self._reload_requests: list[ReloadRequest] = []
        self._snapshot: dict = {}
        self._snapshot_at = 0.0

    def start(self) -> None:
        self._refresh_snapshot()
        self._thread = threading.Thread(target=self._run, name="tick", daemon=True)
        self._thread.start()

    def stop(self, timeout_s: float = 1.0) -> bool:
        """Ask the loop to end after the current tick; True when it ended within ``timeout_s``."""
        self._stop.set()
        if self._thread is None:
            return True
        self._thread.join(timeout_s)
        return not self._thread.is_alive()

    @property
    def alive(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    def snapshot(self) -> dict:
        return self._snapshot

    def request_reload(self, tree_path: Path) -> ReloadRequest:
        """Queue a reload for the tick thread, which tries it before its next tick."""
        request = ReloadRequest(Path(tree_path))
        with self._reload_lock:
            self._reload_requests.append(request)
        return request

    def tick_age_s(self) -> float:
        """Seconds since the last tick ended (inf before the first)."""
        if not self.stats.last_tick_at:
            return float("inf")
        return time.monotonic() - self.stats.last_tick_at

    # -- the thread -----------------------------------------------------------------------
    def _run(self) -> None:
        next_at = time.monotonic()
        while not self._stop.is_set():
            self._do_reloads()
            started = time.monotonic()
            try:
                self.app.tick()
                self.stats.consecutive_errors = 0
            except Exception as exc:  # a bug in one behaviour must not stop the robot's loop
                self.stats.errors += 1
                self.stats.consecutive_errors += 1
                self.stats.last_error = f"{type(exc).__name__}: {exc}"
                # Log the first of a run of errors in full, then only every hundredth: a tick that
                # fails at 30 Hz would otherwise fill the journal.
                if self.stats.consecutive_errors == 1 or self.stats.consecutive_errors % 100 == 0:
                    log.error("tick failed", exc_info=True,
                              extra={"fields": {"event": "tick_error",
                                                "consecutive": self.stats.consecutive_errors}})
            ended = time.monotonic()
            elapsed = ended - started
            self.stats.ticks += 1
            self.stats.last_tick_at = ended
            self.stats.last_tick_s = elapsed
            self.stats.max_tick_s = max(self.stats.max_tick_s, elapsed)
            if ended - self._snapshot_at >= self.snapshot_interval_s:
                self._refresh_snapshot()
            next_at += self.period_s
            if elapsed > self.period_s:
                self.stats.overruns += 1
            if next_at < ended:
                next_at = ended  # fell behind: do not try to catch up with a burst of ticks
            self._stop.wait(max(0.0, next_at - time.monotonic()))
        self._refresh_snapshot()

    def _refresh_snapshot(self) -> None:
        try:
            snap = self.app.snapshot()
        except Exception as exc:
            snap = {"error": f"snapshot failed: {type(exc).__name__}: {exc}"}
        self._snapshot = snap
        self._snapshot_at = time.monotonic()

    def _do_reloads(self) -> None:
        with self._reload_lock:
            requests, self._reload_requests = self._reload_requests, []
        for request in requests:
            try:
                self.app.reload(request.tree_path)
            except ManiGptError as exc:
                request.error = str(exc)
                log_event(log, logging.ERROR, "reload_rejected", "tree reload rejected; the running tree stays",
                          tree=str(request.tree_path), error=request.error)
            except Exception as exc:  # a reload must never take the loop down
                request.error = f"{type(exc).__name__}: {exc}"
                log.error("tree reload crashed; the running tree stays", exc_info=True,
                          extra={"fields": {"event": "reload_rejected", "tree": str(request.tree_path)}})
            else:
                log_event(log, logging.INFO, "reloaded", "tree reloaded", tree=str(request.tree_path))
            request.done.set()
