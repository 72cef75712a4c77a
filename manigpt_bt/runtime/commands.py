"""``manigpt-bt run``: talk with the simulated (or real) robot in the terminal.

The main job on embedded defaults: the Gen3 in a pybullet kitchen, the shipped model, the
main tree. Lines typed (or given with ``--say``) go to the tree's inbox; the tree ticks in
this thread; replies are printed as the record-turn step emits them.
"""

from __future__ import annotations

import argparse
import sys
import threading
import time
from pathlib import Path

from manigpt_bt.errors import UsageError


def add_commands(sub, bench) -> None:
    p = sub.add_parser("run", help="chat with the robot in the terminal (simulation and the shipped model by default)")
    p.add_argument("--scene", default="kitchen", help="scenario to load in the simulator (default: kitchen)")
    p.add_argument("--seed", type=int, default=0, help="seed of the object placement")
    p.add_argument("--model", default=None, help="model folder (default: the shipped joint model)")
    add_resource_options(p)
    p.add_argument("--gui", action="store_true", help="open the pybullet window (needs a display)")
    p.add_argument("--rate-hz", type=float, default=50.0, help="tick rate of the tree")
    p.add_argument("--say", action="append", default=[], metavar="TEXT",
                   help="say this instead of reading the terminal (repeatable); exits after the last reply")
    p.add_argument("--turn-timeout", type=float, default=120.0,
                   help="seconds to wait for one reply before giving up (s)")
    p.set_defaults(func=cmd_run)

    i = sub.add_parser("init", help="write editable copies of the trees, the robot and the scenes into DIR",
                       description="Copy the shipped trees (DIR/trees/), robot description (DIR/robot/) and "
                                   "simulator scenes (DIR/scenes/scenes.yaml) into DIR to edit; then run with "
                                   "--trees DIR/trees --robot DIR/robot/robot.yaml --scenes-file DIR/scenes/scenes.yaml.")
    i.add_argument("dir", type=Path, metavar="DIR", help="folder to write into (made if missing)")
    i.add_argument("--force", action="store_true", help="overwrite files that are already there")
    i.set_defaults(func=cmd_init)


def add_resource_options(p: argparse.ArgumentParser) -> None:
    """``--trees``/``--tree``, ``--robot`` and ``--scenes-file``: the user's files instead of the shipped ones.

    Shared by ``run`` and ``daemon``; resolve them with :func:`resolve_tree`.
    """
    trees = p.add_mutually_exclusive_group()
    trees.add_argument("--trees", type=Path, default=None, metavar="DIR",
                       help="folder of trees to run, its main tree manigpt.yaml (e.g. DIR/trees after "
                            "`manigpt-bt init DIR`; default: the shipped trees)")
    trees.add_argument("--tree", type=Path, default=None, metavar="FILE",
                       help="main tree YAML (default: the shipped manigpt.yaml)")
    p.add_argument("--robot", type=Path, default=None, metavar="FILE",
                   help="robot settings YAML, its URDF beside it (default: the shipped Kinova Gen3 robot.yaml)")
    p.add_argument("--scenes-file", type=Path, default=None, metavar="FILE",
                   help="simulator scenes YAML (sim backend; default: the shipped scenes.yaml)")


def resolve_tree(args: argparse.Namespace) -> Path:
    """The main tree file ``--trees``/``--tree`` name (checked to exist), else the shipped one."""
    from manigpt_bt import resources

    if getattr(args, "trees", None) is not None:
        return resources.main_tree_in(args.trees)
    if getattr(args, "tree", None) is not None:
        if not Path(args.tree).is_file():
            raise UsageError(f"--tree {args.tree}: no such file")
        return Path(args.tree)
    return resources.default_tree()


def check_resource_files(args: argparse.Namespace) -> None:
    """Fail fast, before seconds of loading, on a --robot or --scenes-file that is not there."""
    for flag in ("robot", "scenes_file"):
        value = getattr(args, flag, None)
        if value is not None and not Path(value).is_file():
            raise UsageError(f"--{flag.replace('_', '-')} {value}: no such file")


