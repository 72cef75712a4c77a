"""Signals, restarts and crashes: SIGTERM stops within 2 s, SIGKILL loses no acknowledged turn,
a restart resumes the conversation, SIGHUP reloads the tree only when it is valid."""

from __future__ import annotations

import json
import signal
import time

import pytest

from manigpt_bt.errors import DaemonError
from tests.daemon.waiting import wait_until


def log_lines(stderr: bytes) -> list[dict]:
    return [json.loads(line) for line in stderr.decode().splitlines() if line.startswith("{")]


def test_sigterm_during_a_motion_halts_and_exits_0_within_2_s(daemon_process):
    proc = daemon_process(None, "--turn-s", "30")
    turn_id = proc.client.say("hand me the apple")
    wait_until(lambda: proc.client.status()["action"] == "grasp(apple)")
    sent = time.monotonic()
    proc.proc.send_signal(signal.SIGTERM)
    rc = proc.proc.wait(5)
    elapsed = time.monotonic() - sent
    _, stderr = proc.proc.communicate()
    assert rc == 0 and elapsed < 2.0, (rc, elapsed, stderr[-2000:])
    events = [line.get("event") for line in log_lines(stderr)]
    assert "stopping" in events and "stopped" in events
    # The turn cut short is closed as interrupted: after a restart it is shown, never run.
    again = daemon_process(proc.state_dir, "--turn-s", "0")
    turn = again.client.turn(turn_id)
    assert turn["status"] == "interrupted" and turn["outcome"] == "interrupted" and turn["action"] is None
    time.sleep(0.3)
    assert again.client.status()["daemon"]["pending_turns"] == 0


def test_sigkill_mid_grasp_loses_no_turn_and_the_restart_never_moves(daemon_process, tmp_path):
    state = tmp_path / "state"
    first = daemon_process(state, "--turn-s", "30")
    ids = [first.client.say(f"the cup, number {i}") for i in range(5)]
    wait_until(lambda: first.client.status()["action"] == "grasp(cup)")  # the first one is moving the arm
    first.proc.kill()  # SIGKILL: no handler, no cleanup
    first.proc.wait(5)
    second = daemon_process(state, "--turn-s", "0")
    for turn_id in ids:  # every acknowledged turn is there, and marked: running or queued, none re-run
        turn = second.client.turn(turn_id)
        assert turn["status"] == "interrupted" and "did not do it" in turn["response"], turn
    time.sleep(0.5)  # ticks at 50 Hz: had anything been queued, the tree would have taken it
    status = second.client.status()
    assert status["action"] is None and status["daemon"]["pending_turns"] == 0
    assert [t["turn_id"] for t in second.client.history()] == ids  # closed, in order
    later = second.client.say("the apple, now")  # the robot works as before for new turns
    assert second.client.wait_for_turn(later, timeout_s=10)["action"] == "grasp"
    second.proc.send_signal(signal.SIGTERM)
    assert second.proc.wait(5) == 0


def test_restart_resumes_the_conversation(make_daemon, tmp_path):
    state = tmp_path / "state"
    daemon, app, client = make_daemon(state_dir=state)
    for text in ("hello there", "the apple please"):
        client.wait_for_turn(client.say(text), timeout_s=5)
    daemon.shutdown()
    daemon2, app2, client2 = make_daemon(state_dir=state)
    assert [(t.human, t.action) for t in app2.history] == [("hello there", "respond()"),
                                                           ("the apple please", "grasp(apple)")]
    assert app2.history[1].ai == "Here is the apple."
    later = client2.say("thanks")
    assert later > 2  # turn ids are never reused
    client2.wait_for_turn(later, timeout_s=5)
    assert len(client2.history()) == 3


