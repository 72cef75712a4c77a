"""Listen addresses and the daemon settings that must refuse to start."""

from __future__ import annotations

import pytest

from manigpt_bt.daemon.config import DaemonConfig, ListenAddress
from manigpt_bt.errors import UsageError


@pytest.mark.parametrize("text, host, port", [
    ("127.0.0.1:8765", "127.0.0.1", 8765),
    ("localhost:0", "localhost", 0),
    ("[::1]:9000", "::1", 9000),
    ("0.0.0.0:80", "0.0.0.0", 80),
])
def test_parse_listen(text, host, port):
    assert ListenAddress.parse(text) == ListenAddress(host, port)


@pytest.mark.parametrize("text, message", [
    ("8765", "expected HOST:PORT"),
    ("127.0.0.1:http", "not a number"),
    ("127.0.0.1:70000", "outside"),
    ("[::1:80", "missing"),
])
def test_parse_listen_errors(text, message):
    with pytest.raises(UsageError, match=message):
        ListenAddress.parse(text)


def test_loopback_detection():
    assert ListenAddress("127.0.0.1", 1).is_loopback()
    assert ListenAddress("::1", 1).is_loopback()
    assert ListenAddress("localhost", 1).is_loopback()
    assert not ListenAddress("0.0.0.0", 1).is_loopback()
    assert not ListenAddress("192.168.1.20", 1).is_loopback()


def test_non_loopback_without_token_is_refused(tmp_path):
    with pytest.raises(UsageError, match="--token-file"):
        DaemonConfig(listen=ListenAddress("0.0.0.0", 8765), state_dir=tmp_path).validate()
    DaemonConfig(listen=ListenAddress("0.0.0.0", 8765), state_dir=tmp_path, token_file=tmp_path / "t").validate()


def test_rate_out_of_range_is_refused(tmp_path):
    with pytest.raises(UsageError, match="--rate-hz"):
        DaemonConfig(rate_hz=0.0, state_dir=tmp_path).validate()
