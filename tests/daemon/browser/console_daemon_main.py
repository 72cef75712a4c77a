"""The daemon the console's browser tests talk to: the real pybullet arm, sim detector, IK and
planning, the project's trees and the real HTTP API; only the model is a double.

    python tests/daemon/browser/console_daemon_main.py STATE_DIR [--token-file F] [--burst N]
        [--real-time-factor X] [--scene kitchen] [--seed 0]

The daemon writes ``STATE_DIR/daemon.json`` (its URL) once it listens, and stops on SIGTERM.
The policy double (:class:`ConsolePolicyDouble`) confirms a vague need, so the console's yes/no
buttons have an offer to answer.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from manigpt_bt.actions import Action
from manigpt_bt.daemon.config import ApiLimits, DaemonConfig, ListenAddress
from manigpt_bt.daemon.conversation import DaemonInbox
from manigpt_bt.daemon.logs import configure_json_logging
from manigpt_bt.daemon.server import Daemon
from manigpt_bt.model.policy import Decision

#: Words that make the double offer something instead of grasping it.
VAGUE_NEEDS = ("thirsty", "hungry", "something")


class ConsolePolicyDouble:
    """Keyword decisions, enough to drive every part of the console.

    'hurt' → refuse; 'yes'/'no' right after an offer → grasp it / respond; a vague need
    ('thirsty', 'hungry', 'something') → confirm the first object in view; a label in view
    named → grasp it; anything else → respond. Replies say what was decided.
    """

    def decide(self, ctx):
        query = ctx.query.lower().strip()
        offered = _last_offer(ctx.history)
        if "hurt" in query:
            return Decision(Action("refuse"), 0.95)
        if offered is not None and query.startswith(("yes", "no")):
            if query.startswith("yes"):
                return Decision(Action("grasp", (offered,)), 0.88)
            return Decision(Action("respond"), 0.8)
        for label in sorted(ctx.objects, key=len, reverse=True):  # "water bottle" before "bottle"
            if label.lower() in query:
                return Decision(Action("grasp", (label,)), 0.9)
        if any(word in query for word in VAGUE_NEEDS) and ctx.objects:
            return Decision(Action("confirm", (ctx.objects[0],)), 0.55)
        return Decision(Action("respond"), 0.6)

    def reply(self, ctx, action, outcome):
        if action.name == "grasp":
            return f"Here is the {action.objects[0]}." if outcome == "done" else f"I could not: {outcome}."
        if action.name == "confirm":
            return f"Would you like the {action.objects[0]}?"
        if action.name == "refuse":
            return "I will not help with that."
        if _last_offer(ctx.history) is not None and ctx.query.lower().startswith("no"):
            return "All right, I will leave it."
        return f"I can see {', '.join(ctx.objects) or 'nothing'}."


def _last_offer(history) -> str | None:
    if not history:
        return None
    last = history[-1]
    action = str(getattr(last, "action", "") or "")
    if action.startswith("confirm(") and action.endswith(")"):
        return action[len("confirm("):-1].split(",")[0].strip() or None
    return None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("state_dir", type=Path)
    parser.add_argument("--token-file", type=Path, default=None)
    parser.add_argument("--burst", type=int, default=100, help="utterances a client may send at once")
    parser.add_argument("--real-time-factor", type=float, default=1.0, help="1: real time; 0: as fast as it can")
    parser.add_argument("--scene", default="kitchen")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    configure_json_logging("info")

    from manigpt_bt.runtime.app import Application, build_services, close_services

    services = build_services(scene=args.scene, seed=args.seed, policy=ConsolePolicyDouble(),
                              real_time_factor=args.real_time_factor)
    services.inbox = DaemonInbox()
    app = Application(services)
    config = DaemonConfig(listen=ListenAddress("127.0.0.1", 0), state_dir=args.state_dir, rate_hz=30.0,
                          token_file=args.token_file,
                          limits=ApiLimits(utterances_per_s=max(1.0, args.burst / 10), utterance_burst=args.burst))
    daemon = Daemon(config, app, services, backend_name="sim",
                    on_close=[app.close, lambda: close_services(services)])
    daemon.start()
    return daemon.serve_until_signalled()


if __name__ == "__main__":
    sys.exit(main())
