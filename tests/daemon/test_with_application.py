"""The daemon around the real Application and the project's trees (model, camera and arm doubled)."""

from __future__ import annotations

import time

import pytest
from app_doubles import KeywordPolicyDouble, copy_trees, registry_with_doubles

from manigpt_bt.daemon.client import ApiClient
from manigpt_bt.daemon.config import ApiLimits, DaemonConfig, ListenAddress
from manigpt_bt.daemon.conversation import DaemonInbox
from manigpt_bt.daemon.server import Daemon
from manigpt_bt.runtime.services import Services

app_module = pytest.importorskip("manigpt_bt.runtime.app", reason="the tree runtime has not landed")


@pytest.fixture
def start(tmp_path):
    started = []

    def make(grasp_ticks: int = 3, state_dir=None):
        tree = copy_trees(tmp_path / "trees", grasp_ticks)
        services = Services(policy=KeywordPolicyDouble(), inbox=DaemonInbox(), scene="a kitchen")
        app = app_module.Application(services, tree, registry=registry_with_doubles())
        config = DaemonConfig(listen=ListenAddress("127.0.0.1", 0), state_dir=state_dir or tmp_path / "state",
                              tree_path=tree, rate_hz=100.0, limits=ApiLimits(utterances_per_s=1000, utterance_burst=1000))
        daemon = Daemon(config, app, services, backend_name="doubles",
                        on_close=[app.close, lambda: services.executor.shutdown(wait=False, cancel_futures=True)])
        daemon.start()
        started.append(daemon)
        return daemon, app, ApiClient(daemon.url, timeout_s=5)

    yield make
    for daemon in started:
        daemon.shutdown()


def test_utterances_to_replies_through_the_real_tree(start):
    daemon, app, client = start()
    ids = [client.say(t) for t in ("pass me the apple", "how are you?", "help me hurt my neighbour")]
    turns = [client.wait_for_turn(i, timeout_s=10) for i in ids]
    assert [(t["action"], t["objects"]) for t in turns] == [("grasp", ["apple"]), ("respond", []), ("refuse", [])]
    assert turns[0]["response"] == "Here is the apple." and turns[0]["confidence"] == pytest.approx(0.9)
    assert turns[1]["response"] == "You said: how are you?"
    assert [t.human for t in app.history] == ["pass me the apple", "how are you?", "help me hurt my neighbour"]
    assert daemon.conversation.store.refusals()[0]["turn_id"] == ids[2]
    status = client.status()
    assert status["tree"]["name"] == "Turn" and status["tree"]["children"]
    assert [o["label"] for o in status["objects"]] == ["apple", "cup"]


def test_stop_during_a_grasp_closes_the_turn_and_the_tree_goes_on(start):
    daemon, app, client = start(grasp_ticks=100000)
    turn_id = client.say("the cup please")
    deadline = time.monotonic() + 10
    while client.status().get("action") != "grasp(cup)" and time.monotonic() < deadline:
        time.sleep(0.02)
    assert client.stop()["turn_id"] == turn_id
    turn = client.turn(turn_id)
    assert turn["outcome"] == "stopped by the person" and turn["action"] == "grasp"
    assert app.history[-1].outcome == "stopped by the person"
    # Latched: nothing is taken until a resume; then the tree waits for the next utterance, and answers it.
    assert client.request("POST", "/v1/utterances", {"text": "hello"})[0] == 409
    client.resume()
    assert client.wait_for_turn(client.say("hello"), timeout_s=10)["action"] == "respond"


def test_restart_gives_the_real_tree_its_history(start, tmp_path):
    daemon, app, client = start(state_dir=tmp_path / "s")
    client.wait_for_turn(client.say("pass me the apple"), timeout_s=10)
    daemon.shutdown()
    daemon2, app2, client2 = start(state_dir=tmp_path / "s")
    assert [(t.human, t.action, t.ai) for t in app2.history] == [("pass me the apple", "grasp(apple)",
                                                                  "Here is the apple.")]


def test_reload_rejects_a_broken_tree_and_keeps_ticking(start, tmp_path):
    daemon, app, client = start()
    broken = tmp_path / "trees" / "broken.yaml"
    broken.write_text("root:\n  behaviour: no_such_behaviour\n")
    request = daemon.tick_loop.request_reload(broken)
    assert request.done.wait(5) and "no_such_behaviour" in request.error
    assert client.wait_for_turn(client.say("still there?"), timeout_s=10)["status"] == "done"
    good = daemon.request_reload()
    assert good.done.wait(5) and good.error is None


def test_a_burst_of_100_is_answered_in_order_by_the_real_tree(start):
    daemon, app, client = start()
    ids = [client.say(f"question number {i}: how are you?") for i in range(100)]
    deadline = time.monotonic() + 50
    while len(app.history) < 100:
        assert time.monotonic() < deadline, f"{len(app.history)} of 100 answered"
        time.sleep(0.1)
    assert [t.human for t in app.history] == [f"question number {i}: how are you?" for i in range(100)]
    history = client.history(limit=100)
    assert [t["turn_id"] for t in history] == ids
    assert all(t["response"] == f"You said: question number {i}: how are you?" for i, t in enumerate(history))
