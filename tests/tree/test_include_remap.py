"""Subtree includes: relative paths, key remapping applied to every behaviour inside, nesting."""

from __future__ import annotations

import py_trees
import pytest
from tree_doubles import make_registry, make_services

from manigpt_bt.errors import TreeError
from manigpt_bt.tree.loader import build_tree, parse_tree
from manigpt_bt.tree.treespec import LeafSpec


def write(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def test_remap_reaches_every_behaviour_and_condition_inside(tmp_path):
    # speak.yaml says /reply/text and guards on it; the includer points both at /reply/offer.
    write(tmp_path / "sub" / "speak.yaml", """\
root:
  name: Speak
  memory: true
  sequence:
    - condition: {key: /reply/text, is_set: true}
    - behaviour: say
    - behaviour: say
      name: Say it twice
""")
    main = write(tmp_path / "main.yaml", """\
blackboard: {provided: [/reply/offer, /dialogue/turn_id]}
root:
  include: sub/speak.yaml
  name: Offer
  remap: {/reply/text: /reply/offer}
""")
    spec = parse_tree(main, make_registry())
    assert spec.root.name == "Offer"
    assert [leaf.keys["text"] for leaf in spec.leaves()] == ["/reply/offer", "/reply/offer"]
    assert spec.root.children[0].condition.key == "/reply/offer"
    assert spec.files == (str(main), str(tmp_path / "sub" / "speak.yaml"))

    services = make_services(policy=None)
    said = []
    services.outbox.subscribe(said.append)
    tree = py_trees.trees.BehaviourTree(build_tree(spec, services))
    tree.setup(timeout=py_trees.common.Duration.INFINITE.value)
    bb = py_trees.blackboard.Client(name="test")
    bb.register_key("/reply/offer", access=py_trees.common.Access.WRITE)
    bb.register_key("/dialogue/turn_id", access=py_trees.common.Access.WRITE)
    bb.set("/reply/offer", "Would you like the cup?")
    bb.set("/dialogue/turn_id", 9)
    tree.tick()
    assert tree.root.status == py_trees.common.Status.SUCCESS
    assert [e["text"] for e in said] == ["Would you like the cup?"] * 2


def test_nested_includes_compose_remaps_inner_first(tmp_path):
    # inner maps text → /a, middle maps /a → /b: the leaf ends up on /b; a sibling leaf that
    # never said /a keeps its key.
    write(tmp_path / "inner.yaml", "root:\n  behaviour: say\n")
    write(tmp_path / "middle.yaml", """\
root:
  memory: true
  sequence:
    - include: inner.yaml
      remap: {/reply/text: /a}
    - behaviour: say
""")
    main = write(tmp_path / "main.yaml", """\
blackboard: {provided: [/b, /reply/text, /dialogue/turn_id]}
root:
  include: middle.yaml
  remap: {/a: /b}
""")
    spec = parse_tree(main, make_registry())
    assert [leaf.keys["text"] for leaf in spec.leaves()] == ["/b", "/reply/text"]


def test_the_same_subtree_included_twice_gives_independent_nodes(tmp_path):
    write(tmp_path / "speak.yaml", "root:\n  behaviour: say\n")
    main = write(tmp_path / "main.yaml", """\
blackboard: {provided: [/x, /y, /dialogue/turn_id]}
root:
  memory: true
  sequence:
    - include: speak.yaml
      remap: {/reply/text: /x}
    - include: speak.yaml
      remap: {/reply/text: /y}
""")
    spec = parse_tree(main, make_registry())
    assert spec.files == (str(main), str(tmp_path / "speak.yaml"))  # each file once
    leaves = spec.leaves()
    assert [leaf.keys["text"] for leaf in leaves] == ["/x", "/y"]
    assert leaves[0] is not leaves[1]


def test_ports_override_a_single_leaf(tmp_path):
    main = write(tmp_path / "main.yaml", """\
blackboard: {provided: [/reply/apology, /dialogue/turn_id]}
root:
  behaviour: say
  ports: {text: /reply/apology}
""")
    (leaf,) = parse_tree(main, make_registry()).leaves()
    assert isinstance(leaf, LeafSpec) and leaf.keys["text"] == "/reply/apology"


def test_included_files_provided_keys_do_not_count_in_the_whole_tree(tmp_path):
    write(tmp_path / "speak.yaml", "blackboard: {provided: [/reply/text, /dialogue/turn_id]}\nroot:\n  behaviour: say\n")
    main = write(tmp_path / "main.yaml", "root:\n  include: speak.yaml\n")
    assert parse_tree(tmp_path / "speak.yaml", make_registry())  # valid alone
    with pytest.raises(TreeError, match="blackboard key '/reply/text' is read by 'say'"):
        parse_tree(main, make_registry())
