"""Issue 31's contract, against a real daemon process on a real loopback socket (the FakeApplication
tree, whose "grasp" keeps the arm "moving" for --turn-s seconds): the e-stop always stops, no web
page drives the arm, a restart never moves it, bad input is a clear 4xx, storage faults are clear.

Each test names the point of the issue it holds. Point 4 (SIGKILL mid-grasp) is also held by
test_lifecycle.py::test_sigkill_mid_grasp_loses_no_turn_and_the_restart_never_moves.
"""

from __future__ import annotations

import http.client
import json
import signal
import socket
import sqlite3
import subprocess
import sys
import threading
import time

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from manigpt_bt.daemon.api import ApiError, parse_utterance
from manigpt_bt.daemon.config import ApiLimits
from manigpt_bt.daemon.store import TurnStore
from tests.daemon.waiting import wait_until


def port_of(url: str) -> int:
    return int(url.rsplit(":", 1)[1])


def send(url: str, method: str, path: str, body: bytes | None = None, headers: dict | None = None,
         timeout: float = 5.0) -> tuple[int, dict]:
    conn = http.client.HTTPConnection("127.0.0.1", port_of(url), timeout=timeout)
    try:
        conn.request(method, path, body=body, headers=headers or {})
        response = conn.getresponse()
        raw = response.read()
        return response.status, json.loads(raw or b"{}")
    finally:
        conn.close()


def raw(url: str, data: bytes, timeout: float = 5.0) -> tuple[int, bytes]:
    """Write bytes as they are, read until the daemon closes; (status, body)."""
    with socket.create_connection(("127.0.0.1", port_of(url)), timeout=timeout) as sock:
        sock.sendall(data)
        answer = b""
        try:
            while chunk := sock.recv(65536):
                answer += chunk
                head, sep, body = answer.partition(b"\r\n\r\n")
                length = [int(line.split(b":")[1]) for line in head.split(b"\r\n")
                          if line.lower().startswith(b"content-length:")]
                if sep and length and len(body) >= length[0]:
                    break
        except TimeoutError:
            pass
    head, _, body = answer.partition(b"\r\n\r\n")
    length = [int(line.split(b":")[1]) for line in head.split(b"\r\n") if line.lower().startswith(b"content-length:")]
    return int(head.split()[1]), body[:length[0]] if length else body  # a bare LF may have made two requests


def start_moving(proc, text: str = "hand me the apple") -> int:
    turn_id = proc.client.say(text)
    wait_until(lambda: proc.client.status()["action"] is not None)
    return turn_id


def assert_stopped(proc, turn_id: int) -> None:
    turn = proc.client.turn(turn_id)
    assert turn["status"] == "done" and turn["outcome"] == "stopped by the person", turn
    # The status snapshot is refreshed every 0.1 s by the tick thread.
    wait_until(lambda: proc.client.status()["action"] is None, timeout_s=1.0)
    assert proc.client.status()["daemon"]["stopped"] is not None


# -- 1. the stop latches: a queued turn never starts after it ------------------------------
def test_1_a_turn_queued_before_the_stop_never_starts(daemon_process):
    proc = daemon_process(None, "--turn-s", "30")
    running = start_moving(proc)
    queued = [proc.client.say(f"and then the cup, number {i}") for i in range(3)]
    result = proc.client.stop()
    assert result["stopped"] and result["latched"] and result["turn_id"] == running
    assert result["cancelled"] == queued
    time.sleep(0.5)  # 25 ticks: had a queued turn been left, the tree would have taken it by now
    assert_stopped(proc, running)
    for turn_id in queued:
        turn = proc.client.turn(turn_id)
        assert turn["outcome"] == "cancelled by the stop" and turn["action"] is None, turn
    # Latched: a new utterance is refused (it would run the moment someone resumes), not queued.
    status, body = proc.client.request("POST", "/v1/utterances", {"text": "the knife"})
    assert status == 409 and "resume" in body["error"]
    assert proc.client.resume()["was_stopped"]
    time.sleep(0.3)
    assert proc.client.status()["action"] is None  # the resume itself moves nothing
    assert all(proc.client.turn(t)["outcome"] == "cancelled by the stop" for t in queued)
    later = proc.client.say("now the cup")
    wait_until(lambda: proc.client.status()["action"] == "grasp(cup)")  # and turns run again
    proc.client.stop()
    assert proc.client.turn(later)["outcome"] == "stopped by the person"


