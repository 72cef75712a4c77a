"""A registry entry's module for tests: ``DetectorDouble``, a detector that sees what it is told.

Registered by the tests with one line (``monkeypatch.setitem(factory.DETECTORS, "double", ...)``),
as a new detector module would be in ``manigpt_bt/runtime/factory.py``.
"""

from __future__ import annotations

from typing import Any

CHECKED: list[Any] = []  # the configs check_detector_config saw


class DetectorDouble:
    """Returns no detections; remembers the backend it was built with."""

    def __init__(self, backend: Any):
        self.backend = backend

    def detect(self, frame: Any) -> list:
        return []


def check_detector_config(config: Any) -> None:
    CHECKED.append(config)


def detector_from_config(config: Any, backend: Any) -> DetectorDouble:
    return DetectorDouble(backend)
