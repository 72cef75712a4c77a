"""The local HTTP API (JSON over HTTP/1.1, server-sent events for replies).

Every answer is JSON, errors included (``{"error": "..."}`` with a 4xx or 5xx status), and no
request can take the daemon down: the handler turns every failure into a status code. An
utterance's text is only ever stored and handed to the model as data; nothing in it is
interpreted by the daemon.

Routes (see docs/daemon.md for the bodies):

    GET  /healthz                  liveness of the tick loop and the robot backend (no token needed)
    GET  /v1/status                tree snapshot, current action, scene objects, daemon figures
    POST /v1/utterances            {"text": ...} -> 202 {"turn_id": ...}
    GET  /v1/turns/{id}            a turn: pending or done, its action, reply, outcome
    GET  /v1/history               finished turns, oldest first (?limit=, ?before=)
    GET  /v1/refusals              the last refusals, newest first
    GET  /v1/events                text/event-stream of reply, turn and status events
    POST /v1/stop                  halt the arm at once
"""

from __future__ import annotations

import collections
import json
import logging
import math
import re
import socket
import threading
import time
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any
from urllib.parse import parse_qs, urlsplit

from manigpt_bt.daemon import console_routes
from manigpt_bt.daemon.auth import BearerAuth, RateLimiter
from manigpt_bt.daemon.config import ApiLimits, ListenAddress
from manigpt_bt.daemon.conversation import NotAccepting, QueueFull
from manigpt_bt.daemon.logs import log_event

log = logging.getLogger("manigpt_bt.daemon.api")

_TURN_PATH = re.compile(r"^/v1/turns/([^/]+)$")
#: Routes and the methods each accepts; anything else is 404 or 405.
_ROUTES: dict[str, tuple[str, ...]] = {
    "/healthz": ("GET",),
    "/v1/status": ("GET",),
    "/v1/utterances": ("POST",),
    "/v1/history": ("GET",),
    "/v1/refusals": ("GET",),
    "/v1/events": ("GET",),
    "/v1/stop": ("POST",),
}


class ApiError(Exception):
    """Ends a request with ``status`` and ``{"error": message}``."""

    def __init__(self, status: int, message: str, headers: dict[str, str] | None = None):
        super().__init__(message)
        self.status = status
        self.message = message
        self.headers = headers or {}


class ApiServer(ThreadingHTTPServer):
    """A threading HTTP server with a bound on concurrent connections.

    ``core`` is the daemon (see :class:`manigpt_bt.daemon.server.Daemon`): it accepts
    utterances, reports status and halts the arm.
    """

    daemon_threads = True  # a stuck client must not hold up shutdown
    allow_reuse_address = True
    request_queue_size = 64

    def __init__(self, listen: ListenAddress, core: Any, auth: BearerAuth, limits: ApiLimits):
        self.address_family = socket.AF_INET6 if ":" in listen.host else socket.AF_INET
        self.core = core
        self.auth = auth
        self.limits = limits
        self.limiter = RateLimiter(limits.utterances_per_s, limits.utterance_burst)
        self._slots = threading.BoundedSemaphore(limits.max_connections)
        # Server-side handling times (s) of recent requests, without the stream endpoint: how
        # much of a latency the daemon itself spends, as against the network and the scheduler.
        self.handling_s: collections.deque[float] = collections.deque(maxlen=1000)
        super().__init__((listen.host, listen.port), ApiHandler)
        console_routes.attach(self)  # the web console (page, camera, robot state): docs/console.md

    @property
    def bound(self) -> ListenAddress:
        host, port = self.server_address[:2]
        return ListenAddress(str(host), int(port))

    def process_request(self, request, client_address):  # noqa: ANN001 - socketserver's signature
        if not self._slots.acquire(blocking=False):
            # Over the limit: answer at once without a thread, so a flood cannot exhaust them.
            body = b'{"error": "too many connections; try again later"}'
            try:
                request.sendall(b"HTTP/1.1 503 Service Unavailable\r\nContent-Type: application/json\r\n"
                                b"Connection: close\r\nContent-Length: " + str(len(body)).encode()
                                + b"\r\n\r\n" + body)
            except OSError:
                pass
            self.shutdown_request(request)
            return
        try:
            super().process_request(request, client_address)
        except Exception:
            self._slots.release()
            raise

    def process_request_thread(self, request, client_address):  # noqa: ANN001
        try:
            super().process_request_thread(request, client_address)
        finally:
            self._slots.release()


