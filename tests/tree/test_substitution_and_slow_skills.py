"""Substituting doubles by id, and SlowSkill: the tree keeps ticking while work is in flight,
and stopping the tree (INVALID) cancels the work."""

from __future__ import annotations

import threading
import time

import py_trees
import pytest
from py_trees.common import Status
from tree_doubles import PerceiveDouble, make_registry, make_services

from manigpt_bt.errors import TreeError
from manigpt_bt.tree.loader import load_tree, parse_tree_text
from manigpt_bt.tree.registry import Param, register
from manigpt_bt.tree.skill import Skill, SlowSkill

LOOK = "root:\n  behaviour: perceive\n"


class EmptySceneDouble(Skill):
    """Not registered anywhere: the loader gives it the interface of the id it replaces."""

    def update(self):
        self.write("objects", [])
        return Status.SUCCESS


def test_substitute_builds_the_double_and_restores_the_original(tmp_path):
    registry = make_registry()
    original = registry.get("perceive").cls
    with registry.substitute("perceive", EmptySceneDouble):
        root = load_tree(_write(tmp_path, LOOK), registry, make_services(None))
        assert isinstance(root, EmptySceneDouble)
        assert root.keys["objects"] == "/scene/objects"  # the replaced id's declared port
        root.tick_once()
        assert root.status == Status.SUCCESS
    assert registry.get("perceive").cls is original
    assert isinstance(load_tree(_write(tmp_path, LOOK), registry, make_services(None)), PerceiveDouble)


def test_substitution_keeps_the_declared_parameters_checked(tmp_path):
    registry = make_registry()
    with registry.substitute("locate_target", EmptySceneDouble):
        with pytest.raises(TreeError, match="below the minimum 1"):
            parse_tree_text("blackboard: {provided: [/decision/target, /scene/objects]}\n"
                            "root:\n  behaviour: locate_target\n  params: {ticks: 0}\n", registry)


def _write(tmp_path, text):
    path = tmp_path / "tree.yaml"
    path.write_text(text)
    return path


class WorkDouble(SlowSkill):
    """Work that runs until cancelled or released; records what happened."""

    def begin(self):
        state = self.services.settings
        state["started"] = threading.Event()

        def work(cancel: threading.Event):
            state["started"].set()
            released = state["release"]
            while not cancel.is_set() and not released.is_set():
                time.sleep(0.001)
            state["cancelled"] = cancel.is_set()
            return "result"

        return work

    def finish(self, result):
        self.services.settings["finished"] = result
        return Status.SUCCESS

    def cancel(self):
        self.services.settings["cancel_calls"] = self.services.settings.get("cancel_calls", 0) + 1


def _slow_tree(tmp_path):
    registry = make_registry()
    register("slow_work", doc="double", params=[Param("label", str, default="x")], registry=registry)(
        type("WorkDoubleRegistered", (WorkDouble,), {}))
    counter = {"ticks": 0}

    class CountTicksDouble(Skill):
        def update(self):
            counter["ticks"] += 1
            return Status.RUNNING

    register("count_ticks", doc="double", registry=registry)(CountTicksDouble)
    path = _write(tmp_path, """\
root:
  name: Both
  policy: success_on_one
  parallel:
    - behaviour: slow_work
    - behaviour: count_ticks
""")
    services = make_services(None, release=threading.Event())
    tree = py_trees.trees.BehaviourTree(load_tree(path, registry, services))
    tree.setup(timeout=py_trees.common.Duration.INFINITE.value)
    return tree, services, counter


def test_the_tree_keeps_ticking_while_the_work_is_in_flight(tmp_path):
    tree, services, counter = _slow_tree(tmp_path)
    t0 = time.perf_counter()
    for _ in range(200):
        tree.tick()
    elapsed = time.perf_counter() - t0
    assert services.settings["started"].wait(2.0)
    assert tree.root.children[0].status == Status.RUNNING  # still working
    assert counter["ticks"] == 200  # its sibling got every tick
    assert elapsed < 1.0  # no tick waited for the work
    services.settings["release"].set()
    deadline = time.monotonic() + 2.0
    while tree.root.status != Status.SUCCESS and time.monotonic() < deadline:
        tree.tick()
    assert services.settings["finished"] == "result"
    assert services.settings["cancelled"] is False
    tree.root.stop(Status.INVALID)
    assert "cancel_calls" not in services.settings  # nothing in flight: nothing to cancel


def test_stopping_the_tree_cancels_the_work_once(tmp_path):
    tree, services, _ = _slow_tree(tmp_path)
    tree.tick()
    assert services.settings["started"].wait(2.0)
    tree.root.stop(Status.INVALID)
    tree.root.stop(Status.INVALID)  # terminate may run twice: the second is a no-op
    deadline = time.monotonic() + 2.0
    while "cancelled" not in services.settings and time.monotonic() < deadline:
        time.sleep(0.005)
    assert services.settings["cancelled"] is True
    assert services.settings["cancel_calls"] == 1
    assert "finished" not in services.settings
