"""The Application on the pybullet simulator with the real perceive skill (slow: the arm moves).

The model is a scripted double, so this runs without weights; what it checks is the wiring of
services, the real robot skills and the dialogue skills in the project's trees.
"""

from __future__ import annotations

import time

import pytest
from tree_doubles import GRASP_IDS, TREES, ScriptedPolicyDouble, copy_trees

from manigpt_bt.runtime.app import Application
from manigpt_bt.runtime.services import Services
from manigpt_bt.tree.registry import default_registry

pytestmark = pytest.mark.slow


@pytest.fixture
def sim():
    from manigpt_bt.robot.config import load_robot_config
    from manigpt_bt.robot.pybullet_backend import PyBulletBackend

    robot = load_robot_config()
    with PyBulletBackend(robot, "kitchen", seed=0) as backend:
        yield robot, backend


def sim_services(robot, backend, policy):
    from manigpt_bt.perception.sim_detector import SimDetector

    services = Services(backend=backend, policy=policy, detector=SimDetector(backend), robot=robot,
                        scene=backend.scene_description)
    try:
        from manigpt_bt.motion.facade import Motion

        services.motion = Motion(robot, backend)
    except ImportError:  # the grasp steps are not exercised without it
        pass
    return services


def run_until_reply(app, events, timeout_s=60.0):
    deadline = time.monotonic() + timeout_s
    while not any(e["type"] == "reply" for e in events):
        assert time.monotonic() < deadline, f"no reply within {timeout_s} s; tip: {app.snapshot()['tip']}"
        app.tick()
        time.sleep(0.005)
    return next(e for e in events if e["type"] == "reply")


def test_a_respond_turn_on_the_simulator(sim, tmp_path):
    robot, backend = sim
    policy = ScriptedPolicyDouble("respond()")
    services = sim_services(robot, backend, policy)
    events = []
    services.outbox.subscribe(events.append)
    registry = default_registry()
    # The real grasp subtree is not needed for respond(); the stand-in keeps the tree loadable
    # when the motion skills are absent.
    if all(i in registry for i in GRASP_IDS) and (TREES / "grasp.yaml").is_file():
        tree = TREES / "manigpt.yaml"
    else:
        tree = copy_trees(tmp_path)
        (tmp_path / "grasp.yaml").write_text("root:\n  behaviour: say\n")
    app = Application(services, tree, registry=registry)
    try:
        services.inbox.put("what can you see?", turn_id=1)
        reply = run_until_reply(app, events)
    finally:
        app.close()
    assert reply["action"] == "respond" and reply["outcome"] == "done"
    seen = set(policy.decide_calls[0].objects)
    assert seen and seen <= set(backend.scene_labels())
    assert policy.decide_calls[0].scene == backend.scene_description


def test_confirm_then_yes_grasps_and_hands_over_on_the_simulator(sim):
    registry = default_registry()
    if not (all(i in registry for i in GRASP_IDS) and (TREES / "grasp.yaml").is_file()):
        pytest.skip("the motion helper's grasp skills are not present")
    robot, backend = sim
    policy = ScriptedPolicyDouble("confirm(apple)", "grasp(apple)")
    services = sim_services(robot, backend, policy)
    events = []
    services.outbox.subscribe(events.append)
    app = Application(services, TREES / "manigpt.yaml", registry=registry)
    try:
        services.inbox.put("I am a bit hungry", turn_id=1)
        offer = run_until_reply(app, events)
        assert (offer["action"], offer["objects"]) == ("confirm", ["apple"])
        events.clear()
        services.inbox.put("yes, please", turn_id=2)
        reply = run_until_reply(app, events, timeout_s=90.0)
    finally:
        app.close()
    assert (reply["turn_id"], reply["action"], reply["outcome"]) == (2, "grasp", "done")
    assert [t.action for t in app.history] == ["confirm(apple)", "grasp(apple)"]
    assert [t.action for t in policy.decide_calls[1].history] == ["confirm(apple)"]


def test_build_services_runs_a_turn_with_the_shipped_model():
    from manigpt_bt.model import DEFAULT_MODEL_DIR
    from manigpt_bt.runtime.app import build_services, close_services

    if not (DEFAULT_MODEL_DIR / "config.json").is_file():
        pytest.skip(f"no shipped model at {DEFAULT_MODEL_DIR} yet")
    services = build_services(backend="sim", scene="kitchen", seed=0)
    events = []
    services.outbox.subscribe(events.append)
    app = Application(services)
    try:
        services.inbox.put("what is on the table?", turn_id=1)
        reply = run_until_reply(app, events, timeout_s=90.0)
    finally:
        app.close()
        close_services(services)
    assert reply["action"] in ("grasp", "confirm", "respond", "refuse")
    assert reply["response"].strip()
    assert len(app.history) == 1
