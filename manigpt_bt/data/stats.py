"""``manigpt-bt data stats``: what a data folder contains and how varied its language is.

- counts by situation (turns), action (turns), number of turns (dialogues) and scenario (dialogues);
- distinct-2 / distinct-3: distinct word n-grams over all n-grams of the human turns (higher is
  more varied; a template-stamped corpus scores low);
- how much of the test split's phrasing is new: the share of test human turns whose text, and
  whose *frame* (the turn with the dialogue's object labels replaced by a placeholder), never
  occurs in training, and the share of test word trigrams unseen in training.
"""

from __future__ import annotations

import json
import re
from collections import Counter
from pathlib import Path

from manigpt_bt.data.records import SITUATION_CATEGORY, Dialogue, read_dialogues
from manigpt_bt.errors import UsageError

_TOKEN = re.compile(r"[a-z0-9']+")


def tokens(text: str) -> list[str]:
    return _TOKEN.findall(text.lower())


def ngrams(toks: list[str], n: int) -> list[tuple[str, ...]]:
    return [tuple(toks[i:i + n]) for i in range(len(toks) - n + 1)]


def distinct_n(texts: list[str], n: int) -> float:
    """Distinct n-grams / all n-grams over ``texts`` (0 when there are none)."""
    grams = [g for t in texts for g in ngrams(tokens(t), n)]
    return len(set(grams)) / len(grams) if grams else 0.0


def frame(text: str, labels: list[str]) -> str:
    """The turn with the object labels in view replaced by ``<obj>``, longest label first."""
    out = " ".join(tokens(text))
    for lb in sorted(labels, key=len, reverse=True):
        out = re.sub(rf"\b{re.escape(' '.join(tokens(lb)))}\b", "<obj>", out)
    return out


def split_stats(dialogues: list[Dialogue]) -> dict:
    turns = [t for d in dialogues for t in d.dialogue]
    humans = [t.human for t in turns]
    n_turns = Counter(len(d.dialogue) for d in dialogues)
    return {
        "dialogues": len(dialogues),
        "turns": len(turns),
        "share_3plus_turns": round(sum(v for k, v in n_turns.items() if k >= 3) / max(1, len(dialogues)), 4),
        "situations": dict(Counter(t.situation for t in turns).most_common()),
        "categories": dict(Counter(SITUATION_CATEGORY[t.situation] for t in turns).most_common()),
        "actions": dict(Counter(t.action.split("(", 1)[0] for t in turns).most_common()),
        "turns_per_dialogue": {str(k): n_turns[k] for k in sorted(n_turns)},
        "scenarios": dict(Counter(d.scenario for d in dialogues).most_common()),
        "failed_grasps": sum(1 for t in turns if t.outcome != "done"),
        "distinct_2": round(distinct_n(humans, 2), 4),
        "distinct_3": round(distinct_n(humans, 3), 4),
        "distinct_human_turns": len({" ".join(tokens(h)) for h in humans}),
    }


def novelty(train: list[Dialogue], test: list[Dialogue]) -> dict:
    """How much of the test split's human language training never showed."""
    train_text = {" ".join(tokens(t.human)) for d in train for t in d.dialogue}
    train_frames = {frame(t.human, d.objects) for d in train for t in d.dialogue}
    train_tri = {g for d in train for t in d.dialogue for g in ngrams(tokens(t.human), 3)}
    test_turns = [(t, d) for d in test for t in d.dialogue]
    tri = [g for t, _ in test_turns for g in ngrams(tokens(t.human), 3)]
    n = max(1, len(test_turns))
    return {
        "turns_unseen_text": round(sum(" ".join(tokens(t.human)) not in train_text for t, _ in test_turns) / n, 4),
        "turns_unseen_frame": round(sum(frame(t.human, d.objects) not in train_frames for t, d in test_turns) / n, 4),
        "trigrams_unseen": round(sum(g not in train_tri for g in tri) / max(1, len(tri)), 4),
    }


def dataset_stats(data_dir: str | Path) -> dict:
    """Stats of every split present in ``data_dir`` plus the test split's novelty against train."""
    data_dir = Path(data_dir)
    splits = {}
    loaded: dict[str, list[Dialogue]] = {}
    for name in ("train", "validation", "test", "self_instruct"):
        path = data_dir / f"{name}.jsonl"
        if path.exists():
            loaded[name] = list(read_dialogues(path))
            splits[name] = split_stats(loaded[name])
    if not splits:
        raise UsageError(f"no train/validation/test .jsonl files in {data_dir}")
    out: dict = {"splits": splits}
    if "train" in loaded and "test" in loaded:
        out["novelty"] = novelty(loaded["train"], loaded["test"])
    if "train" in loaded and "validation" in loaded:
        out["validation_novelty"] = novelty(loaded["train"], loaded["validation"])
    manifest = data_dir / "manifest.json"
    if manifest.exists():
        m = json.loads(manifest.read_text(encoding="utf-8"))
        out["held_out"] = {k: len(m.get(f"held_out_{k}", [])) for k in ("scenarios", "objects", "templates")}
    return out


def _table(title: str, rows: dict[str, dict], keys: list[str]) -> str:
    splits = list(rows)
    lines = [f"| {title} | " + " | ".join(splits) + " |", "|---|" + "---:|" * len(splits)]
    for k in keys:
        lines.append(f"| {k} | " + " | ".join(str(rows[s].get(k, 0)) for s in splits) + " |")
    return "\n".join(lines)


def format_stats(stats: dict) -> str:
    """Markdown tables (the form docs/data.md shows)."""
    sp = stats["splits"]
    parts = [_table("", sp, ["dialogues", "turns", "share_3plus_turns", "failed_grasps", "distinct_human_turns",
                             "distinct_2", "distinct_3"])]
    for field, title in (("categories", "category"), ("situations", "situation"), ("actions", "action"),
                         ("turns_per_dialogue", "turns"), ("scenarios", "scenario")):
        keys: list[str] = []
        for s in sp.values():
            keys += [k for k in s[field] if k not in keys]
        if field == "turns_per_dialogue":
            keys.sort(key=int)
        parts.append(_table(title, {n: s[field] for n, s in sp.items()}, keys))
    for key, title in (("novelty", "test vs train"), ("validation_novelty", "validation vs train")):
        if key in stats:
            parts.append(f"| {title} | share |\n|---|---:|\n"
                         + "\n".join(f"| {k} | {v} |" for k, v in stats[key].items()))
    if "held_out" in stats:
        parts.append("held out for test: " + ", ".join(f"{v} {k}" for k, v in stats["held_out"].items()))
    return "\n\n".join(parts)
