"""The ``manigpt-bt`` command line.

Each area of the package contributes its commands from a ``commands`` module with
``add_commands(sub, bench)``: ``sub`` is the top-level subparsers object, ``bench`` the one of
``manigpt-bt bench``. Handlers are set with ``set_defaults(func=...)``, take the parsed
arguments and return an exit status; they import heavy dependencies (torch, pybullet) lazily
so ``manigpt-bt --help`` stays fast.
"""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import os
import sys

from manigpt_bt.errors import ManiGptError

#: The command modules, in the order their commands appear in ``--help``.
COMMAND_MODULES: tuple[str, ...] = (
    "manigpt_bt.runtime.commands",  # run
    "manigpt_bt.tree.commands",  # tree validate/show/behaviours, bench tick
    "manigpt_bt.robot.commands",  # sim, perceive
    "manigpt_bt.motion.commands",  # bench ik/plan/grasp
    "manigpt_bt.data.commands",  # data generate/stats/export-eval
    "manigpt_bt.model.commands",  # train, bench decide
    "manigpt_bt.evaluation.commands",  # eval intents/paper-table/dialogue
    "manigpt_bt.daemon.commands",  # daemon, chat, bench api
)


def available_command_modules() -> list[str]:
    """The command modules present in this installation."""
    out = []
    for name in COMMAND_MODULES:
        try:
            if importlib.util.find_spec(name) is not None:
                out.append(name)
        except ModuleNotFoundError:
            continue
    return out


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="manigpt-bt",
        description="Mani-GPT on a Kinova Gen3: behaviour trees, grasping, dialogue.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    bench_parser = sub.add_parser("bench", help="benchmarks (each prints figures; --json for machines)")
    bench = bench_parser.add_subparsers(dest="bench", metavar="BENCHMARK", required=True)
    for name in available_command_modules():
        importlib.import_module(name).add_commands(sub, bench)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point: parse, dispatch, and turn project errors into a message and an exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command != "train":  # training keeps the libraries' own reports
        from manigpt_bt.startup import quiet_libraries

        quiet_libraries()
    try:
        status = args.func(args)
    except ManiGptError as exc:
        print(f"manigpt-bt: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("manigpt-bt: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # The reader went away (`manigpt-bt tree show … | head`): not an error of ours. Point
        # stdout at /dev/null so the interpreter's final flush does not raise again.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    return int(status or 0)


if __name__ == "__main__":
    sys.exit(main())
