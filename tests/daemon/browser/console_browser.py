"""Helpers of the console's browser tests: headless Chromium through Playwright, and the sim daemon.

Chromium is Debian's (``/usr/bin/chromium``, or ``$MANIGPT_CHROMIUM``), driven by Playwright's
Python package with ``executable_path``: nothing is downloaded. ``scripts/install-browser-test-deps.sh``
installs both. :func:`missing` says what is not there, for the tests' skip reason.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

HERE = Path(__file__).resolve().parent
#: Flags for a machine without a network: no background fetches, no sync, no first-run dialogs.
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--disable-dev-shm-usage"]


def chromium_path() -> str | None:
    """The Chromium binary to drive, or None when there is none."""
    configured = os.environ.get("MANIGPT_CHROMIUM")
    if configured:
        return configured if Path(configured).is_file() else None
    for candidate in ("/usr/bin/chromium", "/usr/bin/chromium-browser"):
        if Path(candidate).is_file():
            return candidate
    return shutil.which("chromium")


def missing() -> str | None:
    """Why the browser tests cannot run here (None when they can)."""
    if chromium_path() is None:
        return "Chromium is not installed (run scripts/install-browser-test-deps.sh, or set MANIGPT_CHROMIUM)"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "Playwright's Python package is not installed (run scripts/install-browser-test-deps.sh)"
    return None


def launch(playwright, user_data_dir: Path, viewport=(1500, 900)):
    """A Chromium context with a fresh profile in ``user_data_dir``; close it when done."""
    return playwright.chromium.launch_persistent_context(
        str(user_data_dir), executable_path=chromium_path(), headless=True, args=CHROMIUM_FLAGS,
        viewport={"width": viewport[0], "height": viewport[1]}, timeout=60_000)


def get_json(url: str, path: str, token: str | None = None) -> dict:
    request = urllib.request.Request(url + path, headers={"Authorization": f"Bearer {token}"} if token else {})
    with urllib.request.urlopen(request, timeout=10) as response:
        return json.loads(response.read())


def wait_until(predicate, timeout_s: float, poll_s: float = 0.1, what: str = "the condition"):
    deadline = time.monotonic() + timeout_s
    while True:
        value = predicate()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"{what} did not hold within {timeout_s} s")
        time.sleep(poll_s)


class SimDaemon:
    """``console_daemon_main.py`` in a child process: the pybullet arm and the real trees, the model doubled."""

    def __init__(self, state_dir: Path, *args: str):
        self.state_dir = Path(state_dir)
        self.log_path = self.state_dir.parent / f"{self.state_dir.name}.log"
        self.state_dir.mkdir(parents=True, exist_ok=True)
        info = self.state_dir / "daemon.json"
        info.unlink(missing_ok=True)
        self._log = open(self.log_path, "wb")  # noqa: SIM115 - closed in stop()
        self.proc = subprocess.Popen([sys.executable, str(HERE / "console_daemon_main.py"), str(self.state_dir), *args],
                                     stdout=self._log, stderr=subprocess.STDOUT,
                                     env=dict(os.environ, PYTHONUNBUFFERED="1"))
        try:
            wait_until(lambda: info.exists() or self.proc.poll() is not None, 60, what="the daemon's start")
            if self.proc.poll() is not None:
                raise AssertionError(f"the daemon exited: {self.log_tail()}")
            self.url = json.loads(info.read_text())["url"]
        except BaseException:
            self.stop()
            raise

    def wait_for_first_look(self, timeout_s: float = 60) -> list[dict]:
        """The detections of the tree's first look at the table."""
        return wait_until(lambda: get_json(self.url, "/v1/detections")["frame"] and
                          get_json(self.url, "/v1/detections")["detections"], timeout_s, 0.2, "the first look")

    def log_tail(self, chars: int = 3000) -> str:
        self._log.flush()
        return self.log_path.read_text(errors="replace")[-chars:]

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(5)
        self._log.close()
