# The shipped default model: frozen all-MiniLM-L6-v2 + a small trained head and reply decoder.
# Train with: manigpt-bt train --config configs/embedded.yaml
family: embedded
data: runs/data            # from: manigpt-bt data generate --n 20000 --seed 0 --out runs/data
extra_train: [data/seed/seed.jsonl]
out: runs/manigpt-embedded
epochs: 3
batch_size: 64
lr: 0.001
reply_weight: 0.5
time_budget_min: 55
