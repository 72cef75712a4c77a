"""The event hub: fan-out, replay after a reconnect, slow subscribers dropped, close ends streams."""

from __future__ import annotations

import pytest

from manigpt_bt.daemon.events import EventHub


def test_every_subscriber_gets_every_event_in_order():
    hub = EventHub()
    a, b = hub.subscribe(), hub.subscribe()
    for i in range(3):
        hub.publish("reply", {"n": i})
    for sub in (a, b):
        assert [sub.get(0.1).data["n"] for _ in range(3)] == [0, 1, 2]


def test_reconnect_with_last_event_id_replays_what_was_missed():
    hub = EventHub(replay=10)
    events = [hub.publish("turn", {"n": i}) for i in range(5)]
    sub = hub.subscribe(last_event_id=events[2].id)
    assert [sub.get(0.1).data["n"] for _ in range(2)] == [3, 4]
    assert sub.get(0.01) is None


def test_a_slow_subscriber_is_dropped_without_blocking_publishers():
    hub = EventHub(subscriber_queue=2)
    slow = hub.subscribe()
    for i in range(5):
        hub.publish("reply", {"n": i})
    assert slow.overflowed and hub.subscriber_count == 0
    # It keeps what it had, in order, then its stream ends; a reconnect replays the rest.
    received = [e.data["n"] for e in slow]
    assert received == sorted(received) and len(received) < 5
    with pytest.raises(StopIteration):
        slow.get(0.1)


def test_close_ends_streams_and_later_subscribers():
    hub = EventHub()
    sub = hub.subscribe()
    hub.close()
    assert list(sub) == []
    assert list(hub.subscribe()) == []


def test_sse_frame_format():
    event = EventHub().publish("reply", {"turn_id": 7})
    frame = event.to_sse().decode()
    assert frame.startswith(f"id: {event.id}\nevent: reply\ndata: {{")
    assert frame.endswith("\n\n") and '"turn_id": 7' in frame
