"""The command line: refusals before anything loads, chat against a daemon, the API benchmark's measurement."""

from __future__ import annotations

import time

import pytest

from manigpt_bt.cli import main
from manigpt_bt.daemon.bench import LatencyFigures, measure


def test_daemon_refuses_a_non_loopback_listen_without_a_token(tmp_path, capsys):
    assert main(["daemon", "--listen", "0.0.0.0:8765", "--state-dir", str(tmp_path)]) == 2
    assert "--token-file" in capsys.readouterr().err
    assert not (tmp_path / "turns.sqlite3").exists()  # nothing was started


@pytest.mark.parametrize("argv, message", [
    (["--listen", "localhost"], "expected HOST:PORT"),
    (["--rate-hz", "0"], "--rate-hz"),
    (["--tree", "no/such/tree.yaml"], "no such file"),
    (["--listen", "0.0.0.0:1", "--token-file", "no/such/token"], "no such file"),
])
def test_daemon_argument_errors_are_messages_not_tracebacks(tmp_path, capsys, argv, message):
    assert main(["daemon", "--state-dir", str(tmp_path), *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_chat_with_messages_prints_each_reply(make_daemon, capsys):
    daemon, app, client = make_daemon()
    assert main(["chat", "--url", daemon.url, "-m", "the apple please", "-m", "how are you?"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "robot> Here is the apple.   [grasp(apple) 0.90]"
    assert out[1] == "robot> Happy to chat.   [respond() 0.60]"


def test_chat_reports_an_unreachable_daemon(capsys):
    assert main(["chat", "--url", "http://127.0.0.1:9", "-m", "hi"]) == 1
    assert "connection refused" in capsys.readouterr().err


def test_bench_measures_while_a_turn_runs(make_daemon):
    daemon, app, client = make_daemon(turn_s=30.0)
    result = measure(client, requests=30)
    assert result["turn_running_throughout"]
    for name in ("status", "utterance"):
        figures = result[name]
        assert figures["requests"] == 30
        assert 0 < figures["p50_ms"] <= figures["p95_ms"] <= figures["p99_ms"] <= figures["max_ms"]
    assert daemon.conversation.pending_count == 31  # the busy turn and every posted utterance, none lost


def test_nearest_rank_percentiles():
    figures = LatencyFigures.of([i / 1000 for i in range(1, 101)])  # 1 .. 100 ms
    assert (figures.p50_ms, figures.p95_ms, figures.p99_ms, figures.max_ms) == (50.0, 95.0, 99.0, 100.0)


def test_interactive_chat_shows_replies_and_runs_client_commands(make_daemon):
    import queue
    import subprocess
    import sys
    import threading

    daemon, app, client = make_daemon()
    proc = subprocess.Popen([sys.executable, "-m", "manigpt_bt.cli", "chat", "--url", daemon.url],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines: queue.Queue = queue.Queue()
    threading.Thread(target=lambda: [lines.put(line) for line in proc.stdout], daemon=True).start()

    def read_until(text: str, timeout_s: float = 15.0) -> str:
        seen = []
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            try:
                line = lines.get(timeout=0.1)
            except queue.Empty:
                continue
            seen.append(line)
            if text in line:
                return line
        raise AssertionError(f"{text!r} not in {seen}")

    try:
        read_until("connected to")
        deadline = time.monotonic() + 5
        while daemon.hub.subscriber_count == 0 and time.monotonic() < deadline:
            time.sleep(0.02)
        proc.stdin.write("the cup, please\n")
        proc.stdin.flush()
        assert "[grasp(cup) 0.90]" in read_until("robot> Here is the cup.")
        proc.stdin.write("//stop is just words\n")
        proc.stdin.flush()
        read_until("robot> Happy to chat.")  # heard as words: a stop now would drop it if still queued
        proc.stdin.write("/stop\n")
        proc.stdin.flush()
        read_until("[stopped]")
        proc.stdin.write("/resume\n")
        proc.stdin.flush()
        read_until("[resumed]")
        proc.stdin.write("/quit\n")
        proc.stdin.flush()
        assert proc.wait(10) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
    assert [text for _, text in app.heard] == ["the cup, please", "/stop is just words"]
    assert app.halts == 1


def test_bench_reports_why_its_daemon_did_not_start(tmp_path, capsys):
    assert main(["bench", "api", "--model", str(tmp_path / "no-model")]) == 1
    err = capsys.readouterr().err
    assert "did not start" in err and "no model at" in err and "Traceback" not in err