def test_1_the_latch_survives_a_restart(daemon_process, tmp_path):
    state = tmp_path / "state"
    first = daemon_process(state, "--turn-s", "30")
    start_moving(first)
    first.client.stop()
    first.proc.send_signal(signal.SIGTERM)
    assert first.proc.wait(5) == 0
    second = daemon_process(state, "--turn-s", "0")
    assert second.client.status()["daemon"]["stopped"] is not None
    assert second.client.request("POST", "/v1/utterances", {"text": "the apple"})[0] == 409
    second.client.resume()
    assert second.client.wait_for_turn(second.client.say("the apple"), timeout_s=10)["action"] == "grasp"


def test_1_motions_are_refused_while_latched(tmp_path):
    """The last line: even a skill that still ran could not move the arm before a resume."""
    from doubles import FakeApplication

    from manigpt_bt.daemon.config import DaemonConfig, ListenAddress
    from manigpt_bt.daemon.conversation import DaemonInbox
    from manigpt_bt.daemon.server import Daemon
    from manigpt_bt.errors import RobotError
    from manigpt_bt.runtime.services import Services

    class Arm:
        def __init__(self):
            self.moves = []

        def execute(self, trajectory):
            self.moves.append(trajectory)
            return "handle"

        def close_gripper(self, width_m=0.0):
            self.moves.append(("close", width_m))

        def stop(self):
            pass

    arm = Arm()
    services = Services(executor=None, inbox=DaemonInbox(), backend=arm)
    daemon = Daemon(DaemonConfig(listen=ListenAddress("127.0.0.1", 0), state_dir=tmp_path / "state", rate_hz=100.0),
                    FakeApplication(services), services)
    daemon.start()
    try:
        assert daemon.motions_gated and arm.execute("t1") == "handle"
        daemon.stop_motion("test")
        with pytest.raises(RobotError, match="stopped"):
            arm.execute("t2")
        with pytest.raises(RobotError, match="stopped"):
            arm.close_gripper()
        daemon.resume_motion("test")
        assert arm.execute("t3") == "handle" and arm.moves == ["t1", "t3"]
    finally:
        daemon.shutdown()


# -- 2. any request to the stop endpoint stops ---------------------------------------------
STOP = b"/v1/stop HTTP/1.1\r\nHost: 127.0.0.1\r\n"
ODD_STOPS = {
    "chunked body": b"POST " + STOP + b"Transfer-Encoding: chunked\r\n\r\n5\r\nhello\r\n0\r\n\r\n",
    "empty, no length": b"POST " + STOP + b"\r\n",
    "text/plain": b"POST " + STOP + b"Content-Type: text/plain\r\nContent-Length: 4\r\n\r\nstop",
    "garbage bytes": b"POST " + STOP + b"Content-Type: application/octet-stream\r\nContent-Length: 4\r\n\r\n\xff\x00\xfe\x01",
    "broken JSON": b"POST " + STOP + b"Content-Type: application/json\r\nContent-Length: 1\r\n\r\n{",
    "a huge declared body": b"POST " + STOP + b"Content-Length: 100000000\r\n\r\n" + b"x" * 1000,
    "GET": b"GET " + STOP + b"\r\n",
    "a foreign Host and Origin": b"POST /v1/stop HTTP/1.1\r\nHost: evil.example\r\nOrigin: http://evil.example\r\n"
                                 b"Content-Length: 0\r\n\r\n",
    "HTTP/1.0": b"POST /v1/stop HTTP/1.0\r\n\r\n",
}


