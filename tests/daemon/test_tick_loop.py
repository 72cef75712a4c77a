"""The tick thread: holds its rate, survives failing ticks, counts overruns, reloads between ticks,
and is never held up by the store."""

from __future__ import annotations

import threading
import time

from doubles import FakeApplication

from manigpt_bt.daemon.tick_loop import TickLoop
from manigpt_bt.runtime.services import Services


class SlowTickAppDouble(FakeApplication):
    """Every tick takes ``tick_s``."""

    def __init__(self, services, tick_s: float):
        super().__init__(services)
        self.tick_s = tick_s

    def tick(self):
        time.sleep(self.tick_s)
        super().tick()


def test_holds_its_rate():
    app = FakeApplication(Services(executor=None))
    loop = TickLoop(app, rate_hz=50.0)
    loop.start()
    time.sleep(1.0)
    assert loop.stop(1.0)
    # 50 Hz for a second: never more (no bursts), and not much less unless the machine is busy.
    assert 25 <= loop.stats.ticks <= 52


def test_slow_ticks_are_counted_as_overruns_and_not_made_up_for():
    app = SlowTickAppDouble(Services(executor=None), tick_s=0.05)
    loop = TickLoop(app, rate_hz=100.0)
    loop.start()
    time.sleep(0.5)
    assert loop.stop(1.0)
    assert loop.stats.overruns == loop.stats.ticks and loop.stats.ticks <= 11
    assert loop.stats.max_tick_s >= 0.05


def test_a_failing_tick_is_counted_and_the_loop_goes_on():
    app = FakeApplication(Services(executor=None))
    app.tick_error = ValueError("boom")
    loop = TickLoop(app, rate_hz=100.0)
    loop.start()
    deadline = time.monotonic() + 5
    while loop.stats.consecutive_errors < 5:
        assert time.monotonic() < deadline
        time.sleep(0.02)
    assert loop.alive and "boom" in loop.stats.last_error
    app.tick_error = None
    while loop.stats.consecutive_errors:
        assert time.monotonic() < deadline
        time.sleep(0.02)
    assert loop.stop(1.0) and loop.stats.errors >= 5


def test_reloads_run_between_ticks_and_report_rejection(tmp_path):
    app = FakeApplication(Services(executor=None))
    loop = TickLoop(app, rate_hz=100.0)
    loop.start()
    good, bad = tmp_path / "good.yaml", tmp_path / "bad.yaml"
    good.write_text("root: fine\n")
    bad.write_text("invalid\n")
    rejected, accepted = loop.request_reload(bad), loop.request_reload(good)
    assert rejected.done.wait(2) and "not a valid tree" in rejected.error
    assert accepted.done.wait(2) and accepted.error is None
    assert app.reloads == [good]
    assert loop.stop(1.0)


def test_a_slow_store_does_not_hold_up_the_ticks(make_daemon):
    daemon, app, client = make_daemon()
    store = daemon.conversation.store
    real_finish = store.finish_turn
    release = threading.Event()

    def stuck_finish(*args, **kwargs):
        release.wait(5)  # a disk that takes its time with the fsync
        return real_finish(*args, **kwargs)

    store.finish_turn = stuck_finish
    turn_id = client.say("hello")
    time.sleep(0.2)  # the reply is given and waits on the store
    ticks = daemon.tick_loop.stats.ticks
    time.sleep(0.5)
    assert daemon.tick_loop.stats.ticks - ticks >= 10  # ticking went on meanwhile (100 Hz when not starved)
    assert client.turn(turn_id)["status"] == "pending"
    release.set()
    assert client.wait_for_turn(turn_id, timeout_s=5)["status"] == "done"
