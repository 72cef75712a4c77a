"""deploy/manigpt-bt.service stays in step with the command line and the shutdown promise."""

from __future__ import annotations

import configparser
import shlex
from pathlib import Path

from manigpt_bt.cli import build_parser

UNIT = Path(__file__).resolve().parents[2] / "deploy" / "manigpt-bt.service"


def read_unit() -> configparser.ConfigParser:
    parser = configparser.ConfigParser(strict=False, interpolation=None)
    parser.optionxform = str  # systemd keys are case-sensitive
    parser.read_string(UNIT.read_text().replace("\\\n", " "))
    return parser


def test_execstart_is_a_valid_daemon_command_line():
    unit = read_unit()
    argv = shlex.split(unit["Service"]["ExecStart"])
    assert argv[0].endswith("/manigpt-bt") and argv[1] == "daemon"
    argv = [a.replace("${CREDENTIALS_DIRECTORY}", "/run/credentials").replace("${STATE_DIRECTORY}", "/var/lib/x")
            for a in argv[1:]]
    args = build_parser().parse_args(argv)  # exits (SystemExit) on an unknown or malformed flag
    assert args.backend == "kortex" and args.listen.startswith("127.0.0.1:")


def test_stop_and_reload_match_the_daemons_signals():
    service = read_unit()["Service"]
    assert service["KillSignal"] == "SIGTERM"
    assert "-HUP" in service["ExecReload"]
    assert float(service["TimeoutStopSec"]) >= 2.0  # the daemon's own bound is 2 s
    assert service["RestartPreventExitStatus"] == "2"  # usage and config errors
