"""Runs the real daemon around the real sim pieces (pybullet arm, sim detector, IK and planning,
the project's trees) with the model replaced by KeywordPolicyDouble, as its own process: for
benchmarking the API while the arm moves before the shipped model exists.

    python tests/daemon/sim_daemon_main.py STATE_DIR [--real-time-factor 1.0]
    manigpt-bt bench api --url "$(jq -r .url STATE_DIR/daemon.json)"
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from app_doubles import KeywordPolicyDouble  # noqa: E402

from manigpt_bt.daemon.config import ApiLimits, DaemonConfig, ListenAddress  # noqa: E402
from manigpt_bt.daemon.conversation import DaemonInbox  # noqa: E402
from manigpt_bt.daemon.logs import configure_json_logging  # noqa: E402
from manigpt_bt.daemon.server import Daemon  # noqa: E402
from manigpt_bt.runtime.app import Application, build_services, close_services  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("state_dir", type=Path)
    parser.add_argument("--real-time-factor", type=float, default=1.0)
    parser.add_argument("--switch-interval-s", type=float, default=None, help="sys.setswitchinterval (s)")
    args = parser.parse_args()
    if args.switch_interval_s:
        sys.setswitchinterval(args.switch_interval_s)
    configure_json_logging("warning")
    services = build_services(policy=KeywordPolicyDouble(), real_time_factor=args.real_time_factor)
    services.inbox = DaemonInbox()
    app = Application(services)
    config = DaemonConfig(listen=ListenAddress("127.0.0.1", 0), state_dir=args.state_dir,
                          limits=ApiLimits(utterances_per_s=10000, utterance_burst=10000))
    daemon = Daemon(config, app, services, backend_name="sim (policy double)",
                    on_close=[app.close, lambda: close_services(services)])
    daemon.start()
    return daemon.serve_until_signalled()


if __name__ == "__main__":
    sys.exit(main())
