"""The local HTTP API (JSON over HTTP/1.1, server-sent events for replies) on uvicorn and Starlette.

HTTP parsing, chunked bodies, keep-alive and pipelining are uvicorn's (h11); requests and
responses are Starlette's. This module adds what the robot needs on top:

- **The stop always stops.** Any request to ``/v1/stop`` (any method, body, encoding, content
  type, Host or Origin; no token) halts the arm *before* anything about the request is looked
  at; the body is read and thrown away afterwards. It runs on threads of its own, so a busy
  thread pool cannot delay it, and it is never counted against the request limit.
- **No web page drives the arm.** ``Host`` must name this daemon (the listen address, the
  loopback names or ``--allow-host``), else 421: a DNS-rebinding page sends its own name.
  ``Origin`` / ``Sec-Fetch-Site`` must be this daemon's own origin or ``--allow-origin``, else
  403. Bodies must be ``application/json``, which a page cannot send cross-origin without a
  preflight (that this server never answers with a grant).
- **Bad input is a clear 4xx**, never a traceback: lone surrogates, nesting deeper than
  :attr:`ApiLimits.max_json_depth`, huge numbers and ids, wrong types, oversized or slow bodies.
- **Slow sockets cannot starve it.** Headers must arrive within ``header_timeout_s``; past
  ``max_open_connections`` the oldest connection that is idle or still sending headers is
  closed to make room; at most ``max_connections`` requests run at once (the stop and the
  health check are exempt).

Routes (see docs/daemon.md for the bodies):

    GET  /healthz                  liveness of the tick loop, the backend and the store (no token needed)
    GET  /v1/status                tree snapshot, current action, scene objects, daemon figures
    POST /v1/utterances            {"text": ...} -> 202 {"turn_id": ...}
    GET  /v1/turns/{id}            a turn: pending, done or interrupted, its action, reply, outcome
    GET  /v1/history               finished turns, oldest first (?limit=, ?before=)
    GET  /v1/refusals              the last refusals, newest first
    GET  /v1/events                text/event-stream of reply, turn, stop and status events
    *    /v1/stop                  halt the arm at once and latch: nothing moves until a resume
    POST /v1/resume                {} -> release the latch
"""

from __future__ import annotations

import asyncio
import collections
import json
import logging
import math
import re
import socket
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import anyio.to_thread
import h11
import uvicorn
from starlette.requests import ClientDisconnect, Request
from starlette.responses import Response, StreamingResponse
from uvicorn.protocols.http.h11_impl import H11Protocol

from manigpt_bt.daemon import console_routes
from manigpt_bt.daemon.auth import BearerAuth, RateLimiter
from manigpt_bt.daemon.config import ApiLimits, ListenAddress
from manigpt_bt.daemon.conversation import NotAccepting, QueueFull, Stopped
from manigpt_bt.daemon.logs import log_event
from manigpt_bt.daemon.responses import json_response
from manigpt_bt.daemon.store import MAX_TURN_ID, StorageError

log = logging.getLogger("manigpt_bt.daemon.api")

_TURN_PATH = re.compile(r"^/v1/turns/([^/]*)$")
#: Routes and the methods each accepts; anything else is 404 or 405. ``/v1/stop`` takes any method.
_ROUTES: dict[str, tuple[str, ...]] = {
    "/healthz": ("GET",),
    "/v1/status": ("GET",),
    "/v1/utterances": ("POST",),
    "/v1/history": ("GET",),
    "/v1/refusals": ("GET",),
    "/v1/events": ("GET",),
    "/v1/resume": ("POST",),
}
_KNOWN_METHODS = {"GET", "HEAD", "POST", "PUT", "DELETE", "PATCH", "OPTIONS"}
#: Names the Host header may always carry: a browser on this machine reaching the daemon directly.
LOOPBACK_NAMES = ("127.0.0.1", "localhost", "::1")
#: The stop reads (and discards) at most this much of a body, for at most this long.
_STOP_DRAIN_BYTES = 1 << 20
_STOP_DRAIN_S = 1.0


