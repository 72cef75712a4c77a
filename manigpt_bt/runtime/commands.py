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
    p.add_argument("--model", default=None, help="model folder (default: the shipped embedded model)")
    p.add_argument("--tree", default=None, help="main tree YAML (default: trees/manigpt.yaml)")
    p.add_argument("--robot", default=None, help="robot settings YAML (default: robots/kinova_gen3/robot.yaml)")
    p.add_argument("--gui", action="store_true", help="open the pybullet window (needs a display)")
    p.add_argument("--rate-hz", type=float, default=50.0, help="tick rate of the tree")
    p.add_argument("--say", action="append", default=[], metavar="TEXT",
                   help="say this instead of reading the terminal (repeatable); exits after the last reply")
    p.add_argument("--turn-timeout", type=float, default=120.0,
                   help="seconds to wait for one reply before giving up (s)")
    p.set_defaults(func=cmd_run)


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
    from manigpt_bt.runtime.app import DEFAULT_TREE, Application, build_services, close_services

    if args.rate_hz <= 0:
        raise UsageError("--rate-hz must be positive")
    _check_scene(args.scene)  # before seconds of loading the simulator and the model
    if args.model and not (Path(args.model) / "config.json").is_file():
        raise UsageError(f"no model at {args.model}: expected {Path(args.model) / 'config.json'}")
    interactive = not args.say
    print(f"Starting the {args.scene} scene in simulation and loading the model …", file=sys.stderr, flush=True)
    services = build_services(backend="sim", scene=args.scene, seed=args.seed, model_dir=args.model,
                              robot_path=args.robot, gui=args.gui)
    replies = threading.Semaphore(0)
    services.outbox.subscribe(lambda e: (_print_event(e), replies.release() if e.get("type") == "reply" else None))
    app = None
    stop = threading.Event()
    try:
        app = Application(services, args.tree or DEFAULT_TREE)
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


def _check_scene(name: str) -> None:
    from manigpt_bt.config import did_you_mean
    from manigpt_bt.robot.scenes import load_scenes

    scenes = load_scenes()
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
