"""Typed settings of the daemon: where it listens, where it keeps state, how hard it may be pushed."""

from __future__ import annotations

import ipaddress
import socket
from dataclasses import dataclass, field
from pathlib import Path

from manigpt_bt import resources
from manigpt_bt.errors import UsageError


@dataclass(frozen=True)
class ListenAddress:
    """A TCP address the API binds to. ``port`` 0 asks the OS for a free port."""

    host: str
    port: int

    @classmethod
    def parse(cls, text: str) -> ListenAddress:
        """Parse ``host:port`` or ``[v6-host]:port``; raise :class:`UsageError` saying what was expected."""
        text = (text or "").strip()
        if text.startswith("["):
            host, sep, rest = text[1:].partition("]")
            port_text = rest[1:] if rest.startswith(":") else ""
            if not sep:
                raise UsageError(f"--listen {text!r}: missing ']' after the IPv6 address")
        else:
            host, _, port_text = text.rpartition(":")
        if not host or not port_text:
            raise UsageError(f"--listen {text!r}: expected HOST:PORT, e.g. 127.0.0.1:8765")
        try:
            port = int(port_text)
        except ValueError:
            raise UsageError(f"--listen {text!r}: port {port_text!r} is not a number") from None
        if not 0 <= port <= 65535:
            raise UsageError(f"--listen {text!r}: port {port} is outside 0..65535")
        return cls(host, port)

    def is_loopback(self) -> bool:
        """True when every address the host resolves to is a loopback address.

        A name that resolves to nothing is not assumed to be loopback: refusing is the safe answer.
        """
        try:
            return ipaddress.ip_address(self.host).is_loopback
        except ValueError:
            pass
        try:
            infos = socket.getaddrinfo(self.host, self.port, type=socket.SOCK_STREAM)
        except OSError:
            return False
        addresses = {info[4][0] for info in infos}
        return bool(addresses) and all(ipaddress.ip_address(a.split("%")[0]).is_loopback for a in addresses)

    def __str__(self) -> str:
        return f"[{self.host}]:{self.port}" if ":" in self.host else f"{self.host}:{self.port}"


@dataclass(frozen=True)
class ApiLimits:
    """What one client may send. Sizes in bytes, rates in requests per second."""

    max_utterance_bytes: int = 4096  # UTF-8 bytes of the text field
    max_body_bytes: int = 8192  # whole request body; JSON framing on top of the text
    utterances_per_s: float = 2.0  # token-bucket refill rate per client address
    utterance_burst: int = 20  # token-bucket capacity per client address
    max_pending_turns: int = 1000  # beyond this the robot is hopelessly behind: 503
    # Requests in progress at once (event streams included) before others get a 503. The stop and
    # the health check are never counted or refused: they must answer when everything else is busy.
    max_connections: int = 64
    # Open connections beyond which the oldest one still sending its headers (or idle) is closed to
    # make room: a crowd of slow sockets can never keep a new stop request out.
    max_open_connections: int = 512
    header_timeout_s: float = 10.0  # a request's headers must arrive within this (slow-socket guard)
    socket_timeout_s: float = 30.0  # the body must keep coming: each part within this, else 408
    keepalive_timeout_s: int = 5  # an idle kept-alive connection is closed after this
    max_json_depth: int = 32  # nesting of arrays and objects in a body; deeper is a 400
    sse_keepalive_s: float = 15.0  # comment lines keep proxies and clients from timing out


@dataclass(frozen=True)
class DaemonConfig:
    """Everything ``manigpt-bt daemon`` needs besides the tree runtime itself."""

    listen: ListenAddress = ListenAddress("127.0.0.1", 8765)
    state_dir: Path = Path("state")
    token_file: Path | None = None
    tree_path: Path = field(default_factory=resources.default_tree)  # the main tree (--trees/--tree)
    rate_hz: float = 30.0  # tree ticks per second
    limits: ApiLimits = ApiLimits()
    resume_turns: int = 50  # finished turns handed back to the tree as history on start
    # Host names besides the listen address and the loopback names that the Host header may carry
    # (a DNS-rebinding page sends its own name and is refused).
    allowed_hosts: tuple[str, ...] = ()
    # Origins (scheme://host:port) besides the daemon's own whose pages may call the API.
    allowed_origins: tuple[str, ...] = ()
    shutdown_grace_s: float = 1.5  # SIGTERM to exit; the unit gives 2 s

    def validate(self) -> None:
        """Raise :class:`UsageError` for settings that cannot work or that are unsafe."""
        if not 0.5 <= self.rate_hz <= 1000:
            raise UsageError(f"--rate-hz {self.rate_hz}: expected between 0.5 and 1000 ticks per second")
        if self.token_file is None and not self.listen.is_loopback():
            raise UsageError(
                f"--listen {self.listen} is not a loopback address: anyone on that network could talk to "
                "the robot. Give --token-file with a bearer token, or listen on 127.0.0.1")
        if self.resume_turns < 0:
            raise UsageError("resume_turns must be >= 0")
        for origin in self.allowed_origins:
            if not origin.startswith(("http://", "https://")) or origin.count("/") != 2:
                raise UsageError(f"--allow-origin {origin!r}: expected scheme://host[:port], e.g. "
                                 "http://robot.local:8765 (no path, no trailing slash)")
        if self.limits.max_utterance_bytes >= self.limits.max_body_bytes:
            raise UsageError("max_body_bytes must exceed max_utterance_bytes (JSON framing needs room)")
