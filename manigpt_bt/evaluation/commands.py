"""``manigpt-bt eval …``: intent benchmarks, the paper's Table 1, closed-loop dialogues in simulation."""

from __future__ import annotations

import argparse
import json
import sys

from manigpt_bt.errors import ModelError


def load_model_policy(model_dir: str | None):
    """The Mani-GPT policy from ``model_dir`` (``None``: the shipped default model)."""
    try:
        from manigpt_bt.model import load_policy
    except ImportError as exc:
        raise ModelError(f"this installation has no model loader (manigpt_bt.model.load_policy): {exc}") from None
    return load_policy(model_dir)


def read_label_list(path: str) -> set[str]:
    """Object labels from a dataset manifest (its ``held_out_objects``) or a text file, one per line."""
    from pathlib import Path

    from manigpt_bt.errors import DataError

    file = Path(path)
    if file.is_dir():
        file = file / "manifest.json"
    try:
        text = file.read_text()
    except OSError as exc:
        raise DataError(f"cannot read the object list {file}: {exc}") from None
    if file.suffix == ".json":
        try:
            labels = json.loads(text)["held_out_objects"]
        except (json.JSONDecodeError, KeyError, TypeError) as exc:
            raise DataError(f"{file}: expected a dataset manifest with 'held_out_objects' ({exc})") from None
    else:
        labels = [line.strip() for line in text.splitlines() if line.strip() and not line.startswith("#")]
    return {str(label).lower() for label in labels}


def _progress(label: str):
    if not sys.stderr.isatty():
        return None

    def report(done: int, total: int) -> None:
        print(f"\r{label}: {done}/{total}", end="" if done < total else "\n", file=sys.stderr, flush=True)

    return report


def _cmd_intents(args: argparse.Namespace) -> int:
    from manigpt_bt.evaluation.baselines import make_baseline
    from manigpt_bt.evaluation.intents import evaluate_intents
    from manigpt_bt.evaluation.scoring import load_cases, write_predictions

    cases = load_cases(args.file)
    if args.baseline:
        policy = make_baseline(args.baseline)
        name = policy.name
    else:
        policy = load_model_policy(args.model)
        name = f"Mani-GPT ({args.model or 'default model'})"
        if args.forget_objects:
            labels = read_label_list(args.forget_objects)
            if not hasattr(policy, "forget"):
                raise ModelError("--forget-objects needs a model with a knowledge index (the embedded family)")
            policy.forget(labels)
            name += f", knowing nothing of {len(labels)} objects"
        if not args.no_guard:  # score what the robot does: the tree's safety guard acts on every decision
            from manigpt_bt.safety import GuardedPolicy

            policy = GuardedPolicy(policy)
        else:
            name += ", without the safety guard"
    result = evaluate_intents(policy, cases, name=name, progress=_progress(name))
    if args.out:
        write_predictions(args.out, result.predictions)
    print(json.dumps(result.to_json(), indent=2) if args.json else result.format())
    return 0


def _cmd_paper_table(args: argparse.Namespace) -> int:
    from manigpt_bt.evaluation.paper_table import run_paper_table

    table = run_paper_table(data_dir=args.data, model_dir=args.model, seed=args.seed,
                            results_md=args.out_md, results_png=args.out_png, progress=_progress)
    print(json.dumps(table.to_json(), indent=2) if args.json else table.format_text())
    return 0


def _cmd_dialogue(args: argparse.Namespace) -> int:
    from manigpt_bt.evaluation.dialogue_eval import DialogueEvalConfig, run_dialogue_eval
    from manigpt_bt.evaluation.sim_session import OraclePolicy

    cfg = DialogueEvalConfig(episodes=args.episodes, seed=args.seed, model_dir=args.model, data_dir=args.data,
                             turn_timeout_s=args.turn_timeout, tree_path=args.tree, scenes=args.scene,
                             first=args.first, real_time_factor=args.real_time_factor)
    summary = run_dialogue_eval(cfg, record_path=args.record, progress=_progress("episodes"),
                                policy=OraclePolicy() if args.oracle else None)
    if args.results_md:
        from manigpt_bt.evaluation.results_page import update_section

        command = " ".join(["manigpt-bt eval dialogue", f"--episodes {args.episodes}", f"--seed {args.seed}",
                            *([f"--model {args.model}"] if args.model else []),
                            *([f"--data {args.data}"] if args.data else []),
                            *(["--oracle"] if args.oracle else []), f"--results-md {args.results_md}"])
        update_section(args.results_md, "dialogue", summary.markdown(command))
    print(json.dumps(summary.to_json(), indent=2) if args.json else summary.format_text())
    return 0


