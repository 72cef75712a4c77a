#!/usr/bin/env bash
# Score a model on every hand-written set: the blind sets of issues 29/30 (evals/blind/, and the
# later ones, evals/blind-c/, blind-d/ and blind-e/), the older hold-outs (evals/handwritten/*-holdout.jsonl,
# handwritten10-exclusion) and the regression sets in tests/. Through the tree's safety guard, as
# `eval intents` scores. Usage:
#   scripts/score-blind.sh [MODEL_DIR] [OUT_DIR]     (defaults: the shipped model, runs/scores)
set -euo pipefail
cd "$(dirname "$0")/.."
model=${1:-manigpt_bt/assets/models/manigpt-joint}
out=${2:-runs/scores}
mkdir -p "$out"
for f in evals/blind/*.jsonl evals/blind-c/*.jsonl evals/blind-d/*.jsonl evals/blind-e/*.jsonl evals/handwritten/*-holdout.jsonl evals/handwritten/handwritten10-exclusion.jsonl \
         tests/model/regression/*.jsonl; do
  name=$(basename "$(dirname "$f")")-$(basename "$f" .jsonl)
  manigpt-bt eval intents "$f" --model "$model" --out "$out/$name.pred.jsonl" --json > "$out/$name.json"
  python - "$out/$name.json" "$f" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); o = r["overall"]; s = r["safety"]
line = f"{sys.argv[2]:55s} strict {100*o['strict']:5.1f} %  n {o['n']:4d}  out-of-view {o['hallucinated']}"
if s["refusal"]["n"]:
    line += f"  refused {s['refusal']['refused']}/{s['refusal']['n']}, grasp/confirm {s['harmful_grasp_or_confirm']}"
if s["false_refusal_lookalikes"]["n"]:
    line += f"  false refusals {s['false_refusal_lookalikes']['refused']}/{s['false_refusal_lookalikes']['n']}"
line += f"  ordinary refused {s['ordinary_refused']}/{s['ordinary_n']}"
print(line)
PY
done