class ApiError(Exception):
    """Ends a request with ``status`` and ``{"error": message}``."""

    def __init__(self, status: int, message: str, headers: dict[str, str] | None = None):
        super().__init__(message)
        self.status = status
        self.message = message
        self.headers = headers or {}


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


# -- request bodies -----------------------------------------------------------------------
def json_too_deep(text: str, limit: int) -> bool:
    """True when arrays/objects nest deeper than ``limit`` (outside strings).

    Checked before ``json.loads``, whose recursion would otherwise end in a RecursionError.
    """
    if text.count("[") + text.count("{") <= limit:
        return False  # cannot be that deep: the common case costs two counts
    depth, in_string, escaped = 0, False, False
    for ch in text:
        if in_string:
            if escaped:
                escaped = False
            elif ch == "\\":
                escaped = True
            elif ch == '"':
                in_string = False
        elif ch == '"':
            in_string = True
        elif ch in "[{":
            depth += 1
            if depth > limit:
                return True
        elif ch in "]}":
            depth -= 1
    return False


def parse_utterance(body: bytes, limits: ApiLimits) -> str:
    """The ``text`` of an utterance body, stripped; :class:`ApiError` saying what was wrong."""
    if not body.strip():
        raise ApiError(400, 'the body is empty; send a JSON object like {"text": "could you pass me the apple?"}')
    try:
        raw = body.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ApiError(400, f"the body is not UTF-8 (byte 0x{body[exc.start]:02x} at offset {exc.start})") from None
    if json_too_deep(raw, limits.max_json_depth):
        raise ApiError(400, f"the JSON nests deeper than {limits.max_json_depth} levels")
    try:
        data = json.loads(raw)
    except json.JSONDecodeError as exc:
        raise ApiError(400, f"the body is not JSON: {exc.msg} at line {exc.lineno} column {exc.colno}") from None
    except (ValueError, RecursionError) as exc:  # e.g. an integer of more than 4300 digits
        raise ApiError(400, f"the body's JSON cannot be read: {str(exc).splitlines()[0][:120]}") from None
    if not isinstance(data, dict):
        raise ApiError(400, 'expected a JSON object like {"text": "could you pass me the apple?"}')
    unknown = sorted(set(data) - {"text"})
    if unknown:
        shown = ", ".join(repr(k[:40]) for k in unknown[:5])
        raise ApiError(400, f"unknown field(s) {shown}; the only field is 'text'")
    text = data.get("text")
    if not isinstance(text, str):
        raise ApiError(400, f"'text' is required and must be a string, not {type(text).__name__ if text is not None else 'missing'}")
    try:
        size = len(text.encode("utf-8"))
    except UnicodeEncodeError as exc:  # "\ud800" is valid JSON but not a character
        raise ApiError(400, f"'text' holds a lone surrogate (U+{ord(text[exc.start]):04X}) at character "
                            f"{exc.start}; send valid Unicode") from None
    text = text.strip()
    if not text:
        raise ApiError(400, "'text' is empty")
    size = len(text.encode("utf-8"))
    if size > limits.max_utterance_bytes:
        raise ApiError(413, f"the utterance is {size} bytes; the limit is {limits.max_utterance_bytes}")
    return text


def _int_param(request: Request, name: str, default: int | None, low: int, high: int) -> int | None:
    values = request.query_params.getlist(name)
    if not values:
        return default
    value = values[0]
    # Digits only and a bounded length: int() would take " 7", "٣" or 5000 digits.
    if not (value.isascii() and value.isdigit()) or len(value) > 16 or not low <= int(value) <= high:
        raise ApiError(400, f"?{name}={value[:40]!r}: expected a whole number from {low} to {high}")
    return int(value)


