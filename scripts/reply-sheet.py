#!/usr/bin/env python
"""A sheet of the model's replies to rate by hand (issue 34): the same code path as ``eval replies``.

    python scripts/reply-sheet.py evals/replies/offscript.jsonl --cap direct=19 --cap ambiguous=20 \
        --out runs/reply-sheet.jsonl

It takes the cases in file order, at most ``--cap CATEGORY=N`` of a category (the first N of it),
then the first ``--first`` (100) of those. For each it prints the id, the objects in view, the history,
the query, the action the guarded policy took and the reply it wrote, and writes one JSON line per
case to ``--out``: the fields of ``evals/replies/rated.jsonl`` (``rating`` and ``note`` left empty
for the rater) plus the model folder, the checkout's commit and the source file. The rows come
from ``manigpt_bt.evaluation.commands.reply_rows``, which ``eval replies`` runs.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from manigpt_bt.evaluation.commands import reply_rows
from manigpt_bt.evaluation.rated_replies import checkout_commit, model_folder
from manigpt_bt.evaluation.scoring import load_cases


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("file", nargs="?", default="evals/replies/offscript.jsonl", help="eval-format JSONL file")
    ap.add_argument("--first", type=int, default=100, metavar="N", help="the first N cases, in file order (100)")
    ap.add_argument("--cap", action="append", default=[], metavar="CATEGORY=N",
                    help="take only the first N cases of CATEGORY (repeatable)")
    ap.add_argument("--model", metavar="DIR", help="model folder (default: the shipped model)")
    ap.add_argument("--out", default="runs/reply-sheet.jsonl", metavar="FILE", help="the sheet to write")
    args = ap.parse_args(argv)

    caps = {}
    for item in args.cap:
        category, _, n = item.partition("=")
        if not n.isdigit():
            ap.error(f"--cap wants CATEGORY=N, got {item!r}")
        caps[category] = int(n)
    taken: dict[str, int] = {}
    cases = []
    for case in load_cases(args.file):
        taken[case.category] = taken.get(case.category, 0) + 1
        if taken[case.category] <= caps.get(case.category, taken[case.category]):
            cases.append(case)
    cases = cases[: args.first]
    rows = reply_rows(cases, args.model)
    stamp = {"model": model_folder(args.model), "commit": checkout_commit(), "source": args.file}
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with out.open("w", encoding="utf-8") as f:
        for r in rows:
            history = " | ".join(f"{t['human']!r} -> {t['action']} {t['ai']!r}" for t in r["history"]) or "-"
            print(f"{r['id']}  [{', '.join(r['objects'])}]\n  history: {history}\n  query:   {r['query']!r}\n"
                  f"  action:  {r['action']}\n  reply:   {r['reply']!r}"
                  + (f"\n  checker: {'; '.join(r['problems'])}" if r["problems"] else "") + "\n")
            line = {"id": r["id"], **stamp, "category": r["category"], "objects": r["objects"],
                    "history": r["history"], "query": r["query"], "action": r["action"], "outcome": r["outcome"],
                    "reply": r["reply"], "rating": "", "note": ""}
            f.write(json.dumps(line) + "\n")
    print(f"{len(rows)} replies of {stamp['model']} at {stamp['commit'][:10]} written to {out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
