"""Who may talk to the robot, and how fast: bearer tokens and per-client token buckets."""

from __future__ import annotations

import hmac
import stat
import threading
import time
from pathlib import Path

from manigpt_bt.errors import UsageError

#: Shorter tokens are guessable; ``openssl rand -hex 32`` gives 64 characters.
MIN_TOKEN_CHARS = 16


def load_token(path: Path | str) -> str:
    """Read a bearer token from ``path`` (first line, whitespace stripped).

    Refuses a file that group or others may read, as ssh refuses such a key: a token anyone on
    the robot's computer can read protects nothing.
    """
    path = Path(path)
    try:
        mode = path.stat().st_mode
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise UsageError(f"--token-file {path}: no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise UsageError(f"--token-file {path}: cannot read it ({exc})") from None
    if mode & (stat.S_IRWXG | stat.S_IRWXO):
        raise UsageError(f"--token-file {path} is accessible by group or others (mode {stat.filemode(mode)}); "
                         f"run: chmod 600 {path}")
    token = text.strip().splitlines()[0].strip() if text.strip() else ""
    if len(token) < MIN_TOKEN_CHARS:
        raise UsageError(f"--token-file {path}: the token must have at least {MIN_TOKEN_CHARS} characters "
                         "(make one with: openssl rand -hex 32)")
    return token


class BearerAuth:
    """Checks ``Authorization: Bearer <token>``; with no token configured every request passes."""

    def __init__(self, token: str | None):
        self._token = token.encode() if token else None

    @property
    def enabled(self) -> bool:
        return self._token is not None

    def allows(self, authorization_header: str | None) -> bool:
        if self._token is None:
            return True
        scheme, _, credentials = (authorization_header or "").partition(" ")
        if scheme.lower() != "bearer":
            return False
        # Constant-time comparison: response timing must not leak how much of a guess was right.
        return hmac.compare_digest(credentials.strip().encode(), self._token)


class TokenBucket:
    """``capacity`` requests at once, refilled at ``rate_per_s``; time from a monotonic clock."""

    def __init__(self, rate_per_s: float, capacity: int, clock=time.monotonic):
        self.rate_per_s = rate_per_s
        self.capacity = capacity
        self._clock = clock
        self._tokens = float(capacity)
        self._stamp = clock()

    def take(self) -> float:
        """Take one token; return 0 when granted, else the seconds until one will be there."""
        now = self._clock()
        self._tokens = min(self.capacity, self._tokens + (now - self._stamp) * self.rate_per_s)
        self._stamp = now
        if self._tokens >= 1.0:
            self._tokens -= 1.0
            return 0.0
        return (1.0 - self._tokens) / self.rate_per_s if self.rate_per_s > 0 else float("inf")

    def full(self) -> bool:
        now = self._clock()
        return self._tokens + (now - self._stamp) * self.rate_per_s >= self.capacity


class RateLimiter:
    """One :class:`TokenBucket` per client key (its address); idle buckets are forgotten.

    Full buckets are forgotten first (that gives no client more than a fresh bucket would);
    if a flood of addresses leaves none full, the oldest are forgotten, so memory stays bounded.
    """

    def __init__(self, rate_per_s: float, capacity: int, clock=time.monotonic, max_clients: int = 4096):
        self.rate_per_s = rate_per_s
        self.capacity = capacity
        self._clock = clock
        self._max_clients = max_clients
        self._buckets: dict[str, TokenBucket] = {}
        self._lock = threading.Lock()

    def check(self, client: str) -> float:
        """0 when ``client`` may go on, else seconds to wait (for ``Retry-After``)."""
        with self._lock:
            bucket = self._buckets.get(client)
            if bucket is None:
                if len(self._buckets) >= self._max_clients:
                    self._buckets = {k: b for k, b in self._buckets.items() if not b.full()}
                    for key in list(self._buckets)[: max(0, len(self._buckets) - self._max_clients // 2)]:
                        del self._buckets[key]  # dicts keep insertion order: these are the oldest
                bucket = self._buckets[client] = TokenBucket(self.rate_per_s, self.capacity, self._clock)
            return bucket.take()
