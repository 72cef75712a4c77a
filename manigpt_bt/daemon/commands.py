"""``manigpt-bt daemon``, ``stop``, ``resume``, ``chat`` and ``bench api``."""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import threading
from pathlib import Path

from manigpt_bt.errors import DaemonError, UsageError
from manigpt_bt.runtime.commands import (
    add_backend_options,
    add_resource_options,
    check_resource_files,
    resolve_tree,
    runtime_config,
)

log = logging.getLogger("manigpt_bt.daemon")


def add_commands(sub, bench) -> None:
    p = sub.add_parser("daemon", help="run the robot: tick the tree and serve the local HTTP chat API",
                       description="Tick the behaviour tree at a fixed rate and serve the chat API "
                                   "(docs/daemon.md). SIGTERM stops safely, SIGHUP reloads the trees.")
    add_backend_options(p)  # --backend, --detector/--detector-model/..., --kortex-address/-credentials, --camera
    p.add_argument("--scene", default="kitchen", help="scene name (sim backend) or description of the place (kortex)")
    p.add_argument("--seed", type=int, default=0, help="scene layout seed (sim backend)")
    add_resource_options(p)  # --trees DIR / --tree FILE, --robot FILE, --scenes-file FILE
    p.add_argument("--model", default=None, help="model directory (default: the shipped model)")
    p.add_argument("--listen", default="127.0.0.1:8765",
                   help="HOST:PORT to serve on; non-loopback needs --token-file (port 0: any free port)")
    p.add_argument("--state-dir", type=Path, default=Path("state"),
                   help="where turns (SQLite) and the daemon's lock and info files live")
    p.add_argument("--token-file", type=Path, default=None, help="file holding the bearer token (mode 600)")
    p.add_argument("--rate-hz", type=float, default=30.0, help="tree ticks per second")
    p.add_argument("--utterance-rate", type=float, default=2.0, help="utterances per second per client (refill)")
    p.add_argument("--utterance-burst", type=int, default=20, help="utterances a client may send at once")
    p.add_argument("--resume-turns", type=int, default=50, help="finished turns given back to the tree on start")
    p.add_argument("--allow-host", action="append", default=[], metavar="NAME",
                   help="a host name clients use besides the listen address and loopback (repeatable)")
    p.add_argument("--allow-origin", action="append", default=[], metavar="ORIGIN",
                   help="a web origin (scheme://host:port) whose pages may call the API (repeatable)")
    p.add_argument("--log-level", default="info", choices=("debug", "info", "warning", "error"))
    p.set_defaults(func=cmd_daemon)

    s = sub.add_parser("stop", help="stop the arm now, without HTTP (the daemon's stop socket, or SIGUSR1)",
                       description="Stop the arm of the daemon using STATE_DIR and latch: it takes no turn and "
                                   "makes no motion until `manigpt-bt resume`. Needs no token and no free HTTP "
                                   "connection: it connects to STATE_DIR/stop.sock, or signals the daemon's pid.")
    s.add_argument("--state-dir", type=Path, default=Path("state"), help="the daemon's --state-dir")
    s.add_argument("--timeout", type=float, default=5.0, help="seconds to wait for the daemon's answer")
    s.set_defaults(func=cmd_stop)

    r = sub.add_parser("resume", help="release the stop latch: the robot takes turns and moves again",
                       description="POST /v1/resume to the daemon (its URL from --url or STATE_DIR/daemon.json).")
    r.add_argument("--state-dir", type=Path, default=Path("state"), help="the daemon's --state-dir")
    r.add_argument("--url", default=None, help="the daemon's URL (default: from STATE_DIR/daemon.json)")
    r.add_argument("--token-file", type=Path, default=None, help="file holding the bearer token")
    r.set_defaults(func=cmd_resume)

    c = sub.add_parser("chat", help="talk to a running daemon from the terminal",
                       description="Type to the robot; its replies appear as they come. "
                                   "Lines starting with / are commands: /stop /resume /status /history /quit "
                                   "(start a line with // to say something that begins with /).")
    c.add_argument("--url", default=None, help="the daemon (default http://127.0.0.1:8765, or $MANIGPT_URL)")
    c.add_argument("--token-file", type=Path, default=None, help="file holding the bearer token")
    c.add_argument("-m", "--message", action="append", default=[],
                   help="say this, print the reply, and exit (repeatable; no interactive prompt)")
    c.add_argument("--timeout", type=float, default=120.0, help="seconds to wait for each reply with -m")
    c.set_defaults(func=cmd_chat)

    b = bench.add_parser("api", help="p95 latency of GET /v1/status and of accepting an utterance while a turn runs")
    b.add_argument("--url", default=None, help="bench this running daemon instead of starting one")
    b.add_argument("--token-file", type=Path, default=None, help="bearer token of the daemon at --url")
    b.add_argument("--requests", type=int, default=200, help="requests per figure")
    b.add_argument("--scene", default="kitchen", help="scene of the sim daemon started for the benchmark")
    b.add_argument("--model", default=None, help="model directory of the daemon started for the benchmark")
    b.add_argument("--json", action="store_true", help="print JSON")
    b.set_defaults(func=cmd_bench_api)


