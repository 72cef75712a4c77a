""""Which one?" as a dialogue in the tree, in simulation, with the shipped model.

Two mugs alike but for their colour lie on the table ("tea table" scene). "Hand me a mug" must
be answered by asking which one (respond, naming both); the answer "the blue one" — read with the
question in the history on the blackboard — must grasp the blue mug and hand it over.
"""

from __future__ import annotations

import time

import pytest

from manigpt_bt.model import DEFAULT_MODEL_DIR
from manigpt_bt.runtime.app import Application, build_services, close_services

pytestmark = pytest.mark.skipif(not (DEFAULT_MODEL_DIR / "config.json").is_file(),
                                reason=f"no shipped model at {DEFAULT_MODEL_DIR}")


def reply_to(app: Application, events: list[dict], text: str, turn_id: int, timeout_s: float = 120.0) -> dict:
    app.services.inbox.put(text, turn_id=turn_id)
    deadline = time.monotonic() + timeout_s
    while True:
        done = [e for e in events if e["type"] == "reply" and e.get("turn_id") == turn_id]
        if done:
            return done[-1]
        assert time.monotonic() < deadline, f"no reply to {text!r} within {timeout_s} s"
        app.tick()
        time.sleep(0.002)


@pytest.fixture
def tea_table():
    services = build_services(backend="sim", scene="tea table", seed=0, real_time_factor=0.0)
    events: list[dict] = []
    services.outbox.subscribe(events.append)
    app = Application(services)
    try:
        yield app, events
    finally:
        app.close()
        close_services(services)


def test_asks_which_mug_then_hands_over_the_blue_one(tea_table):
    app, events = tea_table
    first = reply_to(app, events, "hand me a mug, please", 1)
    assert first["action"] == "respond", first
    assert set(first["objects"]) == {"red mug", "blue mug"}
    assert "red mug" in first["response"] and "blue mug" in first["response"]
    second = reply_to(app, events, "the blue one", 2)
    assert (second["action"], second["objects"]) == ("grasp", ["blue mug"]), second
    assert second["outcome"] == "done", second
    assert [t.action for t in app.history] == ["respond(red mug, blue mug)", "grasp(blue mug)"] or \
        [t.action for t in app.history] == ["respond(blue mug, red mug)", "grasp(blue mug)"]
