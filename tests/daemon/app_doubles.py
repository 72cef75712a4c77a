"""Doubles to run the real Application and the project's trees without a model, camera or arm.

The dialogue skills are the real ones; ``perceive`` and every grasp step are replaced by
doubles registered under the same ids, and the grasp subtree by a stand-in ``grasp.yaml`` whose
steps take a few ticks (the arm "moving"). Nothing here is used outside tests.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path

from py_trees.common import Status

from manigpt_bt import resources
from manigpt_bt.actions import Action
from manigpt_bt.model.policy import Decision
from manigpt_bt.tree.registry import REGISTRY, Param, Registry, default_registry, register
from manigpt_bt.tree.skill import Skill

#: The shipped trees (package data, found through manigpt_bt.resources).
TREES = resources.trees_dir()
DIALOGUE_TREES = ("manigpt.yaml", "confirm_and_wait.yaml", "respond.yaml", "refuse.yaml")
GRASP_STEP_IDS = ("locate_target", "close_gripper", "move_home")
GRASP_YAML_DOUBLE = """\
root:
  name: Grasp
  memory: true
  sequence:
    - behaviour: locate_target
    - behaviour: close_gripper
      params: {ticks: %d}
    - behaviour: move_home
"""


class KeywordPolicyDouble:
    """decide(): 'hurt' -> refuse, a visible label named -> grasp it, else respond; reply() names it."""

    def decide(self, ctx):
        query = ctx.query.lower()
        if "hurt" in query:
            return Decision(Action("refuse"), 0.95)
        for label in ctx.objects:
            if label.lower() in query:
                return Decision(Action("grasp", (label,)), 0.9)
        return Decision(Action("respond"), 0.6)

    def reply(self, ctx, action, outcome):
        if action.name == "grasp":
            return f"Here is the {action.objects[0]}." if outcome == "done" else f"I could not: {outcome}."
        if action.name == "refuse":
            return "I will not help with that."
        return f"You said: {ctx.query}"


@dataclass
class DetectionDouble:
    label: str


class PerceiveDouble(Skill):
    """Sees an apple and a cup."""

    def update(self):
        self.write("objects", [DetectionDouble("apple"), DetectionDouble("cup")])
        return Status.SUCCESS


class GraspStepDouble(Skill):
    """RUNNING for ``ticks - 1`` ticks, then SUCCESS: a step of the arm that takes time."""

    def initialise(self):
        self.count = 0

    def update(self):
        self.count += 1
        return Status.RUNNING if self.count < self.params["ticks"] else Status.SUCCESS


def registry_with_doubles() -> Registry:
    default_registry()  # imports and registers the real skills
    reg = Registry()
    for spec in REGISTRY.specs():
        if spec.id != "perceive" and spec.id not in GRASP_STEP_IDS:
            reg.add(spec)
    register("perceive", doc="double", writes={"objects": "/scene/objects"}, registry=reg)(
        type("PerceiveDouble", (PerceiveDouble,), {}))
    for bid in GRASP_STEP_IDS:
        register(bid, doc="double", params=[Param("ticks", int, default=1, min=1)],
                 reads={"target": "/decision/target"}, registry=reg)(
            type(f"GraspStepDouble_{bid}", (GraspStepDouble,), {}))
    return reg


def copy_trees(dest: Path, grasp_ticks: int = 3) -> Path:
    """The project's dialogue trees with the grasp stand-in, in ``dest``; returns the main tree."""
    dest.mkdir(parents=True, exist_ok=True)
    for name in DIALOGUE_TREES:
        shutil.copy(TREES / name, dest / name)
    (dest / "grasp.yaml").write_text(GRASP_YAML_DOUBLE % grasp_ticks)
    return dest / "manigpt.yaml"