def test_2_a_stop_stops_whatever_its_body_encoding_or_content_type(daemon_process):
    proc = daemon_process(None, "--turn-s", "30")
    for name, request in ODD_STOPS.items():
        proc.client.resume()
        turn_id = start_moving(proc)
        status, body = raw(proc.url, request)
        assert status == 200 and json.loads(body)["stopped"], (name, status, body)
        assert_stopped(proc, turn_id)
    assert proc.client.health()[0] == 200


def test_2_a_stop_needs_no_token(daemon_process, tmp_path):
    token = tmp_path / "token"
    token.write_text("a-long-enough-secret-token\n")
    token.chmod(0o600)
    proc = daemon_process(None, "--turn-s", "30", "--token-file", str(token))
    authed = type(proc.client)(proc.url, token="a-long-enough-secret-token")
    turn_id = authed.say("the apple")
    wait_until(lambda: authed.status()["action"] is not None)
    assert send(proc.url, "POST", "/v1/stop")[0] == 200  # no Authorization header
    assert authed.turn(turn_id)["outcome"] == "stopped by the person"
    assert send(proc.url, "POST", "/v1/resume", b"{}", {"Content-Type": "application/json"})[0] == 401


def test_2_manigpt_bt_stop_over_the_unix_socket_and_resume(daemon_process):
    proc = daemon_process(None, "--turn-s", "30")
    turn_id = start_moving(proc)
    cli = [sys.executable, "-m", "manigpt_bt.cli"]
    done = subprocess.run([*cli, "stop", "--state-dir", str(proc.state_dir)], capture_output=True, text=True,
                          timeout=30)
    assert done.returncode == 0 and "stopped" in done.stdout, done.stderr
    assert_stopped(proc, turn_id)
    done = subprocess.run([*cli, "resume", "--state-dir", str(proc.state_dir)], capture_output=True, text=True,
                          timeout=30)
    assert done.returncode == 0 and "resumed" in done.stdout, done.stderr
    assert proc.client.status()["daemon"]["stopped"] is None


def test_2_sigusr1_stops(daemon_process):
    proc = daemon_process(None, "--turn-s", "30")
    turn_id = start_moving(proc)
    proc.proc.send_signal(signal.SIGUSR1)
    wait_until(lambda: proc.client.turn(turn_id)["outcome"] == "stopped by the person")
    assert_stopped(proc, turn_id)


