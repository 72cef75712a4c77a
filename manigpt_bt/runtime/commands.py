"""``manigpt-bt run``: talk with the simulated (or real) robot in the terminal.

The main job on embedded defaults: the Gen3 in a pybullet kitchen, the shipped model, the
main tree. Lines typed (or given with ``--say``) go to the tree's inbox; the tree ticks in
this thread; replies are printed as the record-turn step emits them.

:func:`add_backend_options` and :func:`runtime_config` are shared with ``manigpt-bt daemon``:
both turn their flags into one :class:`~manigpt_bt.runtime.config.RuntimeConfig` and build the
robot through :func:`manigpt_bt.runtime.factory.build_services`.
"""

from __future__ import annotations

import argparse
import sys
import threading
import time
from pathlib import Path

from manigpt_bt.errors import UsageError
from manigpt_bt.runtime import factory
from manigpt_bt.runtime.config import DetectorSettings, KortexSettings, RuntimeConfig


def add_commands(sub, bench) -> None:
    p = sub.add_parser("run", help="chat with the robot in the terminal (simulation and the shipped model by default)")
    add_backend_options(p)
    p.add_argument("--scene", default="kitchen",
                   help="sim: scenario to load in the simulator (default: kitchen); kortex: how the robot describes the place")
    p.add_argument("--seed", type=int, default=0, help="seed of the object placement (sim)")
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


def add_backend_options(p: argparse.ArgumentParser) -> None:
    """``--backend`` and its settings, and the detector options: the registry's names
    (:mod:`manigpt_bt.runtime.factory`). Shared by ``run`` and ``daemon``; read them with
    :func:`runtime_config`. An unknown name is an argparse error (exit 2) listing the valid ones."""
    p.add_argument("--backend", choices=factory.backend_names(), default="sim",
                   help="; ".join(f"{n}: {c.summary}" for n, c in factory.BACKENDS.items()) + " (default: sim)")
    add_detector_options(p)
    p.add_argument("--kortex-address", default=KortexSettings.address, help="the Gen3's IP address (kortex backend)")
    p.add_argument("--kortex-credentials", type=Path, default=None,
                   help="file with 'user:password' for the arm (mode 600; default Kinova's admin/admin)")
    p.add_argument("--camera", choices=("none", "realsense"), default="none",
                   help="wrist camera of the kortex backend")


def add_detector_options(p: argparse.ArgumentParser, *, default: str | None = None,
                         model_aliases: tuple[str, ...] = ()) -> None:
    """``--detector NAME``, ``--detector-model DIR``, ``--detector-labels``, ``--detector-threshold``."""
    default_text = f"default: {default}" if default else "default: the backend's own: sim for sim, none for kortex"
    p.add_argument("--detector", choices=factory.detector_names(), default=default,
                   help="; ".join(f"{n}: {c.summary}" for n, c in factory.DETECTORS.items()) + f" ({default_text})")
    p.add_argument("--detector-model", *model_aliases, dest="detector_model", type=Path, default=None, metavar="DIR",
                   help="local folder of the detector's weights (owlv2); nothing is downloaded")
    p.add_argument("--detector-labels", default=DetectorSettings.labels, metavar="catalogue|knowledge|FILE",
                   help="the detector's text queries: the scene catalogue's labels (default), every object "
                        "type of the knowledge base, or a file with one label a line (owlv2)")
    p.add_argument("--detector-threshold", type=float, default=DetectorSettings.score_threshold, metavar="SCORE",
                   help=f"lowest detection score kept, in [0, 1] (owlv2; default {DetectorSettings.score_threshold})")


def runtime_config(args: argparse.Namespace, **overrides) -> RuntimeConfig:
    """The :class:`RuntimeConfig` of parsed ``run``/``daemon`` flags (``overrides`` win)."""
    def get(name, default=None):
        return getattr(args, name, default)

    fields = dict(
        backend=get("backend", "sim"), detector=get("detector"), scene=get("scene", "kitchen"), seed=get("seed", 0),
        model_dir=Path(args.model) if get("model") else None, robot_path=get("robot"),
        scenes_file=get("scenes_file"), gui=bool(get("gui", False)),
        detector_settings=DetectorSettings(model_dir=get("detector_model"),
                                           labels=get("detector_labels", DetectorSettings.labels),
                                           score_threshold=get("detector_threshold", DetectorSettings.score_threshold)),
        kortex=KortexSettings(address=get("kortex_address", KortexSettings.address),
                              credentials_file=get("kortex_credentials"), camera=get("camera", "none")))
    fields.update(overrides)
    return RuntimeConfig(**fields)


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


def build_services_showing_progress(config: RuntimeConfig, log=None):
    """:func:`factory.build_services`, with a progress line on stderr for each slow part (model, scene).

    The model is loaded first, as the factory would, then handed to it; ``log`` takes the lines
    instead of stderr (the daemon logs them).
    """
    from manigpt_bt.model import load_policy
    from manigpt_bt.startup import slow_step

    with slow_step("loading the model", log=log):
        policy = load_policy(config.model_dir)
    where = "building the scene" if config.backend == "sim" else f"connecting to the {config.backend} backend"
    with slow_step(where, log=log):
        return factory.build_services(config, policy=policy)


def cmd_run(args: argparse.Namespace) -> int:
    from manigpt_bt.runtime.app import Application

    if args.rate_hz <= 0:
        raise UsageError("--rate-hz must be positive")
    tree = resolve_tree(args)
    check_resource_files(args)
    if args.model and not (Path(args.model) / "config.json").is_file():
        raise UsageError(f"no model at {args.model}: expected {Path(args.model) / 'config.json'}")
    # Names, scene, weights, dependencies: before seconds of loading the simulator and the model.
    config = factory.check(runtime_config(args))
    interactive = not args.say
    where = f"the {args.scene} scene in simulation" if config.backend == "sim" else f"the {config.backend} backend"
    print(f"Starting {where} (detector {config.detector}) …", file=sys.stderr, flush=True)
    services = build_services_showing_progress(config)
    replies = threading.Semaphore(0)
    services.outbox.subscribe(lambda e: (_print_event(e), replies.release() if e.get("type") == "reply" else None))
    app = None
    stop = threading.Event()
    try:
        app = Application(services, tree)
        ticker = threading.Thread(target=app.run, args=(args.rate_hz, stop), name="tick", daemon=True)
        ticker.start()
        labels = ", ".join(getattr(services.backend, "scene_labels", lambda: [])())
        print(f"You are in {services.scene}." + (f" On the table: {labels}." if labels else ""), flush=True)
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
        factory.close_services(services)
    return 0


def _read_lines():
    while True:
        try:
            line = input("you> ")
        except EOFError:
            print(file=sys.stderr)
            return
        if line.strip():
            yield line
