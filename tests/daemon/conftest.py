"""Fixtures of the daemon tests: a daemon around the FakeApplication double, on a free loopback port."""

from __future__ import annotations

import json
import logging
import os
import subprocess
import sys
import time
from pathlib import Path

import py_trees
import pytest
from doubles import FakeApplication

from manigpt_bt.daemon.client import ApiClient
from manigpt_bt.daemon.config import ApiLimits, DaemonConfig, ListenAddress
from manigpt_bt.daemon.conversation import DaemonInbox
from manigpt_bt.daemon.server import Daemon
from manigpt_bt.runtime.services import Services

HERE = Path(__file__).resolve().parent


@pytest.fixture(autouse=True)
def isolated_process_state():
    """py_trees' blackboard and the root logger are process-wide: give each test fresh ones."""
    py_trees.blackboard.Blackboard.clear()
    handlers, level = list(logging.getLogger().handlers), logging.getLogger().level
    yield
    root = logging.getLogger()
    root.handlers[:] = handlers
    root.setLevel(level)
    py_trees.blackboard.Blackboard.clear()


@pytest.fixture
def make_daemon(tmp_path):
    """``make_daemon(turn_s=0, **config)`` -> started (daemon, app, client); all shut down after the test."""
    started = []

    def make(turn_s: float = 0.0, state_dir: Path | None = None, limits: ApiLimits | None = None, **overrides):
        services = Services(executor=None, inbox=DaemonInbox())
        app = FakeApplication(services, tmp_path / "tree.yaml", turn_s=turn_s)
        settings = dict(listen=ListenAddress("127.0.0.1", 0), tree_path=tmp_path / "tree.yaml", rate_hz=100.0)
        config = DaemonConfig(state_dir=state_dir or tmp_path / "state",
                              limits=limits or ApiLimits(utterances_per_s=1000.0, utterance_burst=1000),
                              **(settings | overrides))
        daemon = Daemon(config, app, services, backend_name="fake")
        daemon.start()
        started.append(daemon)
        return daemon, app, ApiClient(daemon.url, timeout_s=5.0)

    yield make
    for daemon in started:
        daemon.shutdown()


@pytest.fixture(scope="module")
def make_daemon_once(tmp_path_factory):
    """One daemon for every example of a property test (module scope: examples must be cheap)."""
    services = Services(executor=None, inbox=DaemonInbox())
    state = tmp_path_factory.mktemp("fuzz")
    app = FakeApplication(services, state / "tree.yaml")
    config = DaemonConfig(listen=ListenAddress("127.0.0.1", 0), state_dir=state / "state", rate_hz=100.0,
                          tree_path=state / "tree.yaml",
                          limits=ApiLimits(utterances_per_s=10000.0, utterance_burst=10000))
    daemon = Daemon(config, app, services, backend_name="fake")
    daemon.start()
    yield daemon, ApiClient(daemon.url, timeout_s=5.0)
    daemon.shutdown()


class DaemonProcess:
    """The fake-application daemon in a child process, so that it can be signalled and killed."""

    def __init__(self, state_dir: Path, *extra: str):
        self.state_dir = state_dir
        info = state_dir / "daemon.json"
        info.unlink(missing_ok=True)
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        self.proc = subprocess.Popen([sys.executable, str(HERE / "fake_daemon_main.py"), str(state_dir), *extra],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
        deadline = time.monotonic() + 20
        while not info.exists():
            if self.proc.poll() is not None or time.monotonic() > deadline:
                out, err = self.proc.communicate(timeout=5) if self.proc.poll() is not None else (b"", b"")
                self.kill()
                raise AssertionError(f"the daemon did not start: {err.decode()[-2000:]}")
            time.sleep(0.02)
        self.url = json.loads(info.read_text())["url"]
        self.client = ApiClient(self.url, timeout_s=5.0)

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(5)


@pytest.fixture
def daemon_process(tmp_path):
    """``daemon_process(state_dir=None, *args)`` -> a started DaemonProcess, killed after the test."""
    procs = []

    def start(state_dir: Path | None = None, *extra: str) -> DaemonProcess:
        proc = DaemonProcess(state_dir or tmp_path / "state", *extra)
        procs.append(proc)
        return proc

    yield start
    for proc in procs:
        proc.kill()