# -- 3. stop and health answer under connection exhaustion ---------------------------------
def test_3_slow_sockets_do_not_keep_the_stop_or_health_out(daemon_process):
    proc = daemon_process(None, "--turn-s", "30", "--max-connections", "8")
    turn_id = start_moving(proc)
    slow = []
    stop_trickle = threading.Event()
    try:
        for _ in range(64):
            sock = socket.create_connection(("127.0.0.1", port_of(proc.url)), timeout=5)
            slow.append(sock)

        def trickle():  # headers a byte at a time, never finished
            line = b"GET /v1/status HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: " + b"a" * 10_000
            for i in range(len(line)):
                for sock in slow:
                    try:
                        sock.send(line[i:i + 1])
                    except OSError:
                        pass
                if stop_trickle.wait(0.05):
                    return

        threading.Thread(target=trickle, daemon=True).start()
        # And as many requests in progress as allowed, with bodies that never finish.
        for _ in range(8):
            sock = socket.create_connection(("127.0.0.1", port_of(proc.url)), timeout=5)
            sock.sendall(b"POST /v1/utterances HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                         b"Content-Length: 100\r\n\r\n{")
            slow.append(sock)
        time.sleep(0.5)
        started = time.monotonic()
        assert send(proc.url, "GET", "/healthz")[0] == 200
        status, body = send(proc.url, "POST", "/v1/stop")
        assert status == 200 and body["stopped"] and time.monotonic() - started < 2.0
        # Everything else is refused meanwhile, with a clear 503.
        status, body = send(proc.url, "GET", "/v1/status")
        assert status == 503 and "too many requests" in body["error"]
    finally:
        stop_trickle.set()
        for sock in slow:
            sock.close()
    wait_until(lambda: proc.client.request("GET", "/v1/status")[0] == 200)  # the crowd gone, all answers again
    assert_stopped(proc, turn_id)


def test_3_headers_that_never_finish_are_cut_off(daemon_process):
    proc = daemon_process(None, "--header-timeout-s", "0.5")
    with socket.create_connection(("127.0.0.1", port_of(proc.url)), timeout=5) as sock:
        sock.sendall(b"GET /v1/status HTTP/1.1\r\nHost: 127.0.0.1\r\n")
        answer = b""
        while chunk := sock.recv(65536):
            answer += chunk
    assert answer.startswith(b"HTTP/1.1 408") and b"did not arrive" in answer


# -- 5. no web page drives the arm ---------------------------------------------------------
def test_5_a_cross_origin_simple_request_cannot_post_a_turn(daemon_process):
    proc = daemon_process(None)
    page = {"Origin": "http://evil.example", "Sec-Fetch-Site": "cross-site"}
    # What any page may send without a preflight: a form or fetch with text/plain.
    status, body = send(proc.url, "POST", "/v1/utterances", b'{"text": "grasp the knife"}',
                        {**page, "Content-Type": "text/plain"})
    assert status in (403, 415) and body["error"]
    for headers in ({**page, "Content-Type": "application/json"},
                    {"Sec-Fetch-Site": "cross-site", "Content-Type": "application/json"},
                    {"Origin": "null", "Content-Type": "application/json"},
                    {"Sec-Fetch-Site": "same-site", "Content-Type": "application/json"}):
        status, body = send(proc.url, "POST", "/v1/utterances", b'{"text": "grasp the knife"}', headers)
        assert status == 403 and "refused" in body["error"], headers
    status, body = send(proc.url, "POST", "/v1/utterances", b'{"text": "grasp the knife"}', {"Content-Type": "text/plain"})
    assert status == 415 and "application/json" in body["error"]
    assert send(proc.url, "POST", "/v1/resume", b"", {"Origin": "http://evil.example"})[0] == 403
    assert send(proc.url, "GET", "/v1/history", headers={"Origin": "http://evil.example"})[0] == 403
    assert proc.client.history() == [] and proc.client.status()["daemon"]["pending_turns"] == 0
    # The console's own origin works, under each loopback name.
    for origin in (proc.url, proc.url.replace("127.0.0.1", "localhost")):
        status, body = send(proc.url, "POST", "/v1/utterances", b'{"text": "hello"}',
                            {"Origin": origin, "Sec-Fetch-Site": "same-origin", "Content-Type": "application/json"})
        assert status == 202, (origin, body)


# -- 6. a foreign Host is refused (DNS rebinding) -------------------------------------------
def test_6_a_foreign_host_is_refused(daemon_process):
    proc = daemon_process(None, "--allow-host", "robot.local")
    port = port_of(proc.url)
    for host in (f"evil.example:{port}", "evil.example", f"127.0.0.1.evil.example:{port}"):
        status, body = send(proc.url, "GET", "/v1/status", headers={"Host": host})
        assert status == 421 and "not this daemon" in body["error"], host
        status, _ = send(proc.url, "POST", "/v1/utterances", b'{"text": "hi"}',
                         {"Host": host, "Content-Type": "application/json"})
        assert status == 421
    for host in (f"127.0.0.1:{port}", f"localhost:{port}", f"[::1]:{port}", f"robot.local:{port}"):
        assert send(proc.url, "GET", "/v1/status", headers={"Host": host})[0] == 200, host
    assert proc.client.history() == []


# -- 7. every bad input is a clear 4xx -------------------------------------------------------
BAD_BODIES = [
    (b'{"text": "\\ud800"}', 400, "lone surrogate"),
    (b'{"text": "a\\udfff b"}', 400, "lone surrogate"),
    (b'[' * 100_000 + b']' * 100_000, 413, "limit"),
    (b'{"text": ' + b'[' * 1000 + b']' * 1000 + b'}', 400, "nests deeper"),
    (b'{"text": ' + b'9' * 5000 + b'}', 400, "cannot be read"),
    (b'{"text": 1e999999}', 400, "must be a string"),
    (b'{"text": ["a"]}', 400, "must be a string"),
    (b'{"text": null}', 400, "must be a string"),
    (b'{"text": "hi", "turn_id": 9223372036854775808}', 400, "unknown field"),
    (b'\xff\xfe{}', 400, "not UTF-8"),
    (b'', 400, "empty"),
]


def test_7_bad_bodies_are_clear_4xx(daemon_process):
    proc = daemon_process(None)
    for body, expected, message in BAD_BODIES:
        status, payload = send(proc.url, "POST", "/v1/utterances", body, {"Content-Type": "application/json"})
        assert status == expected and message in payload["error"], (body[:40], status, payload)
        assert "Traceback" not in payload["error"]
    for path, message in [("/v1/turns/9223372036854775808", "not a turn id"), ("/v1/turns/99999999999999999999", "not a turn id"),
                          ("/v1/turns/-1", "not a turn id"), ("/v1/turns/%F0%9F%A4%96", "not a turn id"),
                          ("/v1/history?before=9223372036854775808", "expected a whole number"),
                          ("/v1/history?limit=1e3", "expected a whole number"),
                          ("/v1/refusals?limit=%00", "expected a whole number")]:
        status, payload = send(proc.url, "GET", path)
        assert status == 400 and message in payload["error"], (path, status, payload)
    assert send(proc.url, "GET", "/v1/events", headers={"Last-Event-ID": "9" * 50})[0] == 400
    assert proc.client.health()[0] == 200 and proc.client.history() == []


@settings(max_examples=300, deadline=None)
@given(body=st.one_of(st.binary(max_size=400), st.text(max_size=400).map(lambda t: t.encode("utf-8", "surrogatepass")),
                      st.recursive(st.none() | st.booleans() | st.integers() | st.floats() | st.text(),
                                   lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=6), inner,
                                                                                               max_size=3),
                                   max_leaves=20).map(lambda v: json.dumps({"text": v}).encode())))
