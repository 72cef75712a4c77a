"""Bearer tokens, token files and the per-client rate limiter."""

from __future__ import annotations

import pytest

from manigpt_bt.daemon.auth import BearerAuth, RateLimiter, TokenBucket, load_token
from manigpt_bt.errors import UsageError


class FakeClock:
    """A clock the test advances by hand (s)."""

    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


def test_bearer_auth_accepts_only_the_token():
    auth = BearerAuth("s3cret-token-0123456789")
    assert auth.allows("Bearer s3cret-token-0123456789")
    assert auth.allows("bearer s3cret-token-0123456789")
    assert not auth.allows("Bearer wrong")
    assert not auth.allows("Basic s3cret-token-0123456789")
    assert not auth.allows(None)
    assert BearerAuth(None).allows(None)


def test_token_file_must_be_private_and_long_enough(tmp_path):
    path = tmp_path / "token"
    path.write_text("0123456789abcdef0123\n")
    path.chmod(0o644)
    with pytest.raises(UsageError, match="chmod 600"):
        load_token(path)
    path.chmod(0o600)
    assert load_token(path) == "0123456789abcdef0123"
    path.write_text("short\n")
    with pytest.raises(UsageError, match="at least 16"):
        load_token(path)
    with pytest.raises(UsageError, match="no such file"):
        load_token(tmp_path / "missing")


def test_token_bucket_allows_a_burst_then_the_rate():
    clock = FakeClock()
    bucket = TokenBucket(rate_per_s=2.0, capacity=3, clock=clock)
    assert [bucket.take() for _ in range(3)] == [0.0, 0.0, 0.0]
    wait = bucket.take()
    assert wait == pytest.approx(0.5)
    clock.now += 0.5
    assert bucket.take() == 0.0
    clock.now += 100
    assert bucket.full()


def test_rate_limiter_keeps_clients_apart_and_bounds_memory():
    clock = FakeClock()
    limiter = RateLimiter(rate_per_s=1.0, capacity=1, clock=clock, max_clients=4)
    assert limiter.check("10.0.0.1") == 0.0
    assert limiter.check("10.0.0.1") > 0.0
    assert limiter.check("10.0.0.2") == 0.0  # another client has its own bucket
    clock.now += 10
    for i in range(20):
        assert limiter.check(f"10.0.1.{i}") == 0.0
    assert len(limiter._buckets) <= 5
