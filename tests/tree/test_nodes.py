"""The format's built-in nodes: conditions, the entry-checked guard, timeout with a reason,
and the py_trees decorators and composites built from YAML."""

from __future__ import annotations

import time

import py_trees
import pytest
from py_trees.common import Status
from tree_doubles import make_registry, make_services

from manigpt_bt.actions import Action
from manigpt_bt.tree.loader import build_tree, parse_tree_text
from manigpt_bt.tree.nodes import _MISSING, Condition


@pytest.mark.parametrize("cond,value,expected", [
    (Condition("/k", "equals", "grasp", field="name"), Action("grasp", ("cup",)), True),
    (Condition("/k", "equals", "grasp", field="name"), Action("respond"), False),
    (Condition("/k", "not_equals", "grasp", field="name"), Action("respond"), True),
    (Condition("/k", "not_equals", "grasp"), _MISSING, True),
    (Condition("/k", "equals", "grasp"), _MISSING, False),
    (Condition("/k", "in", ("grasp", "confirm"), field="name"), Action("confirm", ("cup",)), True),
    (Condition("/k", "in", ("grasp", "confirm"), field="name"), Action("refuse"), False),
    (Condition("/k", "is_set", True), _MISSING, False),
    (Condition("/k", "is_set", True), None, False),
    (Condition("/k", "is_set", False), _MISSING, True),
    (Condition("/k", "is_set", True, field="status"), {"status": "done"}, True),
    (Condition("/k", "is_set", True, field="status"), {"other": 1}, False),
    (Condition("/k", "equals", 3), 3, True),
])
def test_condition_ops(cond, value, expected):
    assert cond.holds(value) is expected


class Board:
    def __init__(self, *keys):
        self.client = py_trees.blackboard.Client(name="test")
        for key in keys:
            self.client.register_key(key, access=py_trees.common.Access.WRITE)

    def __setitem__(self, key, value):
        self.client.set(key, value)


def build(text, **settings):
    spec = parse_tree_text(text, make_registry())
    root = build_tree(spec, make_services(None, **settings))
    tree = py_trees.trees.BehaviourTree(root)
    tree.setup(timeout=py_trees.common.Duration.INFINITE.value)
    return tree


GUARDED = """\
blackboard: {provided: [/decision/action, /decision/target, /scene/objects]}
root:
  name: Grasp guard
  when: {key: /decision/action, field: name, equals: grasp}
  guard:
    behaviour: locate_target
    params: {ticks: 3}
"""


def test_guard_checks_once_on_entry_and_lets_the_child_finish():
    board = Board("/decision/action")
    board["/decision/action"] = Action("grasp", ("cup",))
    tree = build(GUARDED)
    # tick 1: guard open, child RUNNING (1 of 3)
    tree.tick()
    assert (tree.root.status, tree.root.decorated.status) == (Status.RUNNING, Status.RUNNING)
    # the decision changes under a running child: the guard does not look again
    board["/decision/action"] = Action("respond")
    # ticks 2-3: child RUNNING then SUCCESS
    tree.tick()
    tree.tick()
    assert (tree.root.status, tree.root.decorated.status) == (Status.SUCCESS, Status.SUCCESS)
    # tick 4: a new entry looks again: closed, the child is not ticked
    tree.tick()
    assert tree.root.status == Status.FAILURE
    assert tree.root.decorated.status == Status.INVALID
    assert "equals 'grasp': no" in tree.root.feedback_message


def test_guard_on_an_unset_key_is_closed():
    tree = build(GUARDED)
    tree.tick()
    assert tree.root.status == Status.FAILURE


def test_condition_leaf():
    board = Board("/decision/action")
    tree = build("blackboard: {provided: [/decision/action]}\n"
                 "root:\n  condition: {key: /decision/action, field: name, in: [grasp, confirm]}\n")
    assert tree.root.name == "/decision/action.name in ('grasp', 'confirm')"
    board["/decision/action"] = Action("confirm", ("cup",))
    tree.tick()
    assert tree.root.status == Status.SUCCESS
    board["/decision/action"] = Action("refuse")
    tree.tick()
    assert tree.root.status == Status.FAILURE


def test_timeout_fails_the_child_and_writes_the_reason():
    board = Board("/outcome/reason")
    board["/outcome/reason"] = ""
    tree = build("""\
root:
  name: Wait a little
  seconds: 0.05
  reason: nobody spoke
  timeout: {behaviour: wait_for_utterance}
""")
    tree.tick()
    assert tree.root.status == Status.RUNNING
    time.sleep(0.08)
    tree.tick()
    assert tree.root.status == Status.FAILURE
    assert tree.root.decorated.status == Status.INVALID
    assert board.client.get("/outcome/reason") == "nobody spoke"


def test_retry_inverter_one_shot_and_parallel_are_built_as_declared():
    tree = build("""\
blackboard: {provided: [/decision/target, /scene/objects]}
root:
  name: All
  policy: success_on_all
  synchronise: true
  parallel:
    - retry: {behaviour: locate_target}
      attempts: 3
    - inverter: {behaviour: close_gripper}
    - one_shot: {behaviour: lift}
      policy: on_successful_completion
""")
    retry, inverter, one_shot = tree.root.children
    assert isinstance(retry, py_trees.decorators.Retry) and retry.num_failures == 3
    assert isinstance(inverter, py_trees.decorators.Inverter)
    assert one_shot.policy == py_trees.common.OneShotPolicy.ON_SUCCESSFUL_COMPLETION
    assert isinstance(tree.root.policy, py_trees.common.ParallelPolicy.SuccessOnAll)
    assert tree.root.policy.synchronise is True
    tree.tick()
    assert [c.status for c in tree.root.children] == [Status.SUCCESS, Status.FAILURE, Status.SUCCESS]
    assert tree.root.status == Status.FAILURE


def test_retry_reruns_a_failing_child():
    tree = build("""\
blackboard: {provided: [/decision/target, /scene/objects]}
root:
  attempts: 2
  retry: {behaviour: close_gripper}
""", fail_steps=["close_gripper"])
    tree.tick()
    assert tree.root.status == Status.RUNNING  # first failure absorbed
    tree.tick()
    assert tree.root.status == Status.FAILURE
