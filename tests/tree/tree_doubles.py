"""Test doubles for tree tests: a scripted policy, a hand-driven executor, perceive and grasp doubles.

Nothing here is used outside tests. The grasp and perceive doubles stand in for the robot
and motion helpers' skills under the same ids, so the real trees load against them.
"""

from __future__ import annotations

import concurrent.futures
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import manigpt_bt.skills.dialogue  # noqa: F401 - registers the dialogue skills
import manigpt_bt.skills.safety  # noqa: F401 - registers the safety guard
from py_trees.common import Status

from manigpt_bt import resources
from manigpt_bt.actions import Action, parse_action
from manigpt_bt.runtime.services import Services
from manigpt_bt.tree.registry import REGISTRY, Param, Registry, register
from manigpt_bt.tree.skill import Skill

DIALOGUE_IDS = ("wait_for_utterance", "decide", "safety_guard", "action_is", "set_outcome", "generate_reply", "say",
                "record_turn", "log_refusal")
GRASP_IDS = ("locate_target", "choose_grasp", "move_to_pregrasp", "approach", "close_gripper", "verify_grasp",
             "lift", "move_to_handover", "release_on_take", "move_home")
#: The shipped trees (package data, found through manigpt_bt.resources).
TREES = resources.trees_dir()
#: A small stand-in for the motion helper's grasp.yaml: two steps that take ticks.
GRASP_YAML_DOUBLE = """\
root:
  name: Grasp
  memory: true
  sequence:
    - behaviour: locate_target
    - behaviour: close_gripper
      params: {ticks: 2}
"""


@dataclass
class DecisionDouble:
    action: Action
    confidence: float = 0.9


class ScriptedPolicyDouble:
    """Returns the scripted decisions in order; replies name the action and outcome."""

    def __init__(self, *actions: str):
        self.actions = list(actions)
        self.decide_calls: list[Any] = []
        self.reply_calls: list[tuple[Any, Action, str]] = []

    def decide(self, ctx):
        self.decide_calls.append(ctx)
        return DecisionDouble(parse_action(self.actions.pop(0), ctx.objects))

    def reply(self, ctx, action, outcome):
        self.reply_calls.append((ctx, action, outcome))
        return f"reply to {action} ({outcome})"


class ManualExecutorDouble(concurrent.futures.Executor):
    """Runs submitted work only when the test calls :meth:`run_pending`: deterministic traces."""

    def __init__(self) -> None:
        self.pending: list[tuple[concurrent.futures.Future, Any, tuple]] = []

    def submit(self, fn, /, *args, **kwargs):
        future: concurrent.futures.Future = concurrent.futures.Future()
        self.pending.append((future, fn, args))
        return future

    def run_pending(self) -> int:
        ran = 0
        for future, fn, args in self.pending:
            if future.set_running_or_notify_cancel():
                try:
                    future.set_result(fn(*args))
                except Exception as exc:  # delivered to the skill like a real worker would
                    future.set_exception(exc)
                ran += 1
        self.pending = []
        return ran


@dataclass
class DetectionDouble:
    label: str


class PerceiveDouble(Skill):
    """Writes the labels in ``services.settings['labels']`` as detections; fails if told to."""

    def update(self):
        settings = getattr(self.services, "settings", {}) or {}
        if settings.get("camera_broken"):
            return self.fail("the camera gave no image")
        self.write("objects", [DetectionDouble(x) for x in settings.get("labels", ["apple", "cup"])])
        return Status.SUCCESS


class GraspStepDouble(Skill):
    """A grasp step: RUNNING for ``ticks - 1`` ticks, then SUCCESS (or FAILURE if listed in fail_steps)."""

    def initialise(self):
        self.count = 0

    def update(self):
        self.count += 1
        if self.count < self.params["ticks"]:
            return Status.RUNNING
        settings = getattr(self.services, "settings", {}) or {}
        if self.spec.id in settings.get("fail_steps", ()):
            return self.fail(f"{self.spec.id} failed on {self.read('target')}")
        return Status.SUCCESS


def make_registry() -> Registry:
    """The real dialogue skills plus doubles for perceive and every grasp id."""
    reg = Registry()
    for bid in DIALOGUE_IDS:
        reg.add(REGISTRY.get(bid))
    register("perceive", doc="double", writes={"objects": "/scene/objects"}, registry=reg)(
        type("PerceiveDouble", (PerceiveDouble,), {}))
    for bid in GRASP_IDS:
        register(bid, doc="double", params=[Param("ticks", int, default=1, min=1)],
                 reads={"target": "/decision/target", "objects": "/scene/objects"}, registry=reg)(
            type(f"GraspStepDouble_{bid}", (GraspStepDouble,), {}))
    return reg


def copy_trees(dest: Path, timeout_s: float | None = None) -> Path:
    """Copy the project's dialogue trees to ``dest`` with the grasp stand-in; returns the main tree."""
    for name in ("manigpt.yaml", "confirm_and_wait.yaml", "respond.yaml", "refuse.yaml"):
        shutil.copy(TREES / name, dest / name)
    (dest / "grasp.yaml").write_text(GRASP_YAML_DOUBLE)
    if timeout_s is not None:
        # The real offer waits 30 s; tests shorten it in their copy.
        path = dest / "confirm_and_wait.yaml"
        text = path.read_text()
        assert "seconds: 30" in text
        path.write_text(text.replace("seconds: 30", f"seconds: {timeout_s}"))
    return dest / "manigpt.yaml"


def make_services(policy: Any, executor: Any = None, **settings: Any) -> Services:
    kwargs = {"executor": executor} if executor is not None else {}
    return Services(policy=policy, settings=dict(settings), **kwargs)