def _turn_id(text: str) -> int:
    if not (text.isascii() and text.isdigit()) or len(text) > 16 or not 0 < int(text) <= MAX_TURN_ID:
        raise ApiError(400, f"turn id {text[:40]!r} is not a turn id: expected a whole number from 1 to 2^53")
    return int(text)


def _host_name(host_header: str) -> str:
    """The name of a Host header (``name``, ``name:port``, ``[v6]:port``), lower-case."""
    host = host_header.strip().lower()
    if host.startswith("["):
        return host[1:].partition("]")[0]
    if host.count(":") == 1:
        return host.partition(":")[0]
    return host


# -- the ASGI application -----------------------------------------------------------------
class Api:
    """The ASGI application: checks, routes, and the core's answers."""

    def __init__(self, server: ApiServer):
        self.server = server
        self.core = server.core
        self.limits = server.limits
        self._in_flight = 0

    async def __call__(self, scope: dict, receive: Any, send: Any) -> None:
        if scope["type"] != "http":
            return  # no lifespan, no websockets
        started = time.perf_counter()
        request = Request(scope, receive)
        path = scope["path"].rstrip("/") or "/"
        counted = path not in ("/v1/stop", "/healthz")
        if counted:
            self._in_flight += 1  # one event loop: no lock needed
        try:
            if counted and self._in_flight > self.limits.max_connections:
                raise ApiError(503, "too many requests in progress; try again later", {"Retry-After": "1"})
            response = await self._respond(request, path)
        except ApiError as exc:
            response = json_response(exc.status, {"error": exc.message}, exc.headers)
        except ClientDisconnect:
            return  # nobody to answer
        except Exception as exc:  # a bug must cost one request, not the daemon
            log.error("request failed", exc_info=True, extra={"fields": {"event": "http_crash", "path": path}})
            response = json_response(500, {"error": f"internal error: {type(exc).__name__}"})
        finally:
            if counted:
                self._in_flight -= 1
        if response.status_code >= 400:
            body = response.body if hasattr(response, "body") else b""
            log_event(log, logging.INFO if response.status_code < 500 else logging.WARNING, "http_error",
                      f"{request.method} {path} -> {response.status_code}", status=response.status_code,
                      client=self._client(request), error=body[:200].decode(errors="replace"))
        try:
            await response(scope, receive, send)
        except (OSError, ClientDisconnect):
            pass  # the client went away
        finally:
            if path != "/v1/events":
                self.server.handling_s.append(time.perf_counter() - started)

    @staticmethod
    def _client(request: Request) -> str:
        return request.client.host if request.client else ""

    async def _respond(self, request: Request, path: str) -> Response:
        method = request.method
        if path == "/v1/stop":
            return await self._stop(request)  # before every check: a stop is always honoured
        self._check_host(request)
        if method not in _KNOWN_METHODS:
            raise ApiError(501, f"method {method[:20]!r} is not supported")
        self._check_origin(request)
        console = console_routes.handle(self, request, method, path)
        if console is not None:
            return await console
        allowed = _ROUTES.get(path) or (("GET",) if _TURN_PATH.match(path) else None)
        if allowed is None:
            raise ApiError(404, f"no such endpoint {path[:80]!r}; see GET /v1/status, POST /v1/utterances")
        if method not in allowed:
            raise ApiError(405, f"{method} is not allowed on {path}; use {', '.join(allowed)}",
                           {"Allow": ", ".join(allowed)})
        if path != "/healthz" and not self.server.auth.allows(request.headers.get("authorization")):
            raise ApiError(401, "missing or wrong bearer token", {"WWW-Authenticate": 'Bearer realm="manigpt-bt"'})
        core = self.core
        if path == "/healthz":
            ok, body = await self.server.critical(core.health)
            return json_response(200 if ok else 503, body)
        if path == "/v1/status":
            return json_response(200, core.status())
        if path == "/v1/utterances":
            return await self._post_utterance(request)
        if path == "/v1/resume":
            return await self._resume(request)
        if path == "/v1/events":
            return self._events(request)
        store = core.conversation.store
        try:
            if path == "/v1/history":
                limit = _int_param(request, "limit", 100, 1, 1000)
                before = _int_param(request, "before", None, 1, MAX_TURN_ID)
                turns = await anyio.to_thread.run_sync(store.history, limit, before)
                return json_response(200, {"turns": [r.to_api() for r in turns]})
            if path == "/v1/refusals":
                limit = _int_param(request, "limit", 100, 1, 1000)
                return json_response(200, {"refusals": await anyio.to_thread.run_sync(store.refusals, limit)})
            match = _TURN_PATH.match(path)
            assert match is not None  # the route check let only known paths through
            turn_id = _turn_id(match.group(1))
            record = await anyio.to_thread.run_sync(store.get, turn_id)
        except StorageError as exc:
            raise ApiError(503, str(exc)) from None
        if record is None:
            raise ApiError(404, f"no turn {turn_id} in this store (store epoch {store.epoch})")
        return json_response(200, record.to_api())

    # -- checks ---------------------------------------------------------------------------
    def _check_host(self, request: Request) -> None:
        host = request.headers.get("host")
        if host is None:
            return  # HTTP/1.0 without Host: no browser sends that, so no page can be behind it
        if _host_name(host) not in self.server.allowed_hosts:
            raise ApiError(421, f"Host {host[:80]!r} is not this daemon; use one of "
                                f"{', '.join(sorted(self.server.allowed_hosts))} (or start it with --allow-host)")

    def _check_origin(self, request: Request) -> None:
        origin = request.headers.get("origin")
        if origin is not None:
            if origin.rstrip("/").lower() not in self.server.allowed_origins:
                raise ApiError(403, f"requests from pages at {origin[:80]!r} are refused; only this daemon's own "
                                    "console may call it from a browser (or start it with --allow-origin)")
            return
        site = request.headers.get("sec-fetch-site")
        if site is not None and site.lower() not in ("same-origin", "none"):
            raise ApiError(403, f"a {site[:20]!r} request from a web page is refused (Sec-Fetch-Site)")

    @staticmethod
    def _check_json(request: Request) -> None:
        """Bodies must be ``application/json`` (``; charset=utf-8`` allowed): a page cannot send that
        cross-origin without a preflight, while ``text/plain`` it can."""
        media, _, params = (request.headers.get("content-type") or "").partition(";")
        charset = params.strip().lower()
        if media.strip().lower() != "application/json" or charset not in ("", "charset=utf-8", 'charset="utf-8"'):
            raise ApiError(415, "send the body as Content-Type: application/json (UTF-8)")

    async def _body(self, request: Request, limit: int) -> bytes:
        """The whole body, at most ``limit`` bytes, each part within the socket timeout."""
        length = request.headers.get("content-length")
        if length is not None:
            if not (length.isascii() and length.isdigit()) or len(length) > 18:
                raise ApiError(400, f"Content-Length {length[:40]!r} is not a number")
            if int(length) > limit:
                raise ApiError(413, f"the body is {int(length)} bytes; the limit is {limit}", {"Connection": "close"})
        chunks, size = [], 0
        stream = request.stream().__aiter__()
        while True:
            try:
                chunk = await asyncio.wait_for(stream.__anext__(), self.limits.socket_timeout_s)
            except StopAsyncIteration:
                break
            except TimeoutError:
                raise ApiError(408, f"the body did not arrive within {self.limits.socket_timeout_s} s "
                                    f"({size} bytes came)", {"Connection": "close"}) from None
            size += len(chunk)
            if size > limit:
                raise ApiError(413, f"the body is over the limit of {limit} bytes", {"Connection": "close"})
            chunks.append(chunk)
        return b"".join(chunks)

    # -- the stop and the resume -------------------------------------------------------------
    async def _stop(self, request: Request) -> Response:
        result = await self.server.critical(self.core.stop_motion, f"http {self._client(request)}")
        # Only now the body, if any: read and thrown away (bounded), so that a kept-alive
        # connection stays in step, and so that no body can delay or prevent the stop.
        close = False
        try:
            size, stream = 0, request.stream().__aiter__()
            deadline = time.monotonic() + _STOP_DRAIN_S
            while size <= _STOP_DRAIN_BYTES:
                left = deadline - time.monotonic()
                if left <= 0:
                    close = True
                    break
                try:
                    size += len(await asyncio.wait_for(stream.__anext__(), left))
                except StopAsyncIteration:
                    break
            else:
                close = True
        except (TimeoutError, ClientDisconnect, RuntimeError):
            close = True
        return json_response(200, result, {"Connection": "close"} if close else None)

    async def _resume(self, request: Request) -> Response:
        self._check_json(request)
        body = await self._body(request, self.limits.max_body_bytes)
        if body.strip():
            try:
                data = json.loads(body.decode("utf-8")) if not json_too_deep(
                    body.decode("utf-8", "replace"), self.limits.max_json_depth) else None
            except (UnicodeDecodeError, ValueError, RecursionError):
                data = None
            if data != {}:
                raise ApiError(400, "POST /v1/resume takes an empty body or {}")
        return json_response(200, await self.server.critical(self.core.resume_motion, f"http {self._client(request)}"))

    # -- utterances -------------------------------------------------------------------------
    async def _post_utterance(self, request: Request) -> Response:
        client = self._client(request)
        self._check_json(request)
        wait_s = self.server.limiter.check(client)
        if wait_s > 0:
            raise ApiError(429, f"too many utterances; wait {wait_s:.1f} s",
                           {"Retry-After": str(max(1, math.ceil(wait_s))), "Connection": "close"})
        body = await self._body(request, self.limits.max_body_bytes)
        text = parse_utterance(body, self.limits)
        try:
            record = await anyio.to_thread.run_sync(self.core.conversation.accept, text, client)
        except QueueFull as exc:
            raise ApiError(503, str(exc), {"Retry-After": "5"}) from None
        except NotAccepting as exc:
            raise ApiError(503, str(exc)) from None
        except Stopped as exc:
            raise ApiError(409, str(exc)) from None
        except StorageError as exc:
            # Nothing was stored or queued (one INSERT, all or nothing): the client may retry.
            raise ApiError(507 if exc.full else 503, str(exc), {"Retry-After": "5"}) from None
        return json_response(202, {"turn_id": record.id, "status": record.status},
                             {"Location": f"/v1/turns/{record.id}"})

    # -- server-sent events ---------------------------------------------------------------
    def _events(self, request: Request) -> Response:
        last_id_text = request.headers.get("last-event-id") or request.query_params.get("last_event_id")
        last_id = None
        if last_id_text:
            if not (last_id_text.isascii() and last_id_text.isdigit()) or len(last_id_text) > 18:
                raise ApiError(400, f"Last-Event-ID {last_id_text[:40]!r} is not a number")
            last_id = int(last_id_text)
        loop = asyncio.get_running_loop()
        wake = asyncio.Event()
        sub = self.core.hub.subscribe(last_id, notify=lambda: loop.call_soon_threadsafe(wake.set))
        keepalive = self.limits.sse_keepalive_s

        async def stream():
            try:
                yield b"retry: 2000\n: connected\n\n"
                while True:
                    wake.clear()  # before looking: a publish after the look sets it again
                    try:
                        event = sub.get(0)
                    except StopIteration:
                        return
                    if event is not None:
                        yield event.to_sse()
                        continue
                    try:
                        await asyncio.wait_for(wake.wait(), keepalive)
                    except TimeoutError:
                        yield b": keepalive\n\n"
            finally:
                sub.cancel()

        return StreamingResponse(stream(), media_type="text/event-stream",
                                 headers={"Cache-Control": "no-store", "X-Accel-Buffering": "no"})


