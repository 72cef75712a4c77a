"""Structured logs: one JSON object per line on stderr, which journald stores as it is.

Fields beyond the message go in ``extra={"fields": {...}}`` so that they stay machine-readable
(``journalctl -u manigpt-bt -o cat | jq 'select(.event == "turn_done")'``).
"""

from __future__ import annotations

import json
import logging
import sys
import time


class JsonLineFormatter(logging.Formatter):
    """``{"ts", "level", "logger", "msg", **fields}``; exceptions as a ``exc`` string."""

    def format(self, record: logging.LogRecord) -> str:
        out = {
            "ts": round(record.created, 3),
            "time": time.strftime("%Y-%m-%dT%H:%M:%S", time.gmtime(record.created)) + "Z",
            "level": record.levelname.lower(),
            "logger": record.name,
            "msg": record.getMessage(),
        }
        fields = getattr(record, "fields", None)
        if isinstance(fields, dict):
            for key, value in fields.items():
                out.setdefault(key, value)
        if record.exc_info:
            out["exc"] = self.formatException(record.exc_info)
        return json.dumps(out, default=str)


def configure_json_logging(level: str = "info", stream=None) -> None:
    """Send every logger of the process to ``stream`` (stderr) as JSON lines."""
    handler = logging.StreamHandler(stream or sys.stderr)
    handler.setFormatter(JsonLineFormatter())
    root = logging.getLogger()
    for old in list(root.handlers):
        root.removeHandler(old)
    root.addHandler(handler)
    root.setLevel(level.upper())


def log_event(logger: logging.Logger, level: int, event: str, msg: str, **fields) -> None:
    """Log ``msg`` with an ``event`` name and fields kept as JSON keys."""
    logger.log(level, msg, extra={"fields": {"event": event, **fields}})
