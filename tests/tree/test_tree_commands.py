"""``manigpt-bt tree …`` and ``bench tick`` through the real command line."""

from __future__ import annotations

import json
import shutil

import pytest
from tree_doubles import TREES, copy_trees, make_registry

from manigpt_bt.cli import main
from manigpt_bt.tree.tick_bench import bench_tick

# Dialogue-only trees, which validate with the default registry whatever other skills exist.
RESPOND = str(TREES / "respond.yaml")
REFUSE = str(TREES / "refuse.yaml")


def test_validate_prints_ok_per_file(capsys):
    assert main(["tree", "validate", RESPOND, REFUSE]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out == [f"OK {RESPOND} (1 node)", f"OK {REFUSE} (1 node)"]


def test_validate_reports_each_bad_file_and_exits_2(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("root:\n  memory: true\n  sequence:\n    - behaviour: say\n      params: {prefix: 1}\n")
    missing = tmp_path / "missing.yaml"
    assert main(["tree", "validate", RESPOND, str(bad), str(missing)]) == 2
    captured = capsys.readouterr()
    assert captured.out.strip() == f"OK {RESPOND} (1 node)"
    assert f"{bad}: error: parameter 'prefix' of behaviour 'say': expected str, got int 1 at {bad}:5:16" in captured.err
    assert f"{missing}: error: tree file not found" in captured.err
    assert "Traceback" not in captured.err


@pytest.mark.parametrize("fmt,expected", [("unicode", "Refuse"), ("ascii", "Refuse"), ("dot", "digraph")])
def test_show_text_formats(fmt, expected, capsys):
    assert main(["tree", "show", REFUSE, "--format", fmt]) == 0
    assert expected in capsys.readouterr().out


def test_show_writes_to_a_file(tmp_path, capsys):
    out = tmp_path / "tree.dot"
    assert main(["tree", "show", REFUSE, "--format", "dot", "--out", str(out)]) == 0
    assert out.read_text().startswith("digraph")


def test_show_png_without_graphviz_says_what_to_install(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(shutil, "which", lambda name: None)
    assert main(["tree", "show", REFUSE, "--format", "png", "--out", str(tmp_path / "t.png")]) == 2
    err = capsys.readouterr().err
    assert "PNG needs graphviz's 'dot' program" in err and "--format dot" in err


def test_behaviours_lists_every_dialogue_id_with_its_interface(capsys):
    assert main(["tree", "behaviours"]) == 0
    out = capsys.readouterr().out
    for bid in ("wait_for_utterance", "decide", "action_is", "set_outcome", "generate_reply", "say", "record_turn",
                "log_refusal"):
        assert f"\n{bid} — " in "\n" + out
    assert "param  action (str, one of grasp|confirm|respond|refuse)" in out
    assert "writes action: /decision/action" in out
    assert main(["tree", "behaviours", "--json"]) == 0
    listed = {b["id"]: b for b in json.loads(capsys.readouterr().out)}
    assert listed["say"]["params"][0]["name"] == "prefix"


def test_tick_benchmark_meets_the_floor(tmp_path):
    # The project's main tree with the grasp stand-in; dialogue skills real, decision in flight.
    result = bench_tick(copy_trees(tmp_path), ticks=500, warmup=20, registry=make_registry())
    assert result["tip"] == "decide (in flight)"
    assert result["nodes"] == 49  # the safety guard after both decides
    assert result["ticks_per_s"] >= result["floor_ticks_per_s"] == 200
    assert "perceive" in result["stand_ins"] and "wait_for_utterance" not in result["stand_ins"]


def test_show_keys_lists_writers_and_readers(capsys):
    assert main(["tree", "show", REFUSE, "--format", "keys"]) == 0
    out = capsys.readouterr().out
    assert "/dialogue/query (provided)\n    written by: -\n    read by:    Refuse" in out


def test_show_keys_draws_each_node_with_its_ports(capsys):
    tree = str(TREES / "manigpt.yaml")
    assert main(["tree", "show", tree]) == 0
    plain = capsys.readouterr().out.splitlines()
    assert main(["tree", "show", tree, "--keys"]) == 0
    drawn = capsys.readouterr().out.splitlines()
    # The same drawing, line for line; each line only gains text after the node's name.
    assert len(drawn) == len(plain) and all(d.startswith(p) for d, p in zip(drawn, plain, strict=True))
    guard = next(line for line in drawn if "[safety_guard]" in line)
    assert guard.lstrip().startswith("--> Safety check [safety_guard]  reads: /decision/action, ")
    reads, writes = guard.split("  reads: ")[1].split("  writes: ")
    assert {"/decision/action", "/decision/harm", "/dialogue/query", "/safety/concerns"} <= set(reads.split(", "))
    assert {"/decision/action", "/decision/target", "/safety/concerns"} <= set(writes.split(", "))
    # Included subtrees too; composites draw as before; the implicit reason key stays out.
    assert any(line.strip() == "--> locate_target  reads: /decision/target, /scene/objects  writes: /grasp/detection"
               for line in drawn)
    assert plain[0] in drawn[0] and "reads:" not in drawn[0] and "writes:" not in drawn[0]
    decide = next(line for line in drawn if line.strip().startswith("--> decide  "))
    assert "writes: /decision/action" in decide and "/outcome/reason" not in decide


def test_show_keys_only_with_the_text_drawing(capsys):
    assert main(["tree", "show", REFUSE, "--format", "dot", "--keys"]) == 2
    assert "--keys annotates the text drawing" in capsys.readouterr().err