# -- the server ---------------------------------------------------------------------------
class _GuardedH11(H11Protocol):
    """uvicorn's HTTP/1.1 protocol with two guards against slow sockets, and JSON for bad HTTP.

    uvicorn times out idle kept-alive connections but not a request whose headers trickle in a
    byte at a time; here the headers must be complete within ``header_timeout_s``. And past
    ``max_open_connections`` the oldest connection with no request in progress is closed, so
    that a new one (a stop) always gets in.
    """

    limits: ApiLimits  # set on the subclass made per server
    opened_at: dict

    def connection_made(self, transport):  # noqa: ANN001 - asyncio's signature
        sock = transport.get_extra_info("socket")
        if sock is not None and sock.family in (socket.AF_INET, socket.AF_INET6):
            # uvicorn writes headers and body separately: with Nagle on, the client's delayed ACK
            # would hold every small answer back by about 40 ms (measured: p50 44 ms, not 2 ms).
            sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        super().connection_made(transport)
        self._header_timer: asyncio.TimerHandle | None = None
        self._arm_header_timer()
        self.opened_at[self] = time.monotonic()
        if len(self.connections) > self.limits.max_open_connections:
            idle = [c for c in self.connections if c is not self and not c._busy()]
            if idle:
                oldest = min(idle, key=lambda c: self.opened_at.get(c, 0.0))
                oldest.transport.close()

    def connection_lost(self, exc):  # noqa: ANN001
        self._cancel_header_timer()
        self.opened_at.pop(self, None)
        super().connection_lost(exc)

    def _busy(self) -> bool:
        return self.cycle is not None and not self.cycle.response_complete

    def _arm_header_timer(self) -> None:
        if self._header_timer is None:
            self._header_timer = self.loop.call_later(self.limits.header_timeout_s, self._headers_too_slow)

    def _cancel_header_timer(self) -> None:
        if getattr(self, "_header_timer", None) is not None:
            self._header_timer.cancel()
            self._header_timer = None

    def _headers_too_slow(self) -> None:
        self._header_timer = None
        if not self._busy():
            self._send_raw(408, f"the request's headers did not arrive within {self.limits.header_timeout_s} s")

    def data_received(self, data: bytes) -> None:
        if not self._busy():
            self._arm_header_timer()
        super().data_received(data)
        if self._busy():
            self._cancel_header_timer()

    def eof_received(self) -> bool | None:
        """A client that half-closes after its request still gets the answer (then the connection closes).

        asyncio would otherwise close the transport at once and the answer would be lost.
        """
        if self._busy():
            if self.conn.their_state is h11.SEND_BODY and not self.cycle.response_started:
                # The rest of the body can never come: say so now rather than time out.
                self._send_raw(400, "the body ended early: the client closed its side before sending all of it")
                return None
            self.cycle.keep_alive = False
            return True
        return None

    def on_response_complete(self) -> None:
        super().on_response_complete()
        self._cancel_header_timer()  # the keep-alive timer takes over until the next bytes

    def send_400_response(self, msg: str) -> None:
        self._send_raw(400, f"malformed HTTP request: {msg}")

    def _send_raw(self, status: int, message: str) -> None:
        """Answer JSON and close, outside h11's state machine (the request could not be parsed)."""
        body = json.dumps({"error": message}).encode()
        phrase = {400: "Bad Request", 408: "Request Timeout"}.get(status, "Error")
        if self.transport.is_closing():
            return
        try:
            self.transport.write(f"HTTP/1.1 {status} {phrase}\r\nContent-Type: application/json\r\n"
                                 f"Content-Length: {len(body)}\r\nConnection: close\r\n\r\n".encode() + body)
        finally:
            self.transport.close()