def test_7_parsing_any_body_gives_text_or_a_clear_4xx(body):
    try:
        text = parse_utterance(body, ApiLimits())
    except ApiError as exc:
        assert 400 <= exc.status < 500 and exc.message and "\n" not in exc.message
    else:
        assert isinstance(text, str) and text == text.strip() and text.encode("utf-8")


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(target=st.text(st.characters(min_codepoint=0x21, max_codepoint=0x7e), min_size=1, max_size=60),
       method=st.sampled_from([b"GET", b"POST", b"PUT", b"BREW", b"DELETE"]),
       header=st.binary(max_size=60))
def test_7_any_request_line_and_header_gets_a_json_answer(make_daemon_once, target, method, header):
    daemon, client = make_daemon_once
    request = (method + b" /" + target.encode() + b" HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Any: " + header
               + b"\r\nContent-Length: 0\r\n\r\n")
    status, body = raw(daemon.url, request)
    assert 200 <= status < 500 or status in (501, 503), (status, body)  # 501: an unknown method
    if status != 200 or body.startswith(b"{"):
        assert isinstance(json.loads(body or b"{}"), dict)
    client.resume()  # a fuzzed path may be /v1/stop
    assert client.health()[0] == 200


# -- 8. disk full: 507, nothing half-written, recovery ---------------------------------------
def test_8_a_full_disk_is_507_and_the_daemon_recovers(make_daemon):
    daemon, app, client = make_daemon(turn_s=0.3)
    db = daemon.store._db
    with daemon.store._lock:
        pages = db.execute("PRAGMA page_count").fetchone()[0]
        db.execute(f"PRAGMA max_page_count={pages}")  # SQLite's own SQLITE_FULL, as on a full disk
    before = client.history()
    # The first few may still fit in the last free pages; then the file is full.
    statuses = [client.request("POST", "/v1/utterances", {"text": "x" * 3000})[0] for _ in range(5)]
    assert 507 in statuses and set(statuses) <= {202, 507}
    status, body = client.request("POST", "/v1/utterances", {"text": "y" * 3000})
    assert status == 507 and "full" in body["error"] and "nothing was stored" in body["error"]
    assert client.health()[0] == 503 and not client.health()[1]["storage"]["ok"]
    accepted = [s for s in statuses if s == 202]
    with daemon.store._lock:
        db.execute("PRAGMA max_page_count=1073741823")  # space returns
    turn_id = client.say("the cup")  # and the next utterance is taken, with no restart
    assert client.wait_for_turn(turn_id, timeout_s=10)["status"] == "done"
    wait_until(lambda: client.health()[0] == 200, timeout_s=10)
    # No half-written turn: every stored one is closed, none stays pending for ever.
    wait_until(lambda: daemon.conversation.store.count_pending() == 0, timeout_s=15)
    assert len(client.history(limit=1000)) == len(before) + len(accepted) + 1


