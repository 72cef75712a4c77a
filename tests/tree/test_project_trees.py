"""The project's tree files as shipped in manigpt_bt/assets/trees/."""

from __future__ import annotations

import pytest
from tree_doubles import GRASP_IDS, TREES, copy_trees, make_registry

from manigpt_bt.tree.loader import parse_tree
from manigpt_bt.tree.registry import default_registry
from manigpt_bt.tree.treespec import LeafSpec

DIALOGUE_TREES = ("manigpt.yaml", "confirm_and_wait.yaml", "respond.yaml", "refuse.yaml")


@pytest.mark.parametrize("name", DIALOGUE_TREES)
def test_dialogue_trees_validate_against_the_doubles(tmp_path, name):
    copy_trees(tmp_path)
    spec = parse_tree(tmp_path / name, make_registry())
    assert spec.root.name


def test_every_composite_in_the_main_tree_says_its_memory(tmp_path):
    spec = parse_tree(copy_trees(tmp_path), make_registry())
    composites = [n for n in spec.nodes() if n.kind in ("sequence", "selector")]
    assert composites and all(n.memory is not None for n in composites)
    ids = {n.behaviour.id for n in spec.nodes() if isinstance(n, LeafSpec)}
    assert {"perceive", "wait_for_utterance", "decide", "action_is", "set_outcome", "generate_reply", "say",
            "record_turn", "log_refusal", "locate_target"} <= ids


def test_project_trees_validate_with_the_real_skills():
    registry = default_registry()
    missing = [i for i in ("perceive", *GRASP_IDS) if i not in registry]
    if missing or not (TREES / "grasp.yaml").is_file():
        pytest.skip(f"the robot and motion skills are not all present yet: {', '.join(missing) or 'grasp.yaml'}")
    for path in sorted((TREES).glob("*.yaml")):
        parse_tree(path, registry)
