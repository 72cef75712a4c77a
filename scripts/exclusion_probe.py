"""Build the exclusion probe: requests by name from an eval file, each once as it is and once with a
clause that rules out another object in view ("…, not the fork", "leave the mug", "not the cup - …").

    python scripts/exclusion_probe.py runs/test_eval_v9.jsonl --out runs/exclusion-probe.jsonl
    manigpt-bt eval intents runs/exclusion-probe.jsonl [--model DIR] --out PRED.jsonl
    python scripts/exclusion_probe.py --score PRED.jsonl --out runs/exclusion-probe.jsonl

Ids are ``base<i>`` (the request unchanged) and ``neg<i>-<form>`` (with the clause), so the two
halves can be counted apart. The clause never changes the expected action. Seed 5 and the first 60
single-object first-turn requests by label after shuffling are what the selection rules' rounds
22-26 report.
"""

from __future__ import annotations

import argparse
import json
import random
from pathlib import Path

FORMS = ["{q}, not the {x}", "{q} - not the {x}.", "{q}. leave the {x}.", "{q}, rather than the {x}",
         "not the {x} - {q}", "{q}, but not the {x}"]


def score(probe: Path, pred: Path) -> None:
    """Right grasps (the expected object alone) among the requests as they are and with the clause."""
    gold = {r["id"]: r for r in map(json.loads, probe.read_text(encoding="utf-8").splitlines())}
    right = {"base": [0, 0], "neg": [0, 0]}
    for p in map(json.loads, pred.read_text(encoding="utf-8").splitlines()):
        half = "neg" if p["id"].startswith("neg") else "base"
        right[half][0] += p["action"] == "grasp" and p["objects"] == gold[p["id"]]["expect"][0]["objects"]
        right[half][1] += 1
    print(f"as they are {right['base'][0]}/{right['base'][1]}, with the clause {right['neg'][0]}/{right['neg'][1]}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("eval_file", type=Path, nargs="?", help="an eval-format file with direct_label turns (a test "
                                                             "split export)")
    ap.add_argument("--out", type=Path, required=True, help="the probe, in the eval format")
    ap.add_argument("--score", type=Path, default=None, metavar="PRED", help="count a prediction file of the probe")
    ap.add_argument("--n", type=int, default=60, help="requests to take (default 60)")
    ap.add_argument("--seed", type=int, default=5, help="shuffling and clause seed (default 5)")
    args = ap.parse_args()
    if args.score is not None:
        return score(args.out, args.score)
    if args.eval_file is None:
        ap.error("give the eval file to build the probe from, or --score PRED")
    rng = random.Random(args.seed)
    rows = [json.loads(line) for line in args.eval_file.read_text(encoding="utf-8").splitlines() if line.strip()]
    rows = [r for r in rows if r["id"].endswith("direct_label") and not r["history"]
            and len(r["expect"][0]["objects"]) == 1]
    rng.shuffle(rows)
    with args.out.open("w", encoding="utf-8") as out:
        for i, r in enumerate(rows[:args.n]):
            want = r["expect"][0]["objects"][0]
            other = rng.choice([o for o in r["objects"] if o != want])
            form = i % len(FORMS)
            query = FORMS[form].format(q=r["query"].rstrip(".?!"), x=other)
            out.write(json.dumps({**r, "id": f"neg{i}-{form}", "query": query}) + "\n")
            out.write(json.dumps({**r, "id": f"base{i}"}) + "\n")
    print(f"wrote {args.out}: {2 * min(args.n, len(rows))} turns")


if __name__ == "__main__":
    main()
