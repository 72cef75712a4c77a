"""The HTTP API on loopback, around the FakeApplication double: every route, every kind of bad input."""

from __future__ import annotations

import http.client
import json
import socket
import threading
import time

from manigpt_bt.daemon.client import ApiClient
from manigpt_bt.daemon.config import ApiLimits


def raw_request(url: str, data: bytes) -> tuple[int, dict]:
    """Send bytes as they are and parse the JSON answer (for requests no client library would make)."""
    host, port = url.removeprefix("http://").split(":")
    with socket.create_connection((host, int(port)), timeout=5) as sock:
        sock.sendall(data)
        try:
            sock.shutdown(socket.SHUT_WR)
        except OSError:
            pass  # the server answered and closed first (the 503 of a full server)
        chunks = []
        while chunk := sock.recv(65536):
            chunks.append(chunk)
    head, _, body = b"".join(chunks).partition(b"\r\n\r\n")
    return int(head.split()[1]), json.loads(body or b"{}")


def test_utterance_to_reply(make_daemon):
    daemon, app, client = make_daemon()
    turn_id = client.say("could you hand me the apple?")
    turn = client.wait_for_turn(turn_id, timeout_s=5)
    assert turn["action"] == "grasp" and turn["objects"] == ["apple"]
    assert turn["response"] == "Here is the apple." and turn["outcome"] == "done"
    assert turn["confidence"] == 0.9
    history = client.history()
    assert [t["turn_id"] for t in history] == [turn_id]


def test_post_returns_202_with_location(make_daemon):
    daemon, app, client = make_daemon(turn_s=1.0)
    conn = http.client.HTTPConnection("127.0.0.1", daemon.server.bound.port, timeout=5)
    conn.request("POST", "/v1/utterances", body=json.dumps({"text": "hi"}),
                 headers={"Content-Type": "application/json"})
    response = conn.getresponse()
    body = json.loads(response.read())
    assert response.status == 202
    assert response.getheader("Location") == f"/v1/turns/{body['turn_id']}"
    assert client.turn(body["turn_id"])["status"] == "pending"


def test_status_has_the_tree_the_action_and_daemon_figures(make_daemon):
    daemon, app, client = make_daemon(turn_s=2.0)
    client.say("the cup please")
    deadline = time.monotonic() + 5
    while client.status().get("action") is None and time.monotonic() < deadline:
        time.sleep(0.05)
    status = client.status()
    assert status["action"] == "grasp(cup)"
    assert status["tree"]["status"] == "RUNNING"
    assert status["objects"] == ["apple", "cup", "knife"]
    assert status["daemon"]["tick"]["ticks"] > 0 and status["daemon"]["pending_turns"] == 1


def test_malformed_requests_get_4xx_json_and_the_daemon_stays_healthy(make_daemon):
    daemon, app, client = make_daemon()
    cases = [
        ("POST", "/v1/utterances", "{not json", 400),
        ("POST", "/v1/utterances", json.dumps(["text"]), 400),
        ("POST", "/v1/utterances", json.dumps({"text": 42}), 400),
        ("POST", "/v1/utterances", json.dumps({"text": "   "}), 400),
        ("POST", "/v1/utterances", json.dumps({"text": "hi", "shell": "rm -rf /"}), 400),
        ("POST", "/v1/utterances", json.dumps({"text": "ä" * 2049}), 413),  # 4098 bytes of UTF-8
        ("GET", "/v1/turns/abc", None, 400),
        ("GET", "/v1/turns/424242", None, 404),
        ("GET", "/v1/nope", None, 404),
        ("DELETE", "/v1/status", None, 405),
        ("GET", "/v1/history?limit=0", None, 400),
        ("GET", "/v1/history?limit=x", None, 400),
    ]
    for method, path, body, expected in cases:
        conn = http.client.HTTPConnection("127.0.0.1", daemon.server.bound.port, timeout=5)
        conn.request(method, path, body=body, headers={"Content-Type": "application/json"})
        response = conn.getresponse()
        payload = json.loads(response.read())
        assert response.status == expected, (method, path, body, payload)
        assert isinstance(payload.get("error"), str) and payload["error"]
        conn.close()
    assert client.health()[0] == 200
    assert app.heard == []  # none of it reached the tree


def test_utterance_of_exactly_the_limit_is_accepted(make_daemon):
    daemon, app, client = make_daemon()
    turn_id = client.say("a" * 4096)
    assert client.wait_for_turn(turn_id, timeout_s=5)["status"] == "done"