def test_pending_turns_of_a_previous_run_are_interrupted_not_run(make_daemon, tmp_path):
    from manigpt_bt.daemon.store import TurnStore

    state = tmp_path / "state"
    store = TurnStore(state)
    old = store.add_turn("pass me the knife", received_at=time.time() - 3600)
    fresh = store.add_turn("pass me the cup")
    store.close()
    daemon, app, client = make_daemon(state_dir=state)
    for turn_id in (old.id, fresh.id):
        assert client.turn(turn_id)["status"] == "interrupted"
    time.sleep(0.2)
    assert app.heard == []  # neither reached the tree
    assert all(t.outcome != "interrupted" for t in app.history)  # nor its history: nobody heard those


def test_sighup_reloads_a_valid_tree_and_keeps_the_running_one_otherwise(daemon_process, tmp_path):
    tree = tmp_path / "tree.yaml"
    tree.write_text("root: ok\n")
    proc = daemon_process(None, "--tree", str(tree))
    tree.write_text("invalid tree\n")
    proc.proc.send_signal(signal.SIGHUP)
    wait_until(lambda: proc.client.status()["rejected_reloads"] == 1)
    tree.write_text("root: better\n")
    proc.proc.send_signal(signal.SIGHUP)
    wait_until(lambda: proc.client.status()["reloads"] == 1)
    assert proc.client.wait_for_turn(proc.client.say("still talking?"), timeout_s=5)["status"] == "done"
    proc.proc.send_signal(signal.SIGTERM)
    assert proc.proc.wait(5) == 0
    events = [line for line in log_lines(proc.proc.communicate()[1]) if line.get("event", "").startswith("reload")]
    assert [e["event"] for e in events] == ["reload_requested", "reload_rejected", "reload_requested", "reloaded"]
    assert "not a valid tree" in events[1]["error"]


def test_a_second_daemon_on_the_same_state_dir_is_refused(make_daemon, tmp_path):
    make_daemon(state_dir=tmp_path / "state")
    with pytest.raises(DaemonError, match="already uses the state directory"):
        make_daemon(state_dir=tmp_path / "state")


def test_a_busy_port_is_a_clear_error(make_daemon, tmp_path):
    from manigpt_bt.daemon.config import ListenAddress

    daemon, _, _ = make_daemon(state_dir=tmp_path / "a")
    with pytest.raises(DaemonError, match="cannot listen on"):
        make_daemon(state_dir=tmp_path / "b", listen=ListenAddress("127.0.0.1", daemon.server.bound.port))


def test_an_unusable_state_dir_is_a_clear_error(make_daemon, tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a directory")
    with pytest.raises(DaemonError, match="cannot use the state directory"):
        make_daemon(state_dir=blocker / "state")


def test_a_wedged_tick_does_not_keep_the_arm_moving_or_block_shutdown(tmp_path):
    from doubles import StopCountingBackendDouble, WedgedApplication

    from manigpt_bt.daemon.config import ApiLimits, DaemonConfig, ListenAddress
    from manigpt_bt.daemon.conversation import DaemonInbox
    from manigpt_bt.daemon.server import Daemon
    from manigpt_bt.runtime.services import Services

    backend = StopCountingBackendDouble()
    services = Services(executor=None, inbox=DaemonInbox(), backend=backend)
    app = WedgedApplication(services)
    daemon = Daemon(DaemonConfig(listen=ListenAddress("127.0.0.1", 0), state_dir=tmp_path / "s", rate_hz=100.0,
                                 limits=ApiLimits(utterances_per_s=100, utterance_burst=100)), app, services)
    daemon.start()
    try:
        app.wedge.set()
        time.sleep(0.1)
        started = time.monotonic()
        result = daemon.stop_motion(source="test")
        assert time.monotonic() - started < 2.0
        assert not result["stopped"] and "did not return" in result["error"]
        assert backend.stops == 1  # the arm was stopped directly, without waiting for the tree
        started = time.monotonic()
        daemon.shutdown()
        assert time.monotonic() - started < 2.0 and backend.stops == 2
    finally:
        app.release.set()
        daemon.shutdown()
