"""Runs the real daemon around the FakeApplication double, as its own process (for signal tests).

    python tests/daemon/fake_daemon_main.py STATE_DIR [--turn-s S] [--tree F] [--token-file F]
        [--max-connections N] [--header-timeout-s S] [--allow-host NAME]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from doubles import FakeApplication  # noqa: E402

from manigpt_bt.daemon.config import ApiLimits, DaemonConfig, ListenAddress  # noqa: E402
from manigpt_bt.daemon.conversation import DaemonInbox  # noqa: E402
from manigpt_bt.daemon.logs import configure_json_logging  # noqa: E402
from manigpt_bt.daemon.server import Daemon  # noqa: E402
from manigpt_bt.runtime.services import Services  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("state_dir", type=Path)
    parser.add_argument("--turn-s", type=float, default=0.0)
    parser.add_argument("--tree", type=Path, default=Path("tree.yaml"))
    parser.add_argument("--token-file", type=Path, default=None)
    parser.add_argument("--max-connections", type=int, default=64)
    parser.add_argument("--header-timeout-s", type=float, default=10.0)
    parser.add_argument("--allow-host", action="append", default=[])
    args = parser.parse_args()
    configure_json_logging("info")
    services = Services(executor=None, inbox=DaemonInbox())
    app = FakeApplication(services, args.tree, turn_s=args.turn_s)
    config = DaemonConfig(listen=ListenAddress("127.0.0.1", 0), state_dir=args.state_dir, tree_path=args.tree,
                          token_file=args.token_file, rate_hz=50.0, allowed_hosts=tuple(args.allow_host),
                          limits=ApiLimits(utterances_per_s=1000.0, utterance_burst=1000,
                                           max_connections=args.max_connections,
                                           header_timeout_s=args.header_timeout_s))
    daemon = Daemon(config, app, services, backend_name="fake")
    daemon.start()
    return daemon.serve_until_signalled()


if __name__ == "__main__":
    sys.exit(main())