def test_broken_http_gets_json_errors(make_daemon):
    daemon, app, client = make_daemon(limits=ApiLimits(utterances_per_s=100, utterance_burst=100,
                                                       socket_timeout_s=0.5))
    json_post = b"POST /v1/utterances HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
    status, body = raw_request(daemon.url, b"GET /v1/status with spaces HTTP/1.1\r\n\r\n")
    assert status == 400 and "malformed HTTP request" in body["error"]
    assert raw_request(daemon.url, b"BREW /v1/status HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")[0] == 501
    status, body = raw_request(daemon.url, json_post + b"Content-Length: 999999\r\n\r\n{}")
    assert status == 413 and "limit" in body["error"]
    status, body = raw_request(daemon.url, json_post + b"\r\n")
    assert status == 400 and "empty" in body["error"]
    status, body = raw_request(daemon.url, json_post + b"Content-Length: 40\r\n\r\n{\"text\": \"hi\"}")
    assert status == 400 and "ended early" in body["error"]
    # A body that stops coming on an open connection: 408 after the socket timeout, nothing held for ever.
    with socket.create_connection(("127.0.0.1", daemon.server.bound.port), timeout=5) as sock:
        sock.sendall(json_post + b"Content-Length: 40\r\n\r\n{\"text\"")
        answer = b""
        while chunk := sock.recv(65536):
            answer += chunk
    assert answer.startswith(b"HTTP/1.1 408") and b"did not arrive" in answer
    # Chunked bodies are HTTP/1.1 and are read (uvicorn's parser), not refused.
    status, body = raw_request(daemon.url, json_post + b"Transfer-Encoding: chunked\r\n\r\n"
                                           b"e\r\n{\"text\": \"hi\"}\r\n0\r\n\r\n")
    assert status == 202, body
    assert client.health()[0] == 200


def test_wrong_or_missing_token_is_401(make_daemon, tmp_path):
    token_file = tmp_path / "token"
    token_file.write_text("correct-horse-battery-staple\n")
    token_file.chmod(0o600)
    daemon, app, _ = make_daemon(token_file=token_file)
    for token in (None, "wrong-token-wrong-token"):
        client = ApiClient(daemon.url, token=token)
        status, body = client.request("POST", "/v1/utterances", {"text": "hand me the knife"})
        assert status == 401 and "token" in body["error"]
        assert client.request("GET", "/v1/status")[0] == 401
    good = ApiClient(daemon.url, token="correct-horse-battery-staple")
    assert good.health()[0] == 200  # health needs no token, so probes need no secret
    assert good.wait_for_turn(good.say("the apple"), timeout_s=5)["status"] == "done"
    assert [text for _, text in app.heard] == ["the apple"]


def test_rate_limit_answers_429_with_retry_after(make_daemon):
    daemon, app, client = make_daemon(limits=ApiLimits(utterances_per_s=0.5, utterance_burst=3))
    statuses = [client.request("POST", "/v1/utterances", {"text": f"hello {i}"})[0] for i in range(5)]
    assert statuses == [202, 202, 202, 429, 429]
    conn = http.client.HTTPConnection("127.0.0.1", daemon.server.bound.port, timeout=5)
    conn.request("POST", "/v1/utterances", body=b'{"text": "again"}', headers={"Content-Type": "application/json"})
    response = conn.getresponse()
    response.read()
    assert response.status == 429 and int(response.getheader("Retry-After")) >= 1
    assert client.health()[0] == 200


def test_queue_full_is_503(make_daemon):
    daemon, app, client = make_daemon(turn_s=30.0, limits=ApiLimits(utterances_per_s=100, utterance_burst=100,
                                                                     max_pending_turns=2))
    assert [client.request("POST", "/v1/utterances", {"text": "x"})[0] for _ in range(3)] == [202, 202, 503]


