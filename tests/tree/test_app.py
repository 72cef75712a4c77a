"""The runtime Application: ticks, snapshots, reload (validated first), halt, history."""

from __future__ import annotations

import threading

import pytest
from py_trees.common import Status
from tree_doubles import ManualExecutorDouble, ScriptedPolicyDouble, copy_trees, make_registry, make_services

from manigpt_bt.dialogue import Turn
from manigpt_bt.errors import TreeError, UsageError
from manigpt_bt.runtime.app import Application, build_services


class BackendDouble:
    scene_description = "a workshop"

    def __init__(self):
        self.stops = 0

    def stop(self):
        self.stops += 1


def make_app(tmp_path, *actions, **settings):
    policy = ScriptedPolicyDouble(*actions)
    executor = ManualExecutorDouble()
    services = make_services(policy, executor, labels=["apple", "cup"], **settings)
    services.backend = BackendDouble()
    events = []
    services.outbox.subscribe(events.append)
    app = Application(services, copy_trees(tmp_path), registry=make_registry())
    return app, policy, executor, events


def test_a_turn_through_the_application(tmp_path):
    app, policy, executor, events = make_app(tmp_path, "respond()")
    assert events[0] == {"type": "status", "event": "started", "tree": str(tmp_path / "manigpt.yaml")}
    assert app.tick() == Status.RUNNING  # waiting for the person
    app.services.inbox.put("what is on the table?", turn_id="t1")
    app.tick()
    executor.run_pending()
    app.tick()
    executor.run_pending()
    assert app.tick() == Status.SUCCESS
    assert policy.decide_calls[0].scene == "a workshop"  # seeded from the backend
    assert policy.decide_calls[0].objects == ["apple", "cup"]
    assert [(t.human, t.action) for t in app.history] == [("what is on the table?", "respond()")]
    assert [e["type"] for e in events] == ["status", "say", "reply"]


def test_snapshot_shows_every_node_the_action_and_the_objects(tmp_path):
    app, policy, executor, _ = make_app(tmp_path, "grasp(cup)")
    app.services.inbox.put("the cup please", turn_id=1)
    app.tick()
    executor.run_pending()
    app.tick()  # the grasp branch is running
    snap = app.snapshot()
    assert snap["action"] == "grasp(cup)"
    assert [o["label"] for o in snap["objects"]] == ["apple", "cup"]
    assert snap["scene"] == "a workshop" and snap["ticks"] == 2 and snap["turns"] == 0
    root = snap["tree"]
    assert (root["name"], root["type"], root["status"]) == ("Turn", "Sequence", "RUNNING")
    wait = root["children"][1]
    assert (wait["name"], wait["type"], wait["status"], wait["children"]) == (
        "Wait for the person", "wait_for_utterance", "SUCCESS", [])
    assert wait["feedback"] == "heard: 'the cup please'"
    assert snap["tip"] == "close_gripper"

    def count(node):
        return 1 + sum(count(c) for c in node["children"])

    assert count(root) == 49  # the safety guard after both decides


def test_history_restore_reaches_the_next_decision(tmp_path):
    app, policy, executor, _ = make_app(tmp_path, "grasp(cup)")
    earlier = [Turn("I am thirsty", "confirm(cup)", "Would you like the cup?")]
    app.restore_history(earlier)
    assert app.history == earlier
    app.services.inbox.put("yes", turn_id=2)
    app.tick()
    executor.run_pending()
    assert policy.decide_calls[0].history == earlier
    with pytest.raises(UsageError):
        app.restore_history(["not a turn"])


def test_reload_keeps_the_running_tree_when_the_new_one_is_invalid(tmp_path):
    app, policy, executor, events = make_app(tmp_path, "respond()")
    bad = tmp_path / "bad.yaml"
    bad.write_text("root:\n  behaviour: wait_for_utterence\n")
    old_root = app.tree.root
    with pytest.raises(TreeError, match="did you mean 'wait_for_utterance'"):
        app.reload(bad)
    assert app.tree.root is old_root and app.tree_path == tmp_path / "manigpt.yaml"
    app.services.inbox.put("hello", turn_id=1)
    app.tick()
    executor.run_pending()
    app.tick()
    executor.run_pending()
    assert app.tick() == Status.SUCCESS  # the old tree still runs its turn


def test_reload_switches_to_a_valid_tree(tmp_path):
    app, _, _, events = make_app(tmp_path)
    simple = tmp_path / "listen.yaml"
    simple.write_text("root:\n  name: Listen\n  behaviour: wait_for_utterance\n")
    app.reload(simple)
    assert app.snapshot()["tree"]["name"] == "Listen"
    assert events[-1]["event"] == "reloaded" and events[-1]["tree"] == str(simple)
    app.services.inbox.put("hi", turn_id=1)
    assert app.tick() == Status.SUCCESS


def test_halt_cancels_the_decision_and_stops_the_arm(tmp_path):
    app, policy, executor, events = make_app(tmp_path, "respond()")
    app.services.inbox.put("hello", turn_id=1)
    app.tick()
    (future, _, _), = executor.pending
    app.halt()
    assert future.cancelled()
    assert app.services.backend.stops == 1
    assert events[-1]["event"] == "halted"
    assert app.tick() == Status.RUNNING  # a fresh turn: waiting for the person again
    assert app.snapshot()["tip"] == "Wait for the person"


def test_run_ticks_at_the_rate_until_stopped(tmp_path):
    app, _, _, _ = make_app(tmp_path)
    stop = threading.Event()
    timer = threading.Timer(0.3, stop.set)
    timer.start()
    app.run(rate_hz=50, stop_event=stop)
    assert 5 <= app.ticks <= 20  # 50 Hz for 0.3 s ≈ 15 ticks
    with pytest.raises(UsageError, match="tick rate"):
        app.run(rate_hz=0, stop_event=stop)


def test_close_stops_the_tree(tmp_path):
    app, _, executor, _ = make_app(tmp_path, "respond()")
    app.services.inbox.put("hello", turn_id=1)
    app.tick()
    (future, _, _), = executor.pending
    app.close()
    assert future.cancelled()


def test_build_services_rejects_an_unknown_backend():
    with pytest.raises(UsageError, match="unknown backend 'mujoco'; backends: sim, kortex"):
        build_services(backend="mujoco")


def test_history_is_still_readable_after_close(tmp_path):
    app, _, _, _ = make_app(tmp_path)
    app.restore_history([Turn("hi", "respond()", "Hello!")])
    app.close()
    assert [t.human for t in app.history] == ["hi"]
    assert app.snapshot()["turns"] == 1