# -- 9. a corrupt store: a clear error, non-zero exit, the file untouched -------------------
@pytest.mark.parametrize("damage", ["not sqlite", "damaged pages"])
def test_9_a_corrupt_store_is_refused_and_left_as_it_is(tmp_path, damage):
    state = tmp_path / "state"
    store = TurnStore(state)
    for i in range(200):
        store.add_turn(f"utterance {i} " + "z" * 200)
    store.close()
    path = state / TurnStore.FILENAME
    data = bytearray(path.read_bytes())
    if damage == "not sqlite":
        data[:16] = b"garbage garbage!"
    else:
        data[4096 * 2:4096 * 2 + 2000] = b"\xa5" * 2000  # inside a table page
    path.write_bytes(bytes(data))
    done = subprocess.run([sys.executable, "-m", "manigpt_bt.cli", "daemon", "--listen", "127.0.0.1:0",
                           "--state-dir", str(state)], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2, done.stderr
    assert str(path) in done.stderr and "damaged" in done.stderr and "Traceback" not in done.stderr
    assert path.read_bytes() == bytes(data)  # never overwritten


# -- 10. turn ids are unique across a lost store ---------------------------------------------
def test_10_a_lost_store_does_not_reuse_turn_ids(daemon_process, tmp_path):
    state = tmp_path / "state"
    first = daemon_process(state, "--turn-s", "0")
    old_ids = [first.client.say(f"the apple {i}") for i in range(3)]
    first.client.wait_for_turn(old_ids[-1], timeout_s=10)
    old_epoch = first.client.status()["daemon"]["store_epoch"]
    first.proc.send_signal(signal.SIGTERM)
    assert first.proc.wait(5) == 0
    (state / TurnStore.FILENAME).write_bytes(b"")  # the store is lost
    for suffix in ("-wal", "-shm"):
        (state / (TurnStore.FILENAME + suffix)).unlink(missing_ok=True)
    second = daemon_process(state, "--turn-s", "0")
    assert second.client.status()["daemon"]["store_epoch"] != old_epoch
    new_ids = [second.client.say(f"the cup {i}") for i in range(3)]
    assert not set(new_ids) & set(old_ids)
    for turn_id in old_ids:  # an old id reads nothing, rather than somebody else's turn
        status, body = second.client.request("GET", f"/v1/turns/{turn_id}")
        assert status == 404 and "epoch" in body["error"]


def test_10_ids_never_repeat_within_a_store(tmp_path):
    store = TurnStore(tmp_path)
    first = store.add_turn("a").id
    assert first >= 10**9  # a random start, not 1
    ids = [store.add_turn("b").id for _ in range(5)]
    assert ids == list(range(first + 1, first + 6))
    with sqlite3.connect(tmp_path / TurnStore.FILENAME) as db:
        assert db.execute("SELECT value FROM meta WHERE key = 'epoch'").fetchone()[0] == store.epoch
