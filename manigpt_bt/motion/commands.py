"""``manigpt-bt bench ik``, ``bench plan`` and ``bench grasp`` (protocols: manigpt_bt/motion/benchmarks.py)."""

from __future__ import annotations

import argparse
import json
import sys


def add_commands(sub: argparse._SubParsersAction, bench: argparse._SubParsersAction) -> None:
    """Register the motion benchmarks in the ``bench`` group."""
    ik = bench.add_parser("ik", help="IK on random reachable poses: ours beside pybullet's calculateInverseKinematics")
    ik.add_argument("--n", type=int, default=1000, help="number of target poses (default 1000)")
    ik.add_argument("--no-pybullet", action="store_true", help="skip the pybullet comparison")
    _common(ik, _cmd_ik)
    plan = bench.add_parser("plan", help="RRTConnect + simplification + timing between random pairs among clutter")
    plan.add_argument("--n", type=int, default=200, help="number of start/goal pairs (default 200)")
    _common(plan, _cmd_plan)
    grasp = bench.add_parser("grasp", help="fetch every graspable object of random simulated scenes")
    grasp.add_argument("--scenes", type=int, default=20, help="number of random scenes (default 20)")
    grasp.add_argument("--repeats", type=int, default=1,
                       help="run the benchmark this many times with the same seed and report the spread (default 1)")
    _common(grasp, _cmd_grasp)


def _common(parser: argparse.ArgumentParser, func) -> None:
    parser.add_argument("--seed", type=int, default=0, help="random seed of the targets / scenes (default 0)")
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    parser.add_argument("--robot", default=None, help="robot settings YAML (default: the shipped Kinova Gen3 robot.yaml)")
    parser.set_defaults(func=func)


def _positive(value: int, flag: str) -> None:
    from manigpt_bt.errors import UsageError

    if value < 1:
        raise UsageError(f"{flag} must be at least 1, got {value}")


def _emit(result: dict, as_json: bool) -> None:
    if as_json:
        print(json.dumps(result))
        return
    for key, value in result.items():
        if isinstance(value, dict):
            print(f"{key}:")
            for k, v in value.items():
                print(f"  {k}: {v}")
        elif isinstance(value, list):
            print(f"{key}: {len(value)}")
            for item in value:
                print(f"  {item}")
        else:
            print(f"{key}: {value}")


def _robot(args):
    from manigpt_bt.robot.config import load_robot_config

    return load_robot_config(args.robot)


def _cmd_ik(args) -> int:
    from manigpt_bt.motion.benchmarks import bench_ik

    _positive(args.n, "--n")
    _emit(bench_ik(_robot(args), args.n, args.seed, with_pybullet=not args.no_pybullet), args.json)
    return 0


def _cmd_plan(args) -> int:
    from manigpt_bt.motion.benchmarks import bench_plan

    _positive(args.n, "--n")
    _emit(bench_plan(_robot(args), args.n, args.seed), args.json)
    return 0


def _cmd_grasp(args) -> int:
    from manigpt_bt.motion.benchmarks import bench_grasp

    _positive(args.scenes, "--scenes")
    _positive(args.repeats, "--repeats")

    def progress(scene, seed, outcome):
        mark = "ok" if outcome.ok else f"FAILED at {outcome.failed_node}: {outcome.reason}"
        print(f"[{scene} seed {seed}] {outcome.label}: {mark} ({outcome.wall_s:.1f} s wall, "
              f"{outcome.sim_s:.1f} s simulated)", file=sys.stderr, flush=True)

    _emit(bench_grasp(_robot(args), args.scenes, args.seed, progress=progress, repeats=args.repeats), args.json)
    return 0
