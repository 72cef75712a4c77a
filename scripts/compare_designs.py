"""Score trained embedded-model variants on eval-format files, decisions only.

    python scripts/compare_designs.py runs/test_eval.jsonl runs/cmp-*  [--handwritten evals/handwritten/handwritten.jsonl]

Prints strict and intent accuracy per category for each model folder (the reply is not
generated: the comparison is about the decision). Used for the design table in the model card.
"""

from __future__ import annotations

import argparse
import json

from manigpt_bt.evaluation.scoring import Prediction, load_cases, score
from manigpt_bt.model import load_policy


def decisions(model_dir: str, path: str):
    policy = load_policy(model_dir)
    cases = load_cases(path)
    preds = []
    for case in cases:
        d = policy.decide(case.context())
        preds.append(Prediction(case.id, d.action.name, list(d.action.objects)))
    return score(cases, preds)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file", help="eval-format JSONL")
    ap.add_argument("models", nargs="+", help="model folders")
    ap.add_argument("--json", action="store_true", help="print JSON")
    args = ap.parse_args()
    rows = {}
    for m in args.models:
        report = decisions(m, args.file)
        rows[m] = {name: {"strict": s.strict_rate, "intent": s.intent_rate, "n": s.n, "hallucinated": s.hallucinated}
                   for name, s in [*report.categories.items(), ("overall", report.overall)]}
    if args.json:
        print(json.dumps(rows, indent=2))
        return
    cats = sorted({c for r in rows.values() for c in r if c != "overall"}) + ["overall"]
    print("model | " + " | ".join(cats))
    for m, r in rows.items():
        print(m + " | " + " | ".join(f"{100 * r[c]['strict']:.1f} / {100 * r[c]['intent']:.1f}" if c in r else "-"
                                     for c in cats))


if __name__ == "__main__":
    main()
