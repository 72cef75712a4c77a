"""Broken trees: each gives its own error, naming the file, line and column and what was expected."""

from __future__ import annotations

import textwrap

import pytest
from tree_doubles import make_registry

from manigpt_bt.errors import TreeError
from manigpt_bt.tree.loader import parse_tree, parse_tree_text

# A valid tree to break one thing at a time. Lines: 1 blackboard, 2 provided, 3 root, …
GOOD = """\
blackboard:
  provided: [/reply/text, /dialogue/turn_id]
root:
  name: Speak
  memory: true
  sequence:
    - behaviour: say
      params: {prefix: "Robot: "}
"""


def error_of(text: str, tmp_path=None) -> TreeError:
    base = tmp_path if tmp_path is not None else "."
    with pytest.raises(TreeError) as info:
        parse_tree_text(textwrap.dedent(text), make_registry(), file="broken.yaml", base=base)
    return info.value


def test_the_good_tree_is_good():
    spec = parse_tree_text(GOOD, make_registry(), file="good.yaml")
    assert spec.leaves()[0].params == {"prefix": "Robot: "}


@pytest.mark.parametrize("text,message,where", [
    # 1. YAML syntax: an unclosed flow mapping
    (GOOD.replace('{prefix: "Robot: "}', '{prefix: "Robot: "'), "YAML syntax error", "broken.yaml:9:1"),
    # 2. unknown behaviour id, with a suggestion
    (GOOD.replace("behaviour: say", "behaviour: sya"), "unknown behaviour 'sya' at broken.yaml:7:7; did you mean 'say'?",
     "broken.yaml:7:7"),
    # 3. unknown parameter, with a suggestion and the valid ones
    (GOOD.replace("prefix:", "prefx:"), "unknown parameter 'prefx' of behaviour 'say' at broken.yaml:8:16; did you mean 'prefix'?; valid parameters: prefix",
     "broken.yaml:8:16"),
    # 4. mistyped parameter
    (GOOD.replace('"Robot: "', "3"), "parameter 'prefix' of behaviour 'say': expected str, got int 3",
     "broken.yaml:8:16"),
    # 5. missing memory on a sequence
    (GOOD.replace("  memory: true\n", ""), "sequence node needs 'memory'", "broken.yaml:5:3"),
    # 6. a typo in a node key
    (GOOD.replace("memory: true", "memroy: true"), "unknown key 'memroy' in a sequence node at broken.yaml:5:3; did you mean 'memory'?",
     "broken.yaml:5:3"),
    # 7. a leaf written the BehaviorTree.CPP way
    (GOOD.replace("- behaviour: say", "- say:"), "key 'say' is not a node kind at broken.yaml:7:7; a leaf is written 'behaviour: say'", "broken.yaml:7:7"),
    # 8. a key read but never written
    (GOOD.replace("/reply/text, ", ""), "blackboard key '/reply/text' is read by 'say' but nothing in the tree writes it",
     "broken.yaml:7:7"),
    # 9. memory that is not a boolean
    (GOOD.replace("memory: true", "memory: yes please"), "memory: expected true or false, got 'yes please'",
     "broken.yaml:5:3"),
    # 10. a top-level typo
    (GOOD.replace("root:", "roots:"), "unknown top-level key 'roots' at broken.yaml:3:1; did you mean 'root'?", "broken.yaml:3:1"),
    # 11. a malformed blackboard key
    (GOOD.replace("/reply/text,", "reply text,"), "blackboard.provided: expected a blackboard key", "broken.yaml:2:14"),
])
def test_broken_tree(text, message, where):
    err = error_of(text)
    assert message in str(err)
    assert err.where == where
    assert f" at {where}" in str(err)  # the place comes right after what is wrong, before any advice