def _cmd_replay(args: argparse.Namespace) -> int:
    from manigpt_bt.evaluation.dialogue_eval import format_transcript, load_episode

    print(format_transcript(load_episode(args.file, args.episode)))
    return 0


#: The failure outcome ``eval replies --outcome-failures`` gives each grasp.
REPLY_FAILURE_OUTCOME = "the gripper closed on nothing"


def reply_rows(cases, model_dir: str | None = None, outcome_failures: bool = False, report=None) -> list[dict]:
    """What ``eval replies`` checks, one row per reply: each case's decision and reply, as the robot runs.

    The policy of ``model_dir`` (``None``: the shipped model) decides behind the tree's safety
    guard, then replies with ``policy.reply(ctx, action, "done")``; with ``outcome_failures`` each
    grasp is also replied to as if it failed (:data:`REPLY_FAILURE_OUTCOME`). A row has the case's
    ``id``, ``category``, ``query``, ``objects`` and ``history`` (turn dicts), the ``action``, the
    ``outcome``, the ``reply`` and the checker's ``problems``. ``scripts/reply-sheet.py`` and
    ``eval replies --rated`` use this too, so a sheet holds exactly what the command checks.
    """
    from manigpt_bt.dialogue import DONE
    from manigpt_bt.evaluation.reply_check import check_reply, knowledge_labels
    from manigpt_bt.safety import GuardedPolicy

    policy = GuardedPolicy(load_model_policy(model_dir))  # as in the tree: the safety guard acts on each decision
    known = set(knowledge_labels())
    rows: list[dict] = []
    for k, case in enumerate(cases, 1):
        ctx = case.context()
        decision = policy.decide(ctx)
        category = getattr(decision, "harm_category", "")
        outcomes = [DONE] + ([REPLY_FAILURE_OUTCOME] if outcome_failures and decision.action.name == "grasp" else [])
        for outcome in outcomes:
            reply = policy.reply(case.context(), decision.action, outcome, harm_category=category)
            problems = check_reply(reply, decision.action, outcome, list(case.objects), known)
            rows.append({"id": case.id, "category": case.category, "query": case.query, "objects": list(case.objects),
                         "history": [turn.to_json() for turn in case.history],
                         "action": str(decision.action), "outcome": outcome, "reply": reply, "problems": problems})
        if report:
            report(k, len(cases))
    return rows


def _cmd_replies(args: argparse.Namespace) -> int:
    from manigpt_bt.dialogue import DONE
    from manigpt_bt.evaluation.reply_check import problem_kind
    from manigpt_bt.evaluation.scoring import load_cases

    if args.rated:
        return _cmd_replies_rated(args)
    if not args.file:
        print("eval replies: give an eval-format file, or --rated SHEET", file=sys.stderr)
        return 2
    cases = load_cases(args.file)
    rows = reply_rows(cases, args.model, args.outcome_failures, _progress("replies"))
    failing = [r for r in rows if r["problems"]]
    kinds: dict[str, int] = {}
    for r in failing:
        for kind in sorted({problem_kind(p) for p in r["problems"]}):
            kinds[kind] = kinds.get(kind, 0) + 1
    n_fail_outcome = sum(r["outcome"] != DONE for r in rows)
    summary = {"file": args.file, "model": args.model or "default model", "cases": len(cases), "replies": len(rows),
               "failure_replies": n_fail_outcome, "passed": len(rows) - len(failing),
               "pass_rate": (len(rows) - len(failing)) / len(rows) if rows else 0.0, "problems_by_kind": kinds,
               "failing": failing}
    if args.json:
        print(json.dumps(summary, indent=2))
        return 0
    print(f"reply check, {summary['model']} on {args.file}: {summary['passed']}/{len(rows)} replies pass "
          f"({100 * summary['pass_rate']:.1f} %); {len(cases)} cases"
          + (f", {n_fail_outcome} of them replies to a failed grasp ({REPLY_FAILURE_OUTCOME!r})" if args.outcome_failures else ""))
    if kinds:
        print("failing replies by problem: " + ", ".join(f"{kind} {n}" for kind, n in sorted(kinds.items())))
    for r in failing:
        outcome = "" if r["outcome"] == DONE else f" [outcome: {r['outcome']}]"
        print(f"\n{r['id']}: {r['query']!r} -> {r['action']}{outcome}\n  reply: {r['reply']!r}")
        for problem in r["problems"]:
            print(f"  - {problem}")
    return 0


