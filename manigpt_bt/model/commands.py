"""``manigpt-bt train`` and ``manigpt-bt bench decide``."""

from __future__ import annotations

import argparse
import json
import logging
import time
from pathlib import Path

from manigpt_bt import resources
from manigpt_bt.errors import ConfigError, UsageError


def add_commands(sub, bench) -> None:
    p = sub.add_parser("train", help="train a Mani-GPT model from a YAML config")
    p.add_argument("--config", help="YAML training config (family: joint, embedded or hf_causal); a trained "
                                    "joint or embedded model's own <model>/train_config.yaml rebuilds it")
    p.add_argument("--resume", action="store_true", help="continue from the checkpoint in the output folder")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a config field (YAML value syntax); a joint or embedded config's fields "
                        "are SECTION.KEY, e.g. --set training.max_steps=10")
    p.add_argument("--help-config", nargs="?", const="joint", choices=("joint", "embedded"), metavar="FAMILY",
                   help="print every option of a family's config, joint (the default) or embedded "
                        "(sections, types, defaults, meanings)")
    p.set_defaults(func=cmd_train)

    b = bench.add_parser("decide", help="latency of the decision and of the whole turn (decision + reply)")
    b.add_argument("--model", default=None, help="model folder (default: the shipped model)")
    b.add_argument("--data", default=None,
                   help="dialogue JSONL whose turns are the benchmark contexts (default: the shipped seed dialogues)")
    b.add_argument("--n", type=int, default=200, help="number of turns to time")
    b.add_argument("--json", action="store_true", help="print JSON")
    b.add_argument("--float32-encoder", action="store_true",
                   help="keep the frozen encoder in float32 (by default it runs in bfloat16 where the CPU "
                        "does that natively)")
    b.set_defaults(func=cmd_bench_decide)


def load_train_config(path: str, overrides: list[str]):
    """The typed config of the family named in the file, with ``--set`` overrides applied."""
    from manigpt_bt.config import from_mapping, load_yaml, load_yaml_text

    data = load_yaml(path)
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: a training config is a mapping of options")
    for item in overrides:
        if "=" not in item:
            raise UsageError(f"--set expects KEY=VALUE, got {item!r}")
        key, value = item.split("=", 1)
        *parents, leaf = key.strip().split(".")
        node = data
        for part in parents:  # SECTION.KEY of a nested config
            if not isinstance(node.get(part), dict):
                node[part] = {}
            node = node[part]
        node[leaf] = load_yaml_text(value, "--set")
    family = data.get("family", "embedded")
    if family == "embedded":
        from manigpt_bt.model.train import recipe_from_mapping as embedded_recipe

        return embedded_recipe(data, name=Path(path).name)
    if family == "joint":
        from manigpt_bt.model.train_joint import recipe_from_mapping

        return recipe_from_mapping(data, name=Path(path).name)
    if family == "hf_causal":
        from manigpt_bt.model.train_hf import HFTrainConfig

        return from_mapping(HFTrainConfig, data, name=Path(path).name)
    raise ConfigError(f"unknown model family {family!r}; expected joint, embedded or hf_causal",
                      where=data.where("family") if hasattr(data, "where") else None)


def cmd_train(args: argparse.Namespace) -> int:
    import dataclasses

    if args.help_config:
        from manigpt_bt.config import config_help

        if args.help_config == "embedded":
            from manigpt_bt.model.train import EmbeddedRecipe as recipe
        else:
            from manigpt_bt.model.train_joint import JointRecipe as recipe
        print(config_help(recipe))
        return 0
    if not args.config:
        raise UsageError("train needs --config FILE (or --help-config)")
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s: %(message)s")
    cfg = load_train_config(args.config, args.set)
    logging.getLogger("manigpt_bt.train").info("resolved config: %s", json.dumps(dataclasses.asdict(cfg)))
    if cfg.family == "joint":
        from manigpt_bt.model.train_joint import train_joint

        out = train_joint(cfg, resume=args.resume)
    elif cfg.family == "embedded":
        from manigpt_bt.model.train import train_embedded

        out = train_embedded(cfg, resume=args.resume)
    else:
        from manigpt_bt.model.train_hf import train_hf

        out = train_hf(cfg, resume=args.resume)
    print(f"model saved to {out}")
    return 0


def _percentile(values: list[float], q: float) -> float:
    import numpy as np

    return float(np.percentile(np.asarray(values), q)) if values else float("nan")


def _cpu_model() -> str:
    """The CPU's model name from /proc/cpuinfo (Linux), or ""."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return ""


def cmd_bench_decide(args: argparse.Namespace) -> int:
    from manigpt_bt.model import load_policy
    from manigpt_bt.model.examples import read_examples

    policy = load_policy(args.model, bf16_encoder=not args.float32_encoder)
    data = args.data or resources.seed_file()
    examples = read_examples(data)
    if not examples:
        raise UsageError(f"no turns in {data}")
    policy.decide(examples[0].ctx)  # warm-up: first call builds caches
    decide_ms, turn_ms = [], []
    for i in range(args.n):
        ctx = examples[i % len(examples)].ctx
        t0 = time.perf_counter()
        decision = policy.decide(ctx)
        t1 = time.perf_counter()
        policy.reply(ctx, decision.action, "done")
        t2 = time.perf_counter()
        decide_ms.append((t1 - t0) * 1000)
        turn_ms.append((t2 - t0) * 1000)
    import platform

    import torch

    result = {"n": args.n, "decide_p50_ms": _percentile(decide_ms, 50), "decide_p95_ms": _percentile(decide_ms, 95),
              "turn_p50_ms": _percentile(turn_ms, 50), "turn_p95_ms": _percentile(turn_ms, 95),
              "cpu": _cpu_model() or platform.processor(), "threads": torch.get_num_threads(),
              "dtype": "float32" if getattr(policy, "model", None) is not None else "see the model card"}
    if args.json:
        print(json.dumps(result))
    else:
        print(f"decision   p50 {result['decide_p50_ms']:.1f} ms   p95 {result['decide_p95_ms']:.1f} ms")
        print(f"whole turn p50 {result['turn_p50_ms']:.1f} ms   p95 {result['turn_p95_ms']:.1f} ms   (n={args.n})")
        print(f"on {result['cpu']}, {result['threads']} threads, {result['dtype']}")
    return 0