def cmd_init(args: argparse.Namespace) -> int:
    from manigpt_bt import resources

    written = resources.write_editable_copies(args.dir, force=args.force)
    for path in written:
        print(path)
    d = args.dir
    print(f"Wrote {len(written)} files. Edit them, then run:\n"
          f"  manigpt-bt run --trees {d / 'trees'} --robot {d / 'robot' / 'robot.yaml'} "
          f"--scenes-file {d / 'scenes' / 'scenes.yaml'}", file=sys.stderr)
    return 0


def _print_event(event: dict, out=sys.stdout) -> None:
    if event.get("type") != "reply":
        return
    action = f"{event['action']}({', '.join(event.get('objects') or [])})"
    outcome = event.get("outcome") or "done"
    note = f"[{action} · confidence {event.get('confidence', 0.0):.2f}" + ("" if outcome == "done" else f" · {outcome}") + "]"
    print(f"robot> {event.get('response', '')}   {note}", file=out, flush=True)


#: The answer to an empty line, given without a turn: nothing was said, so nothing is decided.
NOTHING_HEARD = "I didn't hear anything. What would you like?"


def cmd_run(args: argparse.Namespace) -> int:
    from manigpt_bt.runtime.app import Application, build_services, close_services

    if args.rate_hz <= 0:
        raise UsageError("--rate-hz must be positive")
    tree = resolve_tree(args)
    check_resource_files(args)
    _check_scene(args.scene, args.scenes_file)  # before seconds of loading the simulator and the model
    if args.model and not (Path(args.model) / "config.json").is_file():
        raise UsageError(f"no model at {args.model}: expected {Path(args.model) / 'config.json'}")
    interactive = not args.say
    print(f"Starting the {args.scene} scene in simulation and loading the model …", file=sys.stderr, flush=True)
    services = build_services(backend="sim", scene=args.scene, seed=args.seed, model_dir=args.model,
                              robot_path=args.robot, gui=args.gui, scenes_file=args.scenes_file)
    replies = threading.Semaphore(0)
    services.outbox.subscribe(lambda e: (_print_event(e), replies.release() if e.get("type") == "reply" else None))
    app = None
    stop = threading.Event()
    try:
        app = Application(services, tree)
        ticker = threading.Thread(target=app.run, args=(args.rate_hz, stop), name="tick", daemon=True)
        ticker.start()
        labels = ", ".join(getattr(services.backend, "scene_labels", lambda: [])())
        print(f"You are in {services.scene}. On the table: {labels}.", flush=True)
        if interactive:
            print("Type to talk with the robot; Ctrl-D or 'quit' ends.", flush=True)
            lines = _read_lines()
        else:
            lines = iter(args.say)
        for n, text in enumerate(lines):
            if text.strip().lower() in {"quit", "exit"}:
                break
            if not interactive:
                print(f"you> {text}", flush=True)
            if not text.strip():  # the tree waits for words; nothing said gets an answer at once
                print(f"robot> {NOTHING_HEARD}", flush=True)
                continue
            services.inbox.put(text, turn_id=n)
            # One turn at a time, as in a conversation: wait for this reply before the next line.
            deadline = time.monotonic() + args.turn_timeout
            while not replies.acquire(timeout=0.1):
                if not ticker.is_alive():
                    raise UsageError("the tree stopped unexpectedly")
                if time.monotonic() > deadline:
                    print("robot> (no reply in time)", flush=True)
                    break
    finally:
        stop.set()
        if app is not None:
            app.halt()
            app.close()
        close_services(services)
    return 0


def _check_scene(name: str, scenes_file: Path | None = None) -> None:
    from manigpt_bt.config import did_you_mean
    from manigpt_bt.robot.scenes import load_scenes

    scenes = load_scenes(scenes_file)
    if name not in scenes:
        raise UsageError(f"unknown scene {name!r} (scenes: {', '.join(sorted(scenes))}){did_you_mean(name, scenes)}")


def _read_lines():
    while True:
        try:
            line = input("you> ")
        except EOFError:
            print(file=sys.stderr)
            return
        if line.strip():
            yield line