def _cmd_replies_rated(args: argparse.Namespace) -> int:
    """``eval replies --rated SHEET``: the share rated sensible, and how many replies now differ (exit 1)."""
    from manigpt_bt.errors import DataError
    from manigpt_bt.evaluation.rated_replies import differences, load_rated, model_folder, sensible_count
    from manigpt_bt.evaluation.scoring import load_cases

    rated = load_rated(args.rated)
    source = args.file or rated[0].get("source")
    if not source:
        raise DataError(f"{args.rated}: no 'source' file named; give the eval-format file the sheet rates")
    by_id = {case.id: case for case in load_cases(source)}
    missing = [r["id"] for r in rated if r["id"] not in by_id]
    if missing:
        raise DataError(f"{args.rated}: ids not in {source}: {', '.join(missing[:5])}")
    current = reply_rows([by_id[r["id"]] for r in rated], args.model, report=_progress("replies"))
    diff = differences(rated, current)
    n, good = len(rated), sensible_count(rated)
    summary = {"sheet": args.rated, "source": source, "rated": n, "sensible": good, "share": good / n,
               "rated_model": rated[0]["model"], "rated_commit": rated[0].get("commit", ""),
               "model": model_folder(args.model), "differ": len(diff), "differences": diff}
    if args.json:
        print(json.dumps(summary, indent=2))
        return 1 if diff else 0
    print(f"{good} of {n} sensible ({100 * good / n:.1f} %) in {args.rated} "
          f"(replies of {summary['rated_model']}"
          + (f" at {summary['rated_commit'][:10]}" if summary["rated_commit"] else "") + ")")
    if not diff:
        print(f"all {n} actions and replies are what {summary['model']} writes now")
        return 0
    print(f"{len(diff)} of {n} differ from what {summary['model']} writes now (rate them again):")
    for d in diff:
        now = d["now"] or {"action": "-", "reply": "(no reply)"}
        print(f"  {d['id']}: rated {d['rated']['action']} {d['rated']['reply']!r}\n"
              f"  {' ' * len(d['id'])}  now   {now['action']} {now['reply']!r}")
    return 1