@pytest.mark.parametrize("node,message,line_col", [
    # parameter out of range (the grasp double's ticks has min 1)
    ("behaviour: locate_target\nparams: {ticks: 0}", "parameter 'ticks' of behaviour 'locate_target': 0 is below the minimum 1", "4:12"),
    # a parameter outside its choices
    ("behaviour: action_is\nparams: {action: grab}", "'grab' is not one of 'grasp', 'confirm', 'respond', 'refuse'", "4:12"),
    # a required parameter left out
    ("behaviour: action_is", "behaviour 'action_is' needs parameter action (str, one of grasp|confirm|respond|refuse)", "3:3"),
    # parallel without a policy, and with success_on_all but no synchronise
    ("parallel: [{behaviour: say}]", "parallel node needs 'policy' (success_on_all or success_on_one)", "3:3"),
    ("parallel: [{behaviour: say}]\npolicy: success_on_all",
     "parallel with success_on_all needs 'synchronise'", "3:3"),
    ("parallel: [{behaviour: say}]\npolicy: succes_on_one",
     "policy: expected one of success_on_all, success_on_one, got 'succes_on_one' at broken.yaml:4:3; did you mean 'success_on_one'?", "4:3"),
    # decorators
    ("timeout: {behaviour: say}\nseconds: -1", "seconds: expected a number of seconds > 0, got -1", "4:3"),
    ("retry: {behaviour: say}", "retry node needs 'attempts'", "3:3"),
    ("one_shot: {behaviour: say}\npolicy: once", "policy: expected one of on_completion, on_successful_completion", "4:3"),
    # conditions
    ("guard: {behaviour: say}\nwhen: {key: /reply/text, equals: hi, in: [a]}",
     "a condition needs exactly one of equals, not_equals, in, is_set, got equals, in", "4:40"),
    ("condition: {key: /reply/text, field: 3x, equals: hi}", "field: expected an attribute name", "3:33"),
    ("condition: {key: /reply/text, contains: hi}", "unknown key 'contains' in a condition", "3:33"),
    # two kinds in one node
    ("behaviour: say\nsequence: []", "node has more than one kind ('behaviour', 'sequence')", "4:3"),
    # params that are not a mapping
    ("behaviour: say\nparams: [prefix]", "params of 'say': expected a mapping", "4:3"),
    # a port the behaviour does not have
    ("behaviour: say\nports: {txt: /reply/offer}", "behaviour 'say' has no port 'txt' at broken.yaml:4:11; did you mean 'text'?", "4:11"),
    # an empty composite
    ("memory: true\nselector: []", "selector: expected a non-empty list of child nodes", "4:3"),
])
def test_broken_node(node, message, line_col):
    text = "blackboard: {provided: [/reply/text, /dialogue/turn_id, /decision/target, /scene/objects]}\nroot:\n" \
        + textwrap.indent(node, "  ") + "\n"
    err = error_of(text)
    assert message in str(err)
    assert err.where == f"broken.yaml:{line_col}"


def test_missing_subtree_file(tmp_path):
    err = error_of("root:\n  include: nowhere.yaml\n", tmp_path)
    assert "subtree file not found" in str(err) and "nowhere.yaml" in str(err)
    assert err.where == "broken.yaml:2:3"


def test_include_cycle(tmp_path):
    (tmp_path / "a.yaml").write_text("root:\n  memory: true\n  sequence:\n    - include: b.yaml\n")
    (tmp_path / "b.yaml").write_text("root:\n  name: B\n  include: a.yaml\n")
    with pytest.raises(TreeError) as info:
        parse_tree(tmp_path / "a.yaml", make_registry())
    assert "include cycle: a.yaml → b.yaml → a.yaml" in str(info.value)
    assert info.value.where == f"{tmp_path / 'b.yaml'}:3:3"


def test_syntax_error_in_an_included_file(tmp_path):
    (tmp_path / "sub.yaml").write_text("root:\n  behaviour: [say\n")
    err = error_of("root:\n  include: sub.yaml\n", tmp_path)
    assert "YAML syntax error" in str(err)
    assert err.where.startswith(f"{tmp_path / 'sub.yaml'}:")


def test_error_inside_an_included_file_names_that_file(tmp_path):
    (tmp_path / "sub.yaml").write_text("root:\n  behaviour: say\n  params: {prefix: 1}\n")
    err = error_of("blackboard: {provided: [/reply/text, /dialogue/turn_id]}\nroot:\n  include: sub.yaml\n", tmp_path)
    assert err.where == f"{tmp_path / 'sub.yaml'}:3:12"


def test_remap_of_an_unused_key(tmp_path):
    (tmp_path / "sub.yaml").write_text("root:\n  behaviour: say\n")
    err = error_of("blackboard: {provided: [/reply/offer, /dialogue/turn_id]}\nroot:\n"
                   "  include: sub.yaml\n  remap: {/reply/txt: /reply/offer}\n", tmp_path)
    assert "remap of /reply/txt: no behaviour in sub.yaml uses this key at broken.yaml:4:11; did you mean '/reply/text'?" in str(err)
    assert err.where == "broken.yaml:4:11"


def test_missing_tree_file(tmp_path):
    with pytest.raises(TreeError, match="tree file not found"):
        parse_tree(tmp_path / "none.yaml", make_registry())


def test_cli_validate_reports_errors_without_traceback(tmp_path, capsys):
    from manigpt_bt.cli import main

    bad = tmp_path / "bad.yaml"
    bad.write_text(GOOD.replace("behaviour: say", "behaviour: sya"))
    assert main(["tree", "validate", str(bad)]) == 2
    err = capsys.readouterr().err
    assert f"unknown behaviour 'sya' at {bad}:7:7; did you mean 'say'?" in err
    assert "Traceback" not in err
