# The shipped default model: frozen all-MiniLM-L6-v2 + a small trained head and reply decoder.
#   manigpt-bt data generate --n 20000 --seed 0 --out runs/data
#   manigpt-bt train --config configs/embedded.yaml
# then copy config.json and model.safetensors from runs/manigpt-embedded to models/manigpt-embedded.
family: embedded
data: runs/data
extra_train: []            # the generator already mixes the seed dialogues (data/seed/) into train.jsonl
out: runs/manigpt-embedded
epochs: 5
batch_size: 128
lr: 0.001
reply_weight: 0.5
bilinear: true
time_budget_min: 32        # the run stops (and saves) after this many minutes of training