# -- daemon -------------------------------------------------------------------------------
def cmd_daemon(args: argparse.Namespace) -> int:
    from manigpt_bt.daemon.config import ApiLimits, DaemonConfig, ListenAddress
    from manigpt_bt.daemon.logs import configure_json_logging
    from manigpt_bt.daemon.server import Daemon

    tree = resolve_tree(args)  # a missing --trees/--tree file fails here, before anything loads
    check_resource_files(args)
    config = DaemonConfig(
        listen=ListenAddress.parse(args.listen), state_dir=args.state_dir, token_file=args.token_file,
        tree_path=tree, rate_hz=args.rate_hz, resume_turns=args.resume_turns,
        limits=ApiLimits(utterances_per_s=args.utterance_rate, utterance_burst=args.utterance_burst),
        allowed_hosts=tuple(args.allow_host), allowed_origins=tuple(args.allow_origin))
    # Refuse bad settings before loading a model or connecting to an arm.
    config.validate()
    from manigpt_bt.runtime import factory

    factory.check(runtime_config(args))  # backend and detector names, scene, weights, kortex_api
    if args.token_file:
        from manigpt_bt.daemon.auth import load_token

        load_token(args.token_file)
    from manigpt_bt.daemon.store import TurnStore

    TurnStore.check(args.state_dir)  # a damaged store: one clear line, exit 2, the file untouched
    configure_json_logging(args.log_level)
    services, app, closers = _build_runtime(args, tree)
    daemon = Daemon(config, app, services, backend_name=args.backend, on_close=closers)
    try:
        daemon.start()
    except BaseException:
        for close in closers:
            close()
        raise
    status = daemon.serve_until_signalled()
    _exit_without_waiting_for_workers(status)
    return status


def _build_runtime(args: argparse.Namespace, tree: Path):
    """The services (through the one factory every backend comes from) and the tree runtime; the
    callables that release them on shutdown, in order."""
    try:
        from manigpt_bt.runtime.app import Application
    except ImportError as exc:
        raise DaemonError(f"the tree runtime (manigpt_bt.runtime.app) is not available: {exc}") from None
    from manigpt_bt.daemon.conversation import DaemonInbox
    from manigpt_bt.daemon.logs import log_event
    from manigpt_bt.runtime.commands import build_services_showing_progress
    from manigpt_bt.runtime.factory import close_services

    starting = logging.getLogger("manigpt_bt.daemon.start")
    services = build_services_showing_progress(
        runtime_config(args), log=lambda line: log_event(starting, logging.INFO, "starting", line))
    # Before the tree is built: its wait_for_utterance takes the inbox in setup().
    services.inbox = DaemonInbox()
    try:
        app = Application(services, tree)
    except BaseException:
        close_services(services)
        raise
    return services, app, [app.close, lambda: close_services(services)]


