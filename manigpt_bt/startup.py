"""A quiet start: the libraries' progress bars and load reports silenced, our own short progress.

- :func:`quiet_libraries` switches off the "Loading weights" bars of transformers and
  huggingface_hub and transformers' warnings such as the "BertModel LOAD REPORT" table. The CLI
  calls it before any command (except ``train``) runs; a variable the user set
  (``TRANSFORMERS_VERBOSITY=info``, ``HF_HUB_DISABLE_PROGRESS_BARS=0``) wins.
- :func:`import_pybullet` imports pybullet without the "pybullet build time: …" line its
  C extension writes to stderr at import.
- :func:`slow_step` shows one short line on stderr for work that takes longer than
  :data:`SHOW_AFTER_S` (loading the model, building the scene): nothing for quick work, and never
  anything on stdout, which stays the dialogue.
"""

from __future__ import annotations

import contextlib
import importlib
import os
import sys
import threading
import time
from collections.abc import Callable, Iterator
from typing import Any, TextIO

#: Work shorter than this says nothing (seconds).
SHOW_AFTER_S = 2.0

#: Set before the libraries are imported (they read them then); a value already set is kept.
QUIET_ENV = {
    "HF_HUB_DISABLE_PROGRESS_BARS": "1",
    "TRANSFORMERS_VERBOSITY": "error",
    "TRANSFORMERS_NO_ADVISORY_WARNINGS": "1",
}


def quiet_libraries() -> None:
    """Silence the libraries' progress bars and load reports for the rest of the process."""
    for key, value in QUIET_ENV.items():
        os.environ.setdefault(key, value)
    # Imported already (by a caller, or a test): tell them directly, unless the user asked for more.
    if "huggingface_hub" in sys.modules and os.environ["HF_HUB_DISABLE_PROGRESS_BARS"] == "1":
        with contextlib.suppress(Exception):
            from huggingface_hub.utils import disable_progress_bars

            disable_progress_bars()
    if "transformers" in sys.modules:
        with contextlib.suppress(Exception):
            from transformers.utils import logging as hf_logging

            if os.environ["HF_HUB_DISABLE_PROGRESS_BARS"] == "1":
                hf_logging.disable_progress_bar()
            if os.environ["TRANSFORMERS_VERBOSITY"] == "error":
                hf_logging.set_verbosity_error()


@contextlib.contextmanager
def _stderr_fd_silenced() -> Iterator[None]:
    """Point file descriptor 2 at /dev/null for the block (what a C extension prints is lost)."""
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError, AttributeError):  # no real stderr (an embedded interpreter)
        yield
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 2)
        yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)


def import_pybullet() -> Any:
    """``import pybullet``, without the build-time line it prints to stderr on first import.

    An import error is raised as usual (it is an exception, not C output, so nothing is lost).
    """
    if "pybullet" in sys.modules:
        return sys.modules["pybullet"]
    with _stderr_fd_silenced():
        return importlib.import_module("pybullet")


Report = Callable[[str], None]


def _stderr_report(stream: TextIO) -> tuple[Report, Report, bool]:
    tty = bool(getattr(stream, "isatty", lambda: False)())

    def write(text: str, end: str) -> None:
        with contextlib.suppress(OSError, ValueError):
            stream.write(text + end)
            stream.flush()

    if tty:  # one line, rewritten in place
        return (lambda text: write("\r\x1b[2K" + text, ""),
                lambda text: write("\r\x1b[2K" + text, "\n"), True)
    return (lambda text: write(text, "\n"), lambda text: write(text, "\n"), False)


@contextlib.contextmanager
def slow_step(what: str, *, stream: TextIO | None = None, log: Report | None = None,
              after_s: float | None = None) -> Iterator[None]:
    """Say ``what`` is under way once it has taken ``after_s`` (default :data:`SHOW_AFTER_S`), and how long it
    took at the end.

    On a terminal the line counts the seconds in place (``loading the model … 4 s``) and ends
    as ``loading the model … done in 6.2 s``; elsewhere (a file, a pipe) it is one line when it
    becomes slow and one when it ends. ``log`` replaces both with a callable that takes each line
    (the daemon logs them as JSON). Work quicker than ``after_s`` prints nothing.
    """
    after_s = SHOW_AFTER_S if after_s is None else after_s
    if log is not None:
        update, final, live = log, log, False
    else:
        update, final, live = _stderr_report(stream if stream is not None else sys.stderr)
    start = time.monotonic()
    done = threading.Event()
    shown = threading.Event()
    lock = threading.Lock()

    def watch() -> None:
        if done.wait(after_s):
            return
        with lock:
            if done.is_set():
                return
            shown.set()
            update(f"{what} …" + (f" {int(time.monotonic() - start)} s" if live else ""))
        while live and not done.wait(1.0):
            with lock:
                if not done.is_set():
                    update(f"{what} … {int(time.monotonic() - start)} s")

    watcher = threading.Thread(target=watch, name=f"progress: {what}", daemon=True)
    watcher.start()
    ok = False
    try:
        yield
        ok = True
    finally:
        with lock:
            done.set()
            if shown.is_set():
                elapsed = time.monotonic() - start
                final(f"{what} … {'done' if ok else 'stopped'} in {elapsed:.1f} s")
        watcher.join(timeout=1.0)