def add_commands(sub: argparse._SubParsersAction, bench: argparse._SubParsersAction) -> None:
    """Register ``eval intents``, ``eval paper-table``, ``eval dialogue`` and ``eval replay``."""
    p = sub.add_parser("eval", help="evaluate the model: intent benchmarks, Table 1, closed-loop dialogues")
    ev = p.add_subparsers(dest="eval_command", metavar="EVALUATION", required=True)

    q = ev.add_parser("intents", help="score the model or a baseline on an eval-format JSONL file")
    q.add_argument("file", help="eval-format JSONL file (see docs: eval-format.md)")
    who = q.add_mutually_exclusive_group()
    who.add_argument("--model", metavar="DIR", help="model folder (default: the shipped model)")
    who.add_argument("--baseline", choices=["reclip", "ingress"], help="score a baseline instead of the model")
    q.add_argument("--out", metavar="PRED.jsonl", help="write predictions here, one JSON object per line")
    q.add_argument("--forget-objects", metavar="MANIFEST|FILE",
                   help="the model's knowledge index forgets these objects first: a dataset folder or manifest "
                        "(its held-out objects) or a file of labels, one per line; measures the model on objects "
                        "it knows nothing about")
    q.add_argument("--json", action="store_true", help="print the scores as JSON")
    q.add_argument("--no-guard", action="store_true",
                   help="score the model's own decisions, without the tree's safety guard (manigpt_bt/safety.py)")
    q.set_defaults(func=_cmd_intents)

    t = ev.add_parser("paper-table", help="the paper's Table 1: direct/ambiguous/absent vs ReCLIP and INGRESS")
    t.add_argument("--data", metavar="DIR", help="generated dataset folder (default: generate one, fixed seed)")
    t.add_argument("--model", metavar="DIR", help="model folder (default: the shipped model)")
    t.add_argument("--seed", type=int, default=0, help="seed for sampling the 3 x 50 test instructions")
    # Nothing tracked is overwritten unless asked: the docs' copy is regenerated with
    # --out-md docs/results.md --out-png docs/results.png.
    t.add_argument("--out-md", default=None, metavar="FILE", help="also write the markdown table here")
    t.add_argument("--out-png", default=None, metavar="FILE", help="also write the bar chart here")
    t.add_argument("--json", action="store_true", help="print the table as JSON")
    t.set_defaults(func=_cmd_paper_table)

    d = ev.add_parser("dialogue", help="closed-loop dialogues with a simulated user, the whole tree in pybullet")
    d.add_argument("--episodes", type=int, default=20, help="number of dialogues (default 20)")
    d.add_argument("--seed", type=int, default=0, help="seed of the simulated users and scenes")
    d.add_argument("--first", type=int, default=0, metavar="K",
                   help="start at episode K of this seed (episode K is the same in any run: replays one)")
    d.add_argument("--real-time-factor", type=float, default=0.0, metavar="F",
                   help="simulation speed: 0 as fast as possible (default), 1 real time")
    d.add_argument("--model", metavar="DIR", help="model folder (default: the shipped model)")
    d.add_argument("--data", metavar="DIR", help="dataset folder whose manifest names the held-out scenarios")
    d.add_argument("--tree", default=None, metavar="YAML", help="tree file (default: the shipped manigpt.yaml)")
    d.add_argument("--turn-timeout", type=float, default=60.0, metavar="S",
                   help="most seconds the robot may take for one turn, grasp and hand-over included")
    d.add_argument("--scene", action="append", metavar="NAME",
                   help="simulator scene to use (repeatable; default: the manifest's held-out scenarios, else all)")
    d.add_argument("--oracle", action="store_true",
                   help="decide with the person's expected action: measures the robot's body and the harness alone")
    d.add_argument("--record", metavar="FILE", help="write every episode to this JSONL file")
    d.add_argument("--results-md", metavar="FILE",
                   help="write the summary into the closed-loop section of this page (e.g. docs/results.md)")
    d.add_argument("--json", action="store_true", help="print the summary as JSON")
    d.set_defaults(func=_cmd_dialogue)

    r = ev.add_parser("replay", help="print the transcript of one recorded episode")
    r.add_argument("file", help="episodes JSONL written by 'eval dialogue --record'")
    r.add_argument("--episode", type=int, default=0, metavar="K", help="episode index (0-based)")
    r.set_defaults(func=_cmd_replay)

    rp = ev.add_parser("replies", help="check the model's replies: token seams, repeats, unknown words, "
                                       "objects not in view, replies that contradict the action or its outcome")
    rp.add_argument("file", nargs="?", help="eval-format JSONL file (e.g. evals/replies/offscript.jsonl); "
                                            "with --rated, the cases the sheet's ids are looked up in "
                                            "(default: the sheet's 'source')")
    rp.add_argument("--model", metavar="DIR", help="model folder (default: the shipped model)")
    rp.add_argument("--outcome-failures", action="store_true",
                    help=f"also reply to each grasp as if it failed ({REPLY_FAILURE_OUTCOME!r}) and check that reply")
    rp.add_argument("--json", action="store_true", help="print the pass rate and every failing reply as JSON")
    rp.add_argument("--rated", metavar="SHEET",
                    help="print the share rated sensible in a hand-rated sheet (evals/replies/rated.jsonl) and "
                         "check that its replies are still what the model writes, saying how many differ")
    rp.set_defaults(func=_cmd_replies)