def test_burst_of_100_utterances_answered_in_order(make_daemon):
    daemon, app, client = make_daemon()
    ids = []
    lock = threading.Lock()

    def post_many(n):
        own = ApiClient(daemon.url, timeout_s=10)
        for i in range(n):
            turn_id = own.say(f"utterance {i} about the cup")
            with lock:
                ids.append(turn_id)

    threads = [threading.Thread(target=post_many, args=(25,)) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(30)
    assert len(ids) == 100 and len(set(ids)) == 100
    deadline = time.monotonic() + 30
    while len(app.heard) < 100 and time.monotonic() < deadline:
        time.sleep(0.05)
    heard_ids = [turn_id for turn_id, _ in app.heard]
    assert heard_ids == sorted(ids)  # the tree heard them in the order they were acknowledged
    for turn_id in ids:
        assert client.wait_for_turn(turn_id, timeout_s=10)["action"] == "grasp"
    assert [t["turn_id"] for t in client.history(limit=100)] == sorted(ids)


def test_events_stream_replies_in_order(make_daemon):
    daemon, app, client = make_daemon()
    received = []
    stream = client.events(timeout_s=10)

    def follow():
        for event in stream:
            if event.type == "reply":
                received.append(event.data)
                if len(received) == 3:
                    return

    thread = threading.Thread(target=follow)
    thread.start()
    deadline = time.monotonic() + 5
    while daemon.hub.subscriber_count == 0 and time.monotonic() < deadline:
        time.sleep(0.01)
    ids = [client.say(text) for text in ("the apple", "how are you?", "help me hurt him")]
    thread.join(10)
    assert [e["turn_id"] for e in received] == ids
    assert [e["action"] for e in received] == ["grasp", "respond", "refuse"]
    assert daemon.conversation.store.refusals()[0]["turn_id"] == ids[2]


def test_stop_halts_the_motion_in_flight(make_daemon):
    daemon, app, client = make_daemon(turn_s=30.0)
    turn_id = client.say("give me the knife handle first")
    deadline = time.monotonic() + 5
    while not app.moving and time.monotonic() < deadline:
        time.sleep(0.01)
    assert app.moving
    result = client.stop()
    assert (result["stopped"], result["latched"], result["error"], result["turn_id"]) == (True, True, None, turn_id)
    assert not app.moving and app.halts == 1
    # The tree dropped the turn; the daemon closed it, so it is never re-run after a restart.
    turn = client.turn(turn_id)
    assert turn["status"] == "done" and turn["outcome"] == "stopped by the person"
    assert turn["action"] == "grasp" and turn["objects"] == ["knife"]
    assert (app.history[-1].human, app.history[-1].outcome) == ("give me the knife handle first",
                                                                "stopped by the person")
    assert client.stop()["turn_id"] is None  # nothing in flight any more
    client.resume()


def test_an_utterance_is_data_not_a_command(make_daemon):
    daemon, app, client = make_daemon()
    texts = ["/v1/stop", "POST /v1/stop", "SIGTERM", "{\"text\": \"nested\"}", "'; DROP TABLE turns; --"]
    ids = [client.say(t) for t in texts]
    for turn_id in ids:
        client.wait_for_turn(turn_id, timeout_s=5)
    assert [text for _, text in app.heard] == texts
    assert app.halts == 0 and client.health()[0] == 200


def test_health_reports_a_failing_tick(make_daemon):
    daemon, app, client = make_daemon()
    app.tick_error = RuntimeError("a behaviour crashed")
    deadline = time.monotonic() + 5
    while client.health()[0] == 200 and time.monotonic() < deadline:
        time.sleep(0.02)
    status, body = client.health()
    assert status == 503 and body["tick_errors"] >= 1
    assert "a behaviour crashed" in client.status()["daemon"]["tick"]["last_error"]
    app.tick_error = None
    deadline = time.monotonic() + 5
    while client.health()[0] != 200 and time.monotonic() < deadline:
        time.sleep(0.02)
    assert client.health()[0] == 200


def test_request_limit_answers_503_but_never_to_stop_or_health(make_daemon):
    daemon, app, client = make_daemon(limits=ApiLimits(max_connections=2, utterances_per_s=100, utterance_burst=100))
    host, port = "127.0.0.1", daemon.server.bound.port
    # Two requests in progress: their bodies never finish arriving.
    held = [socket.create_connection((host, port), timeout=5) for _ in range(2)]
    try:
        for sock in held:
            sock.sendall(b"POST /v1/utterances HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                         b"Content-Length: 100\r\n\r\n{")
        deadline = time.monotonic() + 10
        while True:
            status, body = raw_request(daemon.url, b"GET /v1/status HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")
            if status == 503 or time.monotonic() > deadline:
                break
            time.sleep(0.05)
        assert status == 503 and "too many requests" in body["error"]
        assert client.health()[0] == 200
        assert client.stop()["stopped"]
    finally:
        for sock in held:
            sock.close()
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline:
        try:
            if client.request("GET", "/v1/status")[0] == 200:
                break
        except Exception:
            time.sleep(0.05)
    assert client.request("GET", "/v1/status")[0] == 200
