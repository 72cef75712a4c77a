"""``manigpt-bt bench api``: how fast the daemon answers while the robot is busy.

Two figures, each over ``requests`` requests on one kept-alive connection, measured while a
turn runs (the tree is deciding or the arm is moving): the latency of ``GET /v1/status`` and
of accepting an utterance (``POST /v1/utterances`` up to its 202, which includes the durable
SQLite write). The floor the project holds itself to is p95 <= 20 ms for both.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass
from pathlib import Path

from manigpt_bt.daemon.api import percentile_ms
from manigpt_bt.daemon.client import ApiClient
from manigpt_bt.errors import DaemonError

#: The latency floor (ms) of both figures at the 95th percentile.
P95_FLOOR_MS = 20.0


@dataclass
class LatencyFigures:
    """Latencies of one kind of request, in milliseconds."""

    requests: int
    p50_ms: float
    p95_ms: float
    p99_ms: float
    max_ms: float

    @classmethod
    def of(cls, samples_s: list[float]) -> LatencyFigures:
        ordered = sorted(samples_s)
        return cls(len(ordered), *(percentile_ms(ordered, p) for p in (50, 95, 99, 100)))


def _timed(fn, n: int) -> list[float]:
    samples = []
    for _ in range(n):
        started = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - started)
    return samples


def _turn_in_flight(client: ApiClient) -> bool:
    """True when the tree has taken a turn it has not answered yet (pending beyond what waits)."""
    figures = client.status()["daemon"]
    return figures["pending_turns"] > figures["inbox"]


def _labels(client: ApiClient) -> list[str]:
    """What the robot saw last; sharp things last, so that the busy turn is a plain grasp."""
    labels = [o.get("label", o) if isinstance(o, dict) else o for o in client.status().get("objects") or []]
    return sorted(labels, key=lambda label: "knife" in label or "scissors" in label)


def measure(client: ApiClient, requests: int = 200, settle_timeout_s: float = 60.0) -> dict:
    """Start a turn (unless one runs already), then time status reads and utterance posts while it runs."""
    ask = None
    if not _turn_in_flight(client):
        objects = _labels(client)
        if not objects:
            # The tree looks at the table at the start of a turn: one question fills the scene.
            client.wait_for_turn(client.say("what can you see on the table?"), timeout_s=settle_timeout_s)
            objects = _labels(client)
        # Asking for an object on the table makes the longest turn: decide, plan, move the arm.
        ask = f"could you hand me the {objects[0]}?" if objects else "could you hand me something to drink?"
        client.say(ask)
        deadline = time.monotonic() + settle_timeout_s
        while not _turn_in_flight(client):
            if time.monotonic() > deadline:
                raise DaemonError(f"no turn was in flight within {settle_timeout_s} s of asking {ask!r}")
            time.sleep(0.01)
    for _ in range(10):  # warm the connection and the server's code paths
        client.status()
    status_samples = _timed(client.status, requests)
    counter = iter(range(requests))
    post_samples = _timed(lambda: client.say(f"and what is the weather like, question {next(counter)}?"), requests)
    # The posted utterances queue behind the busy turn; it must still be the one in flight.
    figures = client.status()["daemon"]
    return {
        # What the daemon itself spent per request (its last 1000), beside what the client saw.
        "server_handling": figures.get("api_handling"),
        "status": asdict(LatencyFigures.of(status_samples)),
        "utterance": asdict(LatencyFigures.of(post_samples)),
        "turn_running_throughout": figures["pending_turns"] > figures["inbox"],
        "busy_turn_utterance": ask,
        "floor_p95_ms": P95_FLOOR_MS,
    }


class DaemonUnderTest:
    """``manigpt-bt daemon`` as a child process on a free loopback port and a temporary state dir."""

    def __init__(self, daemon_args: list[str], start_timeout_s: float = 180.0):
        self._tmp = tempfile.TemporaryDirectory(prefix="manigpt-bench-")
        state = Path(self._tmp.name)
        cmd = [sys.executable, "-m", "manigpt_bt.cli", "daemon", "--listen", "127.0.0.1:0", "--state-dir",
               str(state), "--utterance-rate", "10000", "--utterance-burst", "10000", "--log-level", "warning",
               *daemon_args]
        self._log = open(state / "daemon.log", "wb")  # noqa: SIM115 - closed in close()
        self.proc = subprocess.Popen(cmd, stdout=self._log, stderr=subprocess.STDOUT)
        info = state / "daemon.json"
        deadline = time.monotonic() + start_timeout_s
        while not info.exists():
            if self.proc.poll() is not None or time.monotonic() > deadline:
                self._log.flush()
                tail = (state / "daemon.log").read_text(errors="replace")[-1500:]
                self.close()
                raise DaemonError(f"the daemon under test did not start:\n{tail.strip()}")
            time.sleep(0.05)
        self.url = json.loads(info.read_text())["url"]

    def close(self) -> float | None:
        """SIGTERM the daemon; the seconds it took to exit (None when it had to be killed)."""
        took = None
        if self.proc.poll() is None:
            started = time.monotonic()
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(10)
                took = time.monotonic() - started
            except subprocess.TimeoutExpired:
                os.kill(self.proc.pid, signal.SIGKILL)
                self.proc.wait(5)
        self._log.close()
        self._tmp.cleanup()
        return took
