"""``manigpt-bt tree validate|show|behaviours`` and ``manigpt-bt bench tick``.

None of these needs a simulator or a model: trees are parsed and built without services.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from manigpt_bt.errors import ManiGptError, UsageError

FORMATS = ("unicode", "ascii", "dot", "png", "keys")


def add_commands(sub: argparse._SubParsersAction, bench: argparse._SubParsersAction) -> None:
    """Register the ``tree`` group and ``bench tick``."""
    from manigpt_bt.runtime.app import DEFAULT_TREE

    tree = sub.add_parser("tree", help="check, draw and list behaviour trees")
    tree_sub = tree.add_subparsers(dest="tree_command", metavar="SUBCOMMAND", required=True)

    validate = tree_sub.add_parser("validate", help="check tree files (ids, parameters, includes, blackboard keys)")
    validate.add_argument("files", nargs="+", metavar="FILE", help="tree YAML files")
    validate.set_defaults(func=cmd_validate)

    show = tree_sub.add_parser("show", help="draw a tree")
    show.add_argument("file", metavar="FILE", help="tree YAML file")
    show.add_argument("--format", choices=FORMATS, default="unicode",
                      help="unicode/ascii text, graphviz dot source, png (needs graphviz's 'dot'), "
                           "or keys: every blackboard key with the nodes that write and read it")
    show.add_argument("--keys", action="store_true",
                      help="text drawing only: each node with the blackboard keys it reads and writes")
    show.add_argument("--out", metavar="PATH", help="write here instead of stdout (png: default FILE.png)")
    show.set_defaults(func=cmd_show)

    behaviours = tree_sub.add_parser("behaviours", help="list every registered behaviour id with its interface")
    behaviours.add_argument("--json", action="store_true", help="machine-readable output")
    behaviours.set_defaults(func=cmd_behaviours)

    tick = bench.add_parser("tick", help="ticks per second of the main tree with a decision in flight")
    tick.add_argument("--tree", default=str(DEFAULT_TREE), metavar="FILE", help="tree to tick (default: %(default)s)")
    tick.add_argument("--ticks", type=int, default=5000, help="measured ticks (default: %(default)s)")
    tick.add_argument("--json", action="store_true", help="print one JSON object")
    tick.set_defaults(func=cmd_bench_tick)


def cmd_validate(args: argparse.Namespace) -> int:
    from manigpt_bt.tree.loader import parse_tree
    from manigpt_bt.tree.registry import default_registry

    registry = default_registry()
    failed = 0
    for file in args.files:
        try:
            spec = parse_tree(file, registry)
        except ManiGptError as exc:
            failed += 1
            print(f"{file}: error: {exc}", file=sys.stderr)
            continue
        included = len(spec.files) - 1
        nodes = sum(1 for _ in spec.nodes())
        print(f"OK {file} ({nodes} node{'s' if nodes != 1 else ''}"
              + (f", {included} included file{'s' if included != 1 else ''}" if included else "") + ")")
    return 2 if failed else 0


def cmd_show(args: argparse.Namespace) -> int:
    import py_trees

    from manigpt_bt.tree.loader import build_tree, parse_tree
    from manigpt_bt.tree.registry import default_registry

    if args.keys and args.format not in ("unicode", "ascii"):
        raise UsageError(f"--keys annotates the text drawing; use it with --format unicode or ascii, "
                         f"not {args.format}")
    spec = parse_tree(args.file, default_registry())
    if args.format == "keys":
        return _print_or_write(_keys_table(spec), args.out)
    root = build_tree(spec)
    if args.format == "png":
        out = Path(args.out) if args.out else Path(args.file).with_suffix(".png")
        _render_png(py_trees.display.dot_tree(root).to_string(), out)
        print(f"wrote {out}")
        return 0
    if args.format == "dot":
        text = py_trees.display.dot_tree(root).to_string()
    elif args.format == "ascii":
        text = py_trees.display.ascii_tree(root)
    else:
        text = py_trees.display.unicode_tree(root)
    if args.keys:
        text = _with_ports(text, spec)
    return _print_or_write(text, args.out)


def _print_or_write(text: str, out: str | None) -> int:
    if out:
        Path(out).write_text(text, encoding="utf-8")
        print(f"wrote {out}")
    else:
        print(text)
    return 0


def _keys_table(spec) -> str:
    lines = []
    for key, users in sorted(spec.blackboard().items()):
        provided = " (provided)" if key in spec.provided else ""
        lines.append(f"{key}{provided}")
        lines.append(f"    written by: {', '.join(sorted(set(users['writers']))) or '-'}")
        lines.append(f"    read by:    {', '.join(sorted(set(users['readers']))) or '-'}")
    return "\n".join(lines)


def _with_ports(text: str, spec) -> str:
    """The text drawing with each node's blackboard ports after its name.

    py_trees draws one line per behaviour, parents before children, which is the order of
    ``spec.nodes()`` (``build_tree`` makes one behaviour per node). A leaf named apart from its
    behaviour id gets the id in brackets. The reason key every behaviour may write on failure is
    left out unless the tree remaps it.
    """
    from manigpt_bt.tree.skill import REASON_KEY
    from manigpt_bt.tree.treespec import LeafSpec

    lines = text.rstrip("\n").split("\n")
    nodes = list(spec.nodes())
    if len(lines) != len(nodes):  # a drawing that is not one line per node: never annotate the wrong line
        raise ManiGptError(f"cannot line up the drawing ({len(lines)} lines) with the tree ({len(nodes)} nodes)")
    out = []
    for line, node in zip(lines, nodes, strict=True):
        reads, writes = node.reads(), node.writes()
        if isinstance(node, LeafSpec):
            if node.name != node.behaviour.id:
                line += f" [{node.behaviour.id}]"
            writes = [node.keys[p] for p in node.behaviour.writes]
            if node.keys.get("reason", REASON_KEY) != REASON_KEY:
                writes.append(node.keys["reason"])
        if reads:
            line += "  reads: " + ", ".join(dict.fromkeys(reads))
        if writes:
            line += "  writes: " + ", ".join(dict.fromkeys(writes))
        out.append(line)
    return "\n".join(out) + "\n"


def _render_png(dot_source: str, out: Path) -> None:
    dot = shutil.which("dot")
    if dot is None:
        raise UsageError("PNG needs graphviz's 'dot' program, which is not installed (Debian/Ubuntu: "
                         "apt install graphviz); '--format dot' writes the source without it")
    with tempfile.NamedTemporaryFile("w", suffix=".dot", delete=False, encoding="utf-8") as f:
        f.write(dot_source)
    try:
        done = subprocess.run([dot, "-Tpng", "-o", str(out), f.name], capture_output=True, text=True, check=False)
    finally:
        Path(f.name).unlink(missing_ok=True)
    if done.returncode != 0:
        raise UsageError(f"graphviz failed to render {out}: {done.stderr.strip()}")


def cmd_behaviours(args: argparse.Namespace) -> int:
    from manigpt_bt.tree.registry import default_registry

    specs = default_registry().specs()
    if args.json:
        print(json.dumps([{
            "id": s.id, "doc": s.doc,
            "params": [{"name": p.name, "type": p.type.__name__, "required": p.required,
                        "default": None if p.required else p.default, "min": p.min, "max": p.max,
                        "choices": list(p.choices) if p.choices else None, "unit": p.unit, "doc": p.doc}
                       for p in s.params],
            "reads": s.reads, "writes": s.writes} for s in specs], indent=2))
        return 0
    for s in specs:
        print(f"{s.id} — {s.doc.splitlines()[0] if s.doc else ''}")
        for p in s.params:
            print(f"    param  {p.describe()}")
        for port, key in s.reads.items():
            print(f"    reads  {port}: {key}")
        for port, key in s.writes.items():
            print(f"    writes {port}: {key}")
    return 0


def cmd_bench_tick(args: argparse.Namespace) -> int:
    from manigpt_bt.tree.tick_bench import bench_tick

    result = bench_tick(args.tree, ticks=args.ticks)
    if args.json:
        print(json.dumps(result))
    else:
        print(f"{result['ticks_per_s']:.0f} ticks/s over {result['ticks']} ticks of {result['tree']} "
              f"({result['nodes']} nodes; tip: {result['tip']}); median {result['tick_ms_median']:.3f} ms, "
              f"p99 {result['tick_ms_p99']:.3f} ms; floor {result['floor_ticks_per_s']} ticks/s")
    return 0 if result["ticks_per_s"] >= result["floor_ticks_per_s"] else 1