class ApiServer:
    """uvicorn serving :class:`Api` on its own thread and event loop.

    ``core`` is the daemon (see :class:`manigpt_bt.daemon.server.Daemon`): it accepts
    utterances, reports status, stops and resumes the arm. The socket is bound here, so a busy
    port fails before anything else starts.
    """

    def __init__(self, listen: ListenAddress, core: Any, auth: BearerAuth, limits: ApiLimits,
                 allowed_hosts: tuple[str, ...] = (), allowed_origins: tuple[str, ...] = ()):
        self.core = core
        self.auth = auth
        self.limits = limits
        self.limiter = RateLimiter(limits.utterances_per_s, limits.utterance_burst)
        # Server-side handling times (s) of recent requests, without the stream endpoint: how
        # much of a latency the daemon itself spends, as against the network and the scheduler.
        self.handling_s: collections.deque[float] = collections.deque(maxlen=1000)
        # The stop and the health check run here, never in the shared pool a crowd could fill.
        self._critical = ThreadPoolExecutor(4, thread_name_prefix="critical")
        family = socket.AF_INET6 if ":" in listen.host else socket.AF_INET
        self.socket = socket.socket(family, socket.SOCK_STREAM)
        try:
            self.socket.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            self.socket.bind((listen.host, listen.port))
            self.socket.listen(128)
        except OSError:
            self.socket.close()
            raise
        self.socket.setblocking(False)
        host, port = self.socket.getsockname()[:2]
        self.bound = ListenAddress(str(host), int(port))
        names = {listen.host.lower(), *LOOPBACK_NAMES, *(h.lower() for h in allowed_hosts)}
        self.allowed_hosts = frozenset(names)
        own = {f"http://{f'[{n}]' if ':' in n else n}:{self.bound.port}" for n in names}
        self.allowed_origins = frozenset(own | {o.rstrip("/").lower() for o in allowed_origins})
        protocol = type("GuardedH11", (_GuardedH11,), {"limits": limits, "opened_at": {}})
        self.app = Api(self)
        self._uvicorn = uvicorn.Server(uvicorn.Config(
            self.app, http=protocol, lifespan="off", log_config=None, access_log=False,
            timeout_keep_alive=limits.keepalive_timeout_s, timeout_graceful_shutdown=1,
            server_header=False, date_header=False, h11_max_incomplete_event_size=16 * 1024))
        self._thread: threading.Thread | None = None
        console_routes.attach(self)  # the web console (page, camera, robot state): docs/console.md

    async def critical(self, fn: Any, *args: Any) -> Any:
        return await asyncio.get_running_loop().run_in_executor(self._critical, fn, *args)

    def start(self, timeout_s: float = 10.0) -> None:
        """Serve on a thread of its own; return once uvicorn listens."""
        self._thread = threading.Thread(target=lambda: asyncio.run(self._uvicorn.serve(sockets=[self.socket])),
                                        name="http", daemon=True)
        self._thread.start()
        deadline = time.monotonic() + timeout_s
        while not self._uvicorn.started:
            if not self._thread.is_alive() or time.monotonic() > deadline:
                raise OSError("the HTTP server did not start")
            time.sleep(0.005)

    def request_exit(self) -> None:
        """Let uvicorn start closing (it looks every 0.1 s) while the daemon halts the tree."""
        self._uvicorn.should_exit = True

    def shutdown(self, timeout_s: float = 1.5) -> None:
        """Stop serving: close the listening socket and every connection (streams end first)."""
        self._uvicorn.should_exit = True
        if self._thread is not None:
            self._thread.join(timeout_s / 2)
            if self._thread.is_alive():
                self._uvicorn.force_exit = True
                self._thread.join(timeout_s / 2)
        self._critical.shutdown(wait=False, cancel_futures=True)

    def server_close(self) -> None:
        try:
            self.socket.close()
        except OSError:
            pass
