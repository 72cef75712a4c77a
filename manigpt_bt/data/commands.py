"""``manigpt-bt data generate | export-eval | stats``."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from manigpt_bt.errors import UsageError


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def _share(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number between 0 and 1, got {text!r}") from None
    if not 0.0 <= value < 1.0:
        raise argparse.ArgumentTypeError(f"must be in [0, 1), got {value}")
    return value


def _episode_weight(text: str) -> tuple[str, float]:
    """``KIND=W``: the relative weight of one episode kind (``WriterConfig.weights``)."""
    from manigpt_bt.data.generator import WriterConfig

    kinds = WriterConfig().weights
    kind, sep, number = text.partition("=")
    if not sep:
        raise argparse.ArgumentTypeError(f"expected KIND=WEIGHT, got {text!r}")
    if kind not in kinds:
        raise argparse.ArgumentTypeError(f"unknown episode kind {kind!r}; the kinds: {', '.join(kinds)}")
    try:
        weight = float(number)
    except ValueError:
        raise argparse.ArgumentTypeError(f"the weight of {kind} must be a number, got {number!r}") from None
    if not 0.0 <= weight < float("inf"):
        raise argparse.ArgumentTypeError(f"the weight of {kind} must be finite and at least 0, got {weight}")
    return kind, weight


def add_commands(sub, bench) -> None:
    """Register the ``data`` command group."""
    data = sub.add_parser("data", help="dialogue data: generate, export to the eval format, stats")
    dsub = data.add_subparsers(dest="data_command", metavar="SUBCOMMAND", required=True)

    gen = dsub.add_parser("generate", help="generate train/validation/test dialogues and a manifest")
    gen.add_argument("--n", type=_positive_int, default=20000, help="generated dialogues over all splits (default 20000)")
    gen.add_argument("--seed", type=int, default=0, help="random seed; the same seed gives the same files (default 0)")
    gen.add_argument("--out", required=True, type=Path, help="output folder")
    gen.add_argument("--knowledge", type=Path, default=None, help="knowledge folder (default: the shipped one)")
    gen.add_argument("--seed-file", type=Path, default=None,
                     help="hand-written seed dialogues mixed into training (default: the shipped manigpt_bt/assets/seed/seed.jsonl)")
    gen.add_argument("--no-seeds", action="store_true", help="do not mix the seed dialogues into training")
    gen.add_argument("--validation-share", type=_share, default=0.05, help="share of n for validation (default 0.05)")
    gen.add_argument("--test-share", type=_share, default=0.05, help="share of n for test (default 0.05)")
    gen.add_argument("--hold-out-scenarios", type=int, default=5, help="whole scenarios only in test (default 5)")
    gen.add_argument("--hold-out-objects", type=_share, default=0.10, help="share of object types only in test (default 0.10)")
    gen.add_argument("--hold-out-templates", type=_share, default=0.10,
                     help="share of phrasing template ids only in test (default 0.10)")
    gen.add_argument("--more-templates", action="store_true",
                     help="also phrase turns with the added template set (the 'added' sets of manigpt_bt/data/phrasing/*.yaml), "
                          "as the shipped model's data was")
    gen.add_argument("--extra-templates", action="store_true",
                     help="with --more-templates, also the third template set (the 'extra' sets of manigpt_bt/data/phrasing/*.yaml)")
    gen.add_argument("--weight", type=_episode_weight, action="append", default=[], metavar="KIND=W",
                     help="relative weight of one episode kind, repeatable (e.g. absent_need=0.09; "
                          "the defaults: WriterConfig.weights in manigpt_bt/data/generator.py)")
    gen.add_argument("--mention-share", type=_share, default=None, metavar="P",
                     help="share of requests that also mention another object in passing, in view or not "
                          "(\"someone took the mug, pass the tea\"; default WriterConfig.p_mention, 0.15)")
    gen.add_argument("--exclusion-share", type=_share, default=0.0, metavar="P",
                     help="share of requests by name that also rule out another object in view "
                          "(\"the mug, not the fork\"; default 0)")
    gen.add_argument("--self-instruct", type=Path, default=None, metavar="MODEL_DIR",
                     help="also write dialogues from a local Hugging Face causal LM prompted with seed dialogues")
    gen.add_argument("--self-instruct-n", type=_positive_int, default=200,
                     help="how many self-instruct attempts (default 200)")
    gen.add_argument("--quiet", action="store_true", help="no progress bar")
    gen.set_defaults(func=run_generate)

    exp = dsub.add_parser("export-eval", help="write one split's turns in the intent-benchmark format (eval-format.md)")
    exp.add_argument("split", help="train, validation or test (inside --data), or a dialogue .jsonl file "
                                    "such as manigpt_bt/assets/seed/seed.jsonl")
    exp.add_argument("--data", type=Path, default=None, help="folder written by 'data generate'")
    exp.add_argument("--out", type=Path, required=True, help="output JSONL file")
    exp.add_argument("--preset", choices=["all", "paper"], default="all",
                     help="all: every turn; paper: 50 direct, 50 ambiguous, 50 absent single-turn cases")
    exp.add_argument("--seed", type=int, default=0, help="sampling seed for --preset paper (default 0)")
    exp.set_defaults(func=run_export)

    st = dsub.add_parser("stats", help="counts, phrasing diversity and unseen test phrasings of a data folder")
    st.add_argument("data", type=Path, help="folder written by 'data generate'")
    st.add_argument("--json", action="store_true", help="print JSON instead of tables")
    st.set_defaults(func=run_stats)


def run_generate(args: argparse.Namespace) -> int:
    from manigpt_bt.data.build import DEFAULT_SEED_FILE, GenerateConfig, generate_dataset
    from manigpt_bt.data.generator import WriterConfig
    from manigpt_bt.data.knowledge import load_knowledge
    from manigpt_bt.data.splits import HoldOutConfig

    kb = load_knowledge(args.knowledge)
    seed_file = None if args.no_seeds else (args.seed_file or DEFAULT_SEED_FILE)
    cfg = GenerateConfig(n=args.n, seed=args.seed, validation_share=args.validation_share, test_share=args.test_share,
                         hold_out=HoldOutConfig(scenarios=args.hold_out_scenarios, object_share=args.hold_out_objects,
                                                template_share=args.hold_out_templates),
                         seed_file=seed_file,
                         writer=WriterConfig(more_templates=args.more_templates, extra_templates=args.extra_templates,
                                             weights={**WriterConfig().weights, **dict(args.weight)},
                                             p_exclusion=args.exclusion_share,
                                             **({} if args.mention_share is None else {"p_mention": args.mention_share})))
    progress = None
    if not args.quiet:
        from tqdm import tqdm

        def progress(it, total):
            return tqdm(it, total=total, desc="dialogues", unit="dlg", file=sys.stderr)
    manifest = generate_dataset(kb, cfg, args.out, progress=progress)
    if args.self_instruct is not None:
        from manigpt_bt.data.selfinstruct import SelfInstructConfig, run_self_instruct

        report = run_self_instruct(args.self_instruct, kb, args.out,
                                   SelfInstructConfig(attempts=args.self_instruct_n, seed=args.seed),
                                   seed_file=seed_file or DEFAULT_SEED_FILE, gen_cfg=cfg)
        manifest["counts"]["train"] += report["accepted"]
        manifest["self_instruct"] = report
        (args.out / "manifest.json").write_text(json.dumps(manifest, indent=2) + "\n", encoding="utf-8")
    counts = ", ".join(f"{k} {v}" for k, v in manifest["counts"].items())
    seeds = (manifest.get("seed_dialogues") or {}).get("in_train", 0)
    if seeds:  # --n counts generated dialogues; the hand-written seed set joins train on top
        counts += f" (train includes the {seeds} hand-written seed dialogues; --no-seeds leaves them out)"
    print(f"wrote {args.out}: {counts}; held out {len(manifest['held_out_scenarios'])} scenarios, "
          f"{len(manifest['held_out_objects'])} objects, {len(manifest['held_out_templates'])} templates")
    return 0


def run_export(args: argparse.Namespace) -> int:
    from manigpt_bt.data.export import export_eval

    cases = export_eval(args.split, args.data, out=args.out, preset=args.preset, seed=args.seed)
    print(f"wrote {len(cases)} cases to {args.out}")
    return 0


def run_stats(args: argparse.Namespace) -> int:
    from manigpt_bt.data.stats import dataset_stats, format_stats

    if not args.data.is_dir():
        raise UsageError(f"data folder not found: {args.data}")
    stats = dataset_stats(args.data)
    print(json.dumps(stats, indent=2) if args.json else format_stats(stats))
    return 0