def percentile_ms(ordered_s: list[float], p: float) -> float:
    """Nearest-rank percentile of sorted durations (s), in ms: the smallest sample with at least
    ``p`` % of the samples at or below it."""
    index = min(len(ordered_s) - 1, max(0, math.ceil(p / 100 * len(ordered_s)) - 1))
    return round(ordered_s[index] * 1e3, 3)


def handling_figures(samples_s: collections.deque[float]) -> dict:
    """p50/p95/max (ms) of the server-side handling times kept by :class:`ApiServer`."""
    ordered = sorted(samples_s)
    if not ordered:
        return {"requests": 0}
    return {"requests": len(ordered), "p50_ms": percentile_ms(ordered, 50), "p95_ms": percentile_ms(ordered, 95),
            "max_ms": percentile_ms(ordered, 100)}


class ApiHandler(BaseHTTPRequestHandler):
    """One connection; HTTP/1.1 keep-alive so clients can reuse it."""

    protocol_version = "HTTP/1.1"
    # Headers and body go out in separate writes: with Nagle on, the client's delayed ACK would
    # hold every small answer back by about 40 ms.
    disable_nagle_algorithm = True
    server_version = "manigpt-bt"
    sys_version = ""
    server: ApiServer

    def setup(self) -> None:
        self.timeout = self.server.limits.socket_timeout_s
        super().setup()

    # -- plumbing -------------------------------------------------------------------------
    def log_message(self, format: str, *args: Any) -> None:  # noqa: A002 - the base class's name
        log.debug(format % args, extra={"fields": {"event": "http", "client": self.client_address[0]}})

    def send_error(self, code: int, message: str | None = None, explain: str | None = None) -> None:
        """Malformed request lines and unknown methods (handled by the base class) also get JSON."""
        self.close_connection = True
        self._send_json(code, {"error": message or HTTPStatus(code).phrase})

    def _send_json(self, status: int, body: Any, headers: dict[str, str] | None = None) -> None:
        data = json.dumps(body).encode()
        try:
            self.send_response(status)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(data)))
            self.send_header("Cache-Control", "no-store")
            for key, value in (headers or {}).items():
                self.send_header(key, value)
            if self.close_connection:
                self.send_header("Connection", "close")
            self.end_headers()
            if self.command != "HEAD":
                self.wfile.write(data)
        except OSError:
            self.close_connection = True  # the client went away; nothing to tell it
        if status >= 400:
            log_event(log, logging.INFO if status < 500 else logging.WARNING, "http_error",
                      f"{self.command} {getattr(self, 'path', '?')} -> {status}", status=status,
                      client=self.client_address[0], error=body.get("error") if isinstance(body, dict) else None)

    def _dispatch(self, method: str) -> None:
        started = time.perf_counter()
        try:
            url = urlsplit(self.path)
            path = url.path.rstrip("/") or "/"
            if console_routes.handle(self, method, path, parse_qs(url.query, keep_blank_values=True)):
                return
            self._check_route(method, path)
            if path != "/healthz" and not self.server.auth.allows(self.headers.get("Authorization")):
                # The body (if any) is left unread: close so it is not taken for the next request.
                self.close_connection = True
                raise ApiError(401, "missing or wrong bearer token", {"WWW-Authenticate": 'Bearer realm="manigpt-bt"'})
            query = parse_qs(url.query, keep_blank_values=True)
            self._route(method, path, query)
        except ApiError as exc:
            self._send_json(exc.status, {"error": exc.message}, exc.headers)
        except Exception as exc:  # a bug must cost one request, not the daemon
            log.error("request failed", exc_info=True, extra={"fields": {"event": "http_crash", "path": self.path}})
            self.close_connection = True
            self._send_json(500, {"error": f"internal error: {type(exc).__name__}"})
        finally:
            took = time.perf_counter() - started
            if not self.path.startswith("/v1/events"):
                self.server.handling_s.append(took)
            log.debug("request", extra={"fields": {
                "event": "http", "method": method, "path": getattr(self, "path", "?"),
                "ms": round(took * 1e3, 3), "client": self.client_address[0]}})

    def do_GET(self) -> None:  # noqa: N802 - http.server's naming
        self._dispatch("GET")

    def do_POST(self) -> None:  # noqa: N802
        self._dispatch("POST")

    def do_PUT(self) -> None:  # noqa: N802
        self._dispatch("PUT")

    def do_DELETE(self) -> None:  # noqa: N802
        self._dispatch("DELETE")

    def do_PATCH(self) -> None:  # noqa: N802
        self._dispatch("PATCH")

    @staticmethod
    def _check_route(method: str, path: str) -> None:
        allowed = _ROUTES.get(path) or (("GET",) if _TURN_PATH.match(path) else None)
        if allowed is None:
            raise ApiError(404, f"no such endpoint {path!r}; see GET /v1/status, POST /v1/utterances")
        if method not in allowed:
            raise ApiError(405, f"{method} is not allowed on {path}; use {', '.join(allowed)}",
                           {"Allow": ", ".join(allowed)})

    def _route(self, method: str, path: str, query: dict[str, list[str]]) -> None:
        core = self.server.core
        if path == "/healthz":
            ok, body = core.health()
            self._send_json(200 if ok else 503, body)
        elif path == "/v1/status":
            self._send_json(200, core.status())
        elif path == "/v1/utterances":
            self._post_utterance()
        elif path == "/v1/history":
            limit = _int_param(query, "limit", 100, 1, 1000)
            before = _int_param(query, "before", None, 1, None)
            self._send_json(200, {"turns": [r.to_api() for r in core.conversation.store.history(limit, before)]})
        elif path == "/v1/refusals":
            limit = _int_param(query, "limit", 100, 1, 1000)
            self._send_json(200, {"refusals": core.conversation.store.refusals(limit)})
        elif path == "/v1/events":
            self._stream_events(query)
        elif path == "/v1/stop":
            self._read_body(optional=True)
            self._send_json(200, core.stop_motion(source=self.client_address[0]))
        else:
            match = _TURN_PATH.match(path)
            assert match is not None  # _check_route let only known paths through
            try:
                turn_id = int(match.group(1))
            except ValueError:
                raise ApiError(400, f"turn id {match.group(1)!r} is not a number") from None
            record = core.conversation.store.get(turn_id)
            if record is None:
                raise ApiError(404, f"no turn {turn_id}")
            self._send_json(200, record.to_api())

    # -- bodies ---------------------------------------------------------------------------
    def _read_body(self, optional: bool = False) -> bytes:
        if self.headers.get("Transfer-Encoding"):
            self.close_connection = True
            raise ApiError(411, "chunked bodies are not accepted; send Content-Length")
        length_text = self.headers.get("Content-Length")
        if length_text is None:
            if optional:
                return b""
            raise ApiError(411, "Content-Length is required")
        try:
            length = int(length_text)
        except ValueError:
            self.close_connection = True
            raise ApiError(400, f"Content-Length {length_text!r} is not a number") from None
        if length < 0:
            self.close_connection = True
            raise ApiError(400, "Content-Length is negative")
        limit = self.server.limits.max_body_bytes
        if length > limit:
            self.close_connection = True  # the body stays unread
            raise ApiError(413, f"the body is {length} bytes; the limit is {limit}")
        try:
            body = self.rfile.read(length)
        except (TimeoutError, OSError):
            self.close_connection = True
            raise ApiError(408, "the body did not arrive in time") from None
        if len(body) != length:
            self.close_connection = True
            raise ApiError(400, f"the body ended after {len(body)} of {length} bytes")
        return body

    def _post_utterance(self) -> None:
        limits = self.server.limits
        client = self.client_address[0]
        wait_s = self.server.limiter.check(client)
        if wait_s > 0:
            self._read_body(optional=True)  # keep the connection usable
            raise ApiError(429, f"too many utterances; wait {wait_s:.1f} s",
                           {"Retry-After": str(max(1, math.ceil(wait_s)))})
        body = self._read_body()
        if "json" not in (self.headers.get("Content-Type") or "application/json"):
            raise ApiError(415, "send the utterance as application/json")
        try:
            data = json.loads(body.decode("utf-8"))
        except UnicodeDecodeError:
            raise ApiError(400, "the body is not UTF-8") from None
        except json.JSONDecodeError as exc:
            raise ApiError(400, f"the body is not JSON: {exc.msg} at line {exc.lineno} column {exc.colno}") from None
        if not isinstance(data, dict):
            raise ApiError(400, 'expected a JSON object like {"text": "could you pass me the apple?"}')
        unknown = sorted(set(data) - {"text"})
        if unknown:
            raise ApiError(400, f"unknown field(s) {', '.join(map(repr, unknown))}; the only field is 'text'")
        text = data.get("text")
        if not isinstance(text, str):
            raise ApiError(400, "'text' is required and must be a string")
        text = text.strip()
        if not text:
            raise ApiError(400, "'text' is empty")
        size = len(text.encode("utf-8"))
        if size > limits.max_utterance_bytes:
            raise ApiError(413, f"the utterance is {size} bytes; the limit is {limits.max_utterance_bytes}")
        try:
            record = self.server.core.conversation.accept(text, client=client)
        except QueueFull as exc:
            raise ApiError(503, str(exc), {"Retry-After": "5"}) from None
        except NotAccepting as exc:
            raise ApiError(503, str(exc)) from None
        self._send_json(202, {"turn_id": record.id, "status": record.status},
                        {"Location": f"/v1/turns/{record.id}"})

    # -- server-sent events ---------------------------------------------------------------
    def _stream_events(self, query: dict[str, list[str]]) -> None:
        last_id_text = self.headers.get("Last-Event-ID") or (query.get("last_event_id") or [None])[0]
        last_id = None
        if last_id_text:
            try:
                last_id = int(last_id_text)
            except ValueError:
                raise ApiError(400, f"Last-Event-ID {last_id_text!r} is not a number") from None
        sub = self.server.core.hub.subscribe(last_id)
        self.close_connection = True  # the stream ends when the connection does
        try:
            self.send_response(200)
            self.send_header("Content-Type", "text/event-stream")
            self.send_header("Cache-Control", "no-store")
            self.send_header("Connection", "close")
            self.end_headers()
            self.wfile.write(b"retry: 2000\n: connected\n\n")
            self.wfile.flush()
            keepalive = self.server.limits.sse_keepalive_s
            while True:
                try:
                    event = sub.get(keepalive)
                except StopIteration:
                    break
                self.wfile.write(event.to_sse() if event is not None else b": keepalive\n\n")
                self.wfile.flush()
        except OSError:
            pass  # the client closed the stream
        finally:
            sub.cancel()


def _int_param(query: dict[str, list[str]], name: str, default: int | None, low: int, high: int | None) -> int | None:
    values = query.get(name)
    if not values:
        return default
    try:
        value = int(values[0])
    except ValueError:
        raise ApiError(400, f"?{name}={values[0]!r} is not a number") from None
    if value < low or (high is not None and value > high):
        raise ApiError(400, f"?{name}={value} is outside {low}..{high if high is not None else 'any'}")
    return value
