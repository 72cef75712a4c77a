"""A small client of the daemon's HTTP API (stdlib only), used by ``chat`` and ``bench api``."""

from __future__ import annotations

import http.client
import json
import time
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any
from urllib.parse import urlsplit

from manigpt_bt.errors import DaemonError

DEFAULT_URL = "http://127.0.0.1:8765"


class ApiRequestError(DaemonError):
    """The daemon answered with an error status; ``status`` is the HTTP code."""

    def __init__(self, status: int, message: str, retry_after_s: float | None = None):
        super().__init__(f"HTTP {status}: {message}")
        self.status = status
        self.retry_after_s = retry_after_s


@dataclass(frozen=True)
class ServerEvent:
    """One server-sent event as parsed from the stream."""

    id: int | None
    type: str
    data: dict


class ApiClient:
    """Talks to one daemon over one kept-alive connection; reconnects once when it was dropped."""

    def __init__(self, url: str = DEFAULT_URL, token: str | None = None, timeout_s: float = 10.0):
        parts = urlsplit(url)
        if parts.scheme != "http" or not parts.hostname:
            raise DaemonError(f"--url {url!r}: expected http://HOST:PORT (the daemon speaks plain HTTP on "
                              "loopback; put TLS in front of it for other networks)")
        self.url = url.rstrip("/")
        self.host = parts.hostname
        self.port = parts.port or 80
        self.token = token
        self.timeout_s = timeout_s
        self._conn: http.client.HTTPConnection | None = None

    def _headers(self, body: bool) -> dict[str, str]:
        headers = {"Accept": "application/json"}
        if body:
            headers["Content-Type"] = "application/json"
        if self.token:
            headers["Authorization"] = f"Bearer {self.token}"
        return headers

    def request(self, method: str, path: str, body: Any = None) -> tuple[int, dict]:
        """Send one request; return ``(status, json body)`` whatever the status."""
        data = json.dumps(body).encode() if body is not None else None
        for attempt in (0, 1):
            # Retry only on a kept-alive connection the daemon had closed: a fresh connection that
            # fails may have delivered the request, and posting an utterance twice is not harmless.
            reused = self._conn is not None
            if self._conn is None:
                self._conn = http.client.HTTPConnection(self.host, self.port, timeout=self.timeout_s)
            try:
                self._conn.request(method, path, body=data, headers=self._headers(data is not None))
                response = self._conn.getresponse()
                raw = response.read()
                if response.getheader("Connection", "").lower() == "close":
                    self.close()
                break
            except ConnectionRefusedError:
                self.close()
                raise DaemonError(f"cannot reach the daemon at {self.url}: connection refused "
                                  "(is `manigpt-bt daemon` running?)") from None
            except (ConnectionError, http.client.RemoteDisconnected, http.client.BadStatusLine) as exc:
                self.close()
                if attempt == 1 or not reused:
                    raise DaemonError(f"the daemon at {self.url} dropped the connection: {exc}") from None
            except TimeoutError:
                self.close()
                raise DaemonError(f"the daemon at {self.url} did not answer within {self.timeout_s} s") from None
            except OSError as exc:
                self.close()
                raise DaemonError(f"cannot reach the daemon at {self.url}: {exc.strerror or exc}") from None
        try:
            payload = json.loads(raw.decode() or "{}")
        except (UnicodeDecodeError, json.JSONDecodeError):
            payload = {"error": raw[:200].decode(errors="replace")}
        if response.status >= 400 and isinstance(payload, dict):
            retry = response.getheader("Retry-After")
            payload.setdefault("_retry_after_s", float(retry) if retry and retry.isdigit() else None)
        return response.status, payload

    def _ok(self, method: str, path: str, body: Any = None) -> dict:
        status, payload = self.request(method, path, body)
        if status >= 400:
            raise ApiRequestError(status, str(payload.get("error", payload)), payload.get("_retry_after_s"))
        return payload

    def close(self) -> None:
        if self._conn is not None:
            self._conn.close()
            self._conn = None

    # -- endpoints ------------------------------------------------------------------------
    def say(self, text: str) -> int:
        """Post an utterance; the turn id."""
        return int(self._ok("POST", "/v1/utterances", {"text": text})["turn_id"])

    def turn(self, turn_id: int) -> dict:
        return self._ok("GET", f"/v1/turns/{turn_id}")

    def status(self) -> dict:
        return self._ok("GET", "/v1/status")

    def health(self) -> tuple[int, dict]:
        return self.request("GET", "/healthz")

    def history(self, limit: int = 100) -> list[dict]:
        return self._ok("GET", f"/v1/history?limit={limit}")["turns"]

    def stop(self) -> dict:
        return self._ok("POST", "/v1/stop")

    def resume(self) -> dict:
        """Release the stop latch: the robot takes turns and moves again."""
        return self._ok("POST", "/v1/resume", {})

    def wait_for_turn(self, turn_id: int, timeout_s: float = 60.0, poll_s: float = 0.05) -> dict:
        """Poll until the turn is closed (done or interrupted); raise :class:`DaemonError` after ``timeout_s``."""
        deadline = time.monotonic() + timeout_s
        while True:
            turn = self.turn(turn_id)
            if turn["status"] != "pending":  # done, or interrupted (never run)
                return turn
            if time.monotonic() > deadline:
                raise DaemonError(f"turn {turn_id} was not answered within {timeout_s} s")
            time.sleep(poll_s)

    def events(self, last_event_id: int | None = None, timeout_s: float | None = None) -> Iterator[ServerEvent]:
        """Follow ``GET /v1/events`` on its own connection; ends when the daemon closes the stream.

        ``timeout_s`` bounds the wait for each line (the daemon sends a keep-alive every 15 s).
        """
        conn = http.client.HTTPConnection(self.host, self.port, timeout=timeout_s)
        headers = self._headers(False) | {"Accept": "text/event-stream"}
        if last_event_id is not None:
            headers["Last-Event-ID"] = str(last_event_id)
        try:
            conn.request("GET", "/v1/events", headers=headers)
            response = conn.getresponse()
            if response.status != 200:
                payload = json.loads(response.read().decode() or "{}")
                raise ApiRequestError(response.status, str(payload.get("error", payload)))
            yield from parse_sse(response)
        except OSError as exc:
            raise DaemonError(f"event stream from {self.url} broke: {exc}") from None
        finally:
            conn.close()


def parse_sse(stream: Any) -> Iterator[ServerEvent]:
    """Parse a ``text/event-stream`` body line by line (comments and ``retry:`` are skipped)."""
    event_id: int | None = None
    event_type = "message"
    data_lines: list[str] = []
    while True:
        raw = stream.readline()
        if not raw:
            return
        line = raw.decode("utf-8", errors="replace").rstrip("\r\n")
        if not line:
            if data_lines:
                try:
                    data = json.loads("\n".join(data_lines))
                except json.JSONDecodeError:
                    data = {"raw": "\n".join(data_lines)}
                yield ServerEvent(event_id, event_type, data if isinstance(data, dict) else {"value": data})
            event_type, data_lines = "message", []
            continue
        if line.startswith(":"):
            continue
        field_name, _, value = line.partition(":")
        value = value[1:] if value.startswith(" ") else value
        if field_name == "id":
            event_id = int(value) if value.isdigit() else None
        elif field_name == "event":
            event_type = value
        elif field_name == "data":
            data_lines.append(value)
