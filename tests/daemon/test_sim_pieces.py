"""The daemon around the real robot pieces — pybullet arm, sim detector, IK and planning, the
project's trees — with only the model doubled: an utterance becomes a grasp that moves the arm
and a reply; shutting down during a motion halts the arm and takes well under 2 s."""

from __future__ import annotations

import time

import numpy as np
import pytest
from app_doubles import KeywordPolicyDouble

from manigpt_bt.daemon.client import ApiClient
from manigpt_bt.daemon.config import ApiLimits, DaemonConfig, ListenAddress
from manigpt_bt.daemon.conversation import DaemonInbox
from manigpt_bt.daemon.server import Daemon
from manigpt_bt.runtime.services import Services

app_module = pytest.importorskip("manigpt_bt.runtime.app", reason="the tree runtime has not landed")
facade = pytest.importorskip("manigpt_bt.motion.facade", reason="the motion facade has not landed")
sim_detector = pytest.importorskip("manigpt_bt.perception.sim_detector", reason="the sim detector has not landed")


@pytest.fixture
def sim_daemon(tmp_path):
    from manigpt_bt.robot.config import load_robot_config
    from manigpt_bt.robot.pybullet_backend import PyBulletBackend

    robot = load_robot_config()
    sim = PyBulletBackend(robot, "kitchen", 0, real_time_factor=0.0)  # as fast as it can step
    services = Services(backend=sim, policy=KeywordPolicyDouble(), detector=sim_detector.SimDetector(sim),
                        robot=robot, motion=facade.Motion(robot, sim), scene=sim.scene_description,
                        inbox=DaemonInbox())
    app = app_module.Application(services)
    config = DaemonConfig(listen=ListenAddress("127.0.0.1", 0), state_dir=tmp_path / "state", rate_hz=30.0,
                          limits=ApiLimits(utterances_per_s=100, utterance_burst=100))
    daemon = Daemon(config, app, services, backend_name="sim",
                    on_close=[app.close, lambda: services.executor.shutdown(wait=False, cancel_futures=True),
                              sim.close])
    daemon.start()
    try:
        yield daemon, sim, ApiClient(daemon.url, timeout_s=10)
    finally:
        daemon.shutdown()


def test_grasp_request_moves_the_arm_and_gets_a_reply_then_shutdown_mid_motion(sim_daemon):
    daemon, sim, client = sim_daemon
    label = sim.scene_labels()[0]
    q_home = sim.joint_positions()
    # Record every trajectory the daemon sends to the arm: sampling the arm's state over HTTP can miss a
    # whole motion on a loaded machine (as fast as possible, a grasp takes about a second of wall time).
    executed: list = []
    real_execute = sim.execute

    def recording_execute(trajectory):
        handle = real_execute(trajectory)
        executed.append((trajectory, handle))
        return handle

    sim.execute = recording_execute
    turn_id = client.say(f"could you please hand me the {label}?")
    deadline = time.monotonic() + 45
    while client.turn(turn_id)["status"] != "done":
        assert time.monotonic() < deadline, client.status()
        time.sleep(0.02)
    turn = client.turn(turn_id)
    assert (turn["action"], turn["objects"], turn["outcome"]) == ("grasp", [label], "done"), turn
    assert turn["response"] == f"Here is the {label}."
    assert [t["turn_id"] for t in client.history()] == [turn_id]
    # The arm really went to the object: trajectories ran to their end, far from home, and the object left
    # the table (the simulated person took it).
    assert executed and all(handle.done() and handle.error is None for _, handle in executed), executed
    farthest_rad = max(float(np.max(np.abs(t.positions - q_home))) for t, _ in executed)
    assert farthest_rad > 0.2
    assert label not in sim.scene_labels()

    # A second grasp, in real time so that the motion lasts seconds; shut down while the arm moves.
    sim.real_time_factor = 1.0
    first_motions = len(executed)
    second = client.say(f"and now the {sim.scene_labels()[1]}, please")
    deadline = time.monotonic() + 30
    while len(executed) == first_motions:
        assert time.monotonic() < deadline and client.turn(second)["status"] == "pending", str(client.turn(second))
        time.sleep(0.002)
    _, running = executed[-1]
    assert not running.done()
    started = time.monotonic()
    daemon.shutdown()
    assert time.monotonic() - started < 2.0
    assert running.done() and running.error is not None  # halted mid-motion, not run to its end
    # Not answered, and never run again: a restart must not move the arm by itself.
    from manigpt_bt.daemon.store import TurnStore

    assert TurnStore(daemon.config.state_dir).get(second).to_api()["status"] == "interrupted"
