"""Polling helper shared by the daemon tests that run a real daemon process."""

from __future__ import annotations

import time


def wait_until(predicate, timeout_s: float = 10.0, poll_s: float = 0.02):
    """The first truthy value of ``predicate()``; AssertionError after ``timeout_s``."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(poll_s)
    raise AssertionError(f"not true within {timeout_s} s")
