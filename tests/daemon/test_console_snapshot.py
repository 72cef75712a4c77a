"""What the console's node details need from the tree snapshot: a unique id per node, a skill's
parameters with the declared defaults filled in, and its blackboard keys with their access."""

from __future__ import annotations

import json

from app_doubles import KeywordPolicyDouble, copy_trees, registry_with_doubles

from manigpt_bt.daemon.server import jsonable
from manigpt_bt.runtime.app import Application
from manigpt_bt.runtime.services import Services


def nodes(node):
    yield node
    for child in node["children"]:
        yield from nodes(child)


def test_snapshot_nodes_carry_id_params_and_keys(tmp_path):
    app = Application(Services(policy=KeywordPolicyDouble(), executor=None), copy_trees(tmp_path),
                      registry=registry_with_doubles())
    try:
        app.tick()
        snapshot = app.snapshot()
    finally:
        app.close()
    every = list(nodes(snapshot["tree"]))
    ids = [n["id"] for n in every]
    assert len(set(ids)) == len(ids)  # names repeat ("grasp?" in two branches); ids do not
    assert len({n["name"] for n in every}) < len(every)

    by_name = {}
    for n in every:
        by_name.setdefault(n["name"], n)
    # Composites have neither parameters nor ports.
    assert "params" not in by_name["Turn"] and "keys" not in by_name["Turn"]
    # Given parameters, and declared defaults for the ones the file leaves out.
    assert by_name["grasp?"]["params"] == {"action": "grasp"}
    say = by_name["Make the offer"]
    assert say["type"] == "say" and say["params"] == {"prefix": ""}
    decide = by_name["decide"]
    keys = {k["key"]: k["access"] for k in decide["keys"]}
    assert keys["/dialogue/query"] == "read" and keys["/decision/action"] == "write"
    assert keys["/outcome/reason"] == "write"
    assert {k["port"] for k in decide["keys"]} >= {"query", "action", "reason"}
    # The daemon's /v1/status body is plain JSON.
    assert json.loads(json.dumps(jsonable(snapshot)))["tree"]["id"] == ids[0]
