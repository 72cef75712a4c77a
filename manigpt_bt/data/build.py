"""``manigpt-bt data generate``: the whole data set, its splits and its manifest.

Writes ``train.jsonl``, ``validation.jsonl``, ``test.jsonl`` and ``manifest.json`` into one folder.
The seed dialogues (``manigpt_bt/assets/seed/seed.jsonl``) are mixed into training, except those that touch a
held-out scenario or object.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path

from manigpt_bt import resources
from manigpt_bt.data.generator import World, Writer, WriterConfig
from manigpt_bt.data.knowledge import KnowledgeBase
from manigpt_bt.data.records import Dialogue, read_dialogues, write_dialogues
from manigpt_bt.data.splits import HoldOut, HoldOutConfig, choose_hold_out, test_world, train_world
from manigpt_bt.data.wording import held_out_candidates
from manigpt_bt.errors import DataError, UsageError

#: The hand-written seed set shipped in the repository.
DEFAULT_SEED_FILE = resources.seed_file()
SPLITS = ("train", "validation", "test")


@dataclass(frozen=True)
class GenerateConfig:
    """One generation run. ``n`` counts generated dialogues over all splits (seeds come on top)."""

    n: int = 20000
    seed: int = 0
    validation_share: float = 0.05
    test_share: float = 0.05
    hold_out: HoldOutConfig = HoldOutConfig()
    writer: WriterConfig = field(default_factory=WriterConfig)
    seed_file: Path | None = DEFAULT_SEED_FILE

    def counts(self) -> dict[str, int]:
        if self.n < 3:
            raise UsageError(f"--n must be at least 3 (one dialogue per split), got {self.n}")
        for name in ("validation_share", "test_share"):
            v = getattr(self, name)
            if not 0.0 < v < 0.5:
                raise UsageError(f"--{name.replace('_', '-')} must be between 0 and 0.5, got {v}")
        val = max(1, round(self.n * self.validation_share))
        test = max(1, round(self.n * self.test_share))
        return {"train": self.n - val - test, "validation": val, "test": test}


def touches(d: Dialogue, hold: HoldOut) -> bool:
    """Whether a dialogue uses a held-out scenario or object (by label, in view or in the words)."""
    if d.scenario in hold.scenarios or set(d.objects) & hold.objects:
        return True
    text = " ".join(t.human.lower() for t in d.dialogue)
    return any(f" {lb} " in f" {text} " for lb in hold.objects)


def seed_usage(seeds: list[Dialogue], kb: KnowledgeBase) -> dict[str, frozenset[str]]:
    """Scenarios and object labels the seed dialogues use, in view or in their words."""
    text = " ".join(f" {t.human.lower()} " for d in seeds for t in d.dialogue)
    named = {lb for lb in kb.objects if f" {lb} " in text}
    return {"keep_scenarios": frozenset(d.scenario for d in seeds),
            "keep_objects": frozenset(o for d in seeds for o in d.objects) | named}


def load_seeds(path: Path | None) -> list[Dialogue]:
    if path is None:
        return []
    if not Path(path).exists():
        raise DataError(f"seed dialogue file not found: {path}")
    return list(read_dialogues(path))


class DatasetBuilder:
    """Generates the three splits; :meth:`dialogues` yields ``(split, dialogue)`` for a progress bar."""

    def __init__(self, kb: KnowledgeBase, cfg: GenerateConfig):
        self.kb, self.cfg = kb, cfg
        self.counts = cfg.counts()
        self.seeds = load_seeds(cfg.seed_file)
        self.hold = choose_hold_out(kb, held_out_candidates(cfg.writer.template_sets), cfg.hold_out, cfg.seed,
                                    **seed_usage(self.seeds, kb))
        self.train_seeds = [s for s in self.seeds if not touches(s, self.hold)]
        train = Writer(train_world(kb, self.hold), cfg.writer)
        in_held, in_train_places = test_world(kb, self.hold, cfg.hold_out)
        test_writers: list[tuple[Writer, float]] = []
        for world, share in ((in_held, cfg.hold_out.test_in_held_out_scenarios),
                             (in_train_places, 1 - cfg.hold_out.test_in_held_out_scenarios)):
            if world.scenarios and share > 0:
                test_writers.append((self._writer(world), share))
        if not test_writers:
            raise UsageError("the test split has no scenario: hold out at least one scenario or some objects")
        self.writers = {"train": [(train, 1.0)], "validation": [(train, 1.0)], "test": test_writers}

    def _writer(self, world: World) -> Writer:
        return Writer(world, self.cfg.writer)

    def total(self) -> int:
        return sum(self.counts.values()) + len(self.train_seeds)

    def dialogues(self) -> Iterator[tuple[str, Dialogue]]:
        for split in SPLITS:
            writers = self.writers[split]
            bounds = []
            acc = 0.0
            for w, share in writers:
                acc += share / sum(s for _, s in writers)
                bounds.append((acc, w))
            for i in range(self.counts[split]):
                # Writer choice by index position keeps shares exact and every dialogue reproducible alone.
                pos = (i + 0.5) / self.counts[split]
                writer = next(w for b, w in bounds if pos <= b + 1e-12)
                yield split, writer.dialogue(f"{split}-{i:06d}", f"{self.cfg.seed}:{split}:{i}")
            if split == "train":
                yield from (("train", s) for s in self.train_seeds)

    def manifest(self, written: dict[str, int]) -> dict:
        return {
            "seed": self.cfg.seed, "n": self.cfg.n, "counts": written,
            "seed_dialogues": {"file": str(self.cfg.seed_file) if self.cfg.seed_file else None,
                               "total": len(self.seeds), "in_train": len(self.train_seeds)},
            "held_out_scenarios": sorted(self.hold.scenarios),
            "held_out_objects": sorted(self.hold.objects),
            "held_out_templates": sorted(self.hold.templates),
            "knowledge": {"objects": len(self.kb.objects), "scenarios": len(self.kb.scenarios)},
            "config": json.loads(json.dumps(asdict(self.cfg), default=str)),
        }


def generate_dataset(kb: KnowledgeBase, cfg: GenerateConfig, out_dir: str | Path, progress=None) -> dict:
    """Generate and write the splits and ``manifest.json``; returns the manifest.

    ``progress`` is an optional callable wrapping an iterable (``tqdm`` with ``total=``).
    """
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError(f"cannot create output folder {out}: {exc.strerror}") from None
    builder = DatasetBuilder(kb, cfg)
    stream = builder.dialogues()
    if progress is not None:
        stream = progress(stream, total=builder.total())
    by_split: dict[str, list[Dialogue]] = {s: [] for s in SPLITS}
    for split, d in stream:
        by_split[split].append(d)
    manifest = builder.manifest({s: len(ds) for s, ds in by_split.items()})
    try:
        for split, ds in by_split.items():
            write_dialogues(out / f"{split}.jsonl", ds)
        (out / "manifest.json").write_text(json.dumps(manifest, indent=2) + "\n", encoding="utf-8")
    except OSError as exc:
        raise UsageError(f"cannot write into {out}: {exc.strerror or exc}") from None
    return manifest