def _exit_without_waiting_for_workers(status: int) -> None:
    """Leave the process now: the daemon has shut down and everything is on disk.

    Python's own exit would still wait for worker threads (a decision in flight takes
    seconds) and tear down torch and the simulator module by module — measured: 8 s after a
    21 ms shutdown with the sim backend and the model loaded. SIGTERM promises 2 s.
    """
    busy = [t.name for t in threading.enumerate() if t is not threading.current_thread() and not t.daemon
            and t.is_alive()]
    log.info("exiting", extra={"fields": {"event": "exit", "status": status, "busy_threads": busy}})
    for handler in logging.getLogger().handlers:
        handler.flush()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(status)


# -- stop and resume ----------------------------------------------------------------------
def cmd_stop(args: argparse.Namespace) -> int:
    """Stop through the Unix socket; if there is none (or it does not answer), SIGUSR1 to the pid."""
    import signal
    import socket

    from manigpt_bt.daemon.server import STOP_SOCKET

    path = args.state_dir / STOP_SOCKET
    socket_error = "no stop socket"
    if path.exists():
        try:
            with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as sock:
                sock.settimeout(args.timeout)
                sock.connect(str(path))  # the connection itself is the stop
                answer = b""
                while chunk := sock.recv(4096):
                    answer += chunk
            result = json.loads(answer.decode() or "{}")
        except (OSError, ValueError) as exc:
            socket_error = f"the stop socket {path} failed: {exc}"
        else:
            if result.get("stopped"):
                print(f"stopped (latched; `manigpt-bt resume --state-dir {args.state_dir}` to move again)")
                return 0
            print(f"manigpt-bt: the daemon could not stop everything: {result.get('error')}", file=sys.stderr)
            return 1
    pid = _daemon_pid(args.state_dir)
    if pid is None:
        raise DaemonError(f"no daemon found in {args.state_dir} ({socket_error}, no pid in daemon.lock)")
    try:
        os.kill(pid, signal.SIGUSR1)
    except OSError as exc:
        raise DaemonError(f"cannot signal the daemon (pid {pid}): {exc.strerror or exc}") from None
    print(f"sent SIGUSR1 (stop) to the daemon, pid {pid} ({socket_error}); check GET /v1/status")
    return 0


def _daemon_pid(state_dir: Path) -> int | None:
    try:
        text = (state_dir / "daemon.lock").read_text().strip()
    except OSError:
        return None
    return int(text) if text.isdigit() else None


def cmd_resume(args: argparse.Namespace) -> int:
    url = args.url
    if url is None:
        try:
            url = json.loads((args.state_dir / "daemon.json").read_text())["url"]
        except (OSError, ValueError, KeyError):
            raise DaemonError(f"no running daemon found in {args.state_dir} (no daemon.json); give --url") from None
    result = _client(url, args.token_file).resume()
    print("resumed" if result.get("was_stopped") else "resumed (it was not stopped)")
    return 0


# -- chat ---------------------------------------------------------------------------------
def _client(url: str | None, token_file: Path | None):
    from manigpt_bt.daemon.auth import load_token
    from manigpt_bt.daemon.client import DEFAULT_URL, ApiClient

    token = load_token(token_file) if token_file else None
    return ApiClient(url or os.environ.get("MANIGPT_URL") or DEFAULT_URL, token=token)


def _describe(turn: dict) -> str:
    action = turn.get("action") or "?"
    objects = ", ".join(turn.get("objects") or [])
    confidence = turn.get("confidence")
    tail = f"{action}({objects})"
    if isinstance(confidence, int | float):
        tail += f" {confidence:.2f}"
    if turn.get("outcome") not in (None, "done"):
        tail += f"; {turn['outcome']}"
    return f"robot> {turn.get('response') or ''}   [{tail}]"


def cmd_chat(args: argparse.Namespace) -> int:
    client = _client(args.url, args.token_file)
    code, health = client.health()
    if code not in (200, 503):
        raise DaemonError(f"{client.url} does not look like a manigpt-bt daemon (healthz answered {code})")
    if args.message:
        for text in args.message:
            turn = client.wait_for_turn(client.say(text), timeout_s=args.timeout)
            print(_describe(turn), flush=True)
        return 0
    return _interactive_chat(client, health)


def _interactive_chat(client, health: dict) -> int:
    from manigpt_bt.daemon.client import ApiRequestError

    print(f"connected to {client.url}{'' if health.get('ok') else ' (the robot reports a problem: /status)'}; "
          "/quit to leave, /stop halts the arm", flush=True)

    def follow() -> None:
        try:
            for event in client.events():
                if event.type == "reply":
                    print(f"\n{_describe(event.data)}\nyou> ", end="", flush=True)
                elif event.type == "stop":
                    print("\n[the arm was stopped; /resume to go on]\nyou> ", end="", flush=True)
                elif event.type == "resume":
                    print("\n[resumed]\nyou> ", end="", flush=True)
                elif event.type == "daemon" and event.data.get("state") == "stopping":
                    print("\n[the daemon is stopping]", flush=True)
        except DaemonError as exc:
            print(f"\n[event stream ended: {exc}]", flush=True)

    threading.Thread(target=follow, name="events", daemon=True).start()
    while True:
        try:
            line = input("you> ").strip()
        except (EOFError, KeyboardInterrupt):
            print()
            return 0
        if not line:
            continue
        try:
            if line.startswith("//"):
                client.say(line[1:])
            elif line.startswith("/"):
                if _chat_command(client, line) == "quit":
                    return 0
            else:
                client.say(line)
        except ApiRequestError as exc:
            print(f"[{exc}]", flush=True)


def _chat_command(client, line: str) -> str | None:
    command = line.split()[0]
    if command in ("/quit", "/exit"):
        return "quit"
    if command == "/stop":
        print(f"[{'stopped' if client.stop()['stopped'] else 'the halt failed'}]", flush=True)
    elif command == "/resume":
        client.resume()
        print("[resumed]", flush=True)
    elif command == "/status":
        status = client.status()
        print(json.dumps({k: status.get(k) for k in ("action", "objects")} | {"daemon": status.get("daemon")},
                         indent=2), flush=True)
    elif command == "/history":
        for turn in client.history(limit=20):
            print(f"you> {turn['text']}\n{_describe(turn)}", flush=True)
    else:
        print("[commands: /stop /resume /status /history /quit; start with // to say a line beginning with /]",
              flush=True)
    return None


# -- bench api ----------------------------------------------------------------------------
def cmd_bench_api(args: argparse.Namespace) -> int:
    from manigpt_bt.daemon.bench import P95_FLOOR_MS, DaemonUnderTest, measure

    if args.requests < 10:
        raise UsageError("--requests must be at least 10")
    shutdown_s = None
    if args.url:
        result = measure(_client(args.url, args.token_file), args.requests)
        result["daemon"] = args.url
    else:
        daemon_args = ["--backend", "sim", "--scene", args.scene]
        if args.model:
            daemon_args += ["--model", args.model]
        under_test = DaemonUnderTest(daemon_args)
        try:
            result = measure(_client(under_test.url, None), args.requests)
        finally:
            shutdown_s = under_test.close()
        result["daemon"] = f"sim scene {args.scene} (started for the benchmark)"
        result["sigterm_exit_s"] = round(shutdown_s, 3) if shutdown_s is not None else None
    result["cpus"] = os.cpu_count()
    passed = result["status"]["p95_ms"] <= P95_FLOOR_MS and result["utterance"]["p95_ms"] <= P95_FLOOR_MS
    result["floor_met"] = passed
    if args.json:
        print(json.dumps(result))
    else:
        for name in ("status", "utterance"):
            f = result[name]
            label = "GET /v1/status" if name == "status" else "POST /v1/utterances"
            print(f"{label:<22} n={f['requests']}  p50 {f['p50_ms']:.2f} ms  p95 {f['p95_ms']:.2f} ms  "
                  f"p99 {f['p99_ms']:.2f} ms  max {f['max_ms']:.2f} ms")
        print(f"turn running throughout: {result['turn_running_throughout']}; floor p95 <= {P95_FLOOR_MS} ms: "
              f"{'met' if passed else 'NOT met'}")
        if shutdown_s is not None:
            print(f"SIGTERM to exit: {shutdown_s:.3f} s")
    return 0 if passed else 1
