# The shipped default model: frozen all-MiniLM-L6-v2 + a small trained head and reply decoder.
#   manigpt-bt data generate --n 20000 --seed 0 --out runs/data
#   manigpt-bt train --config configs/embedded.yaml
# then copy config.json, model.safetensors and knowledge_index.* from runs/manigpt-embedded to
# manigpt_bt/assets/models/manigpt-embedded (the model card says which data and settings the shipped one had).
# The shipped model is an ensemble of two heads trained side by side on data made with
# `--more-templates` (round 13; the model card gives both commands): this config with
#   --set seed=0 --set bf16=true                       (the main head, which writes the replies)
#   --set seed=1 --set bf16=true --set tune_top_layer=true --set reply_weight=0
# the second's config.json and model.safetensors go to manigpt_bt/assets/models/manigpt-embedded/members/<name>/.
# Round 21 then trained both one more epoch on data with more harmful requests and the third
# template set (data-v21: --more-templates --extra-templates --weight harmful=0.2), from their weights:
#   --set init_from=DIR --set epochs=1 --set lr=2e-4 --set warmup_steps=40 (the model card has the rest)
family: embedded
data: runs/data
extra_train: []            # the generator already mixes the seed dialogues (manigpt_bt/assets/seed/) into train.jsonl
out: runs/manigpt-embedded
epochs: 5                  # the cosine schedule runs over 5 epochs, and the shipped heads are those after all 5
stop_after_epoch: 0        # N > 0 stops after epoch N of that schedule (the previous round shipped epoch 3)
batch_size: 128
lr: 0.001
reply_weight: 0.5
bilinear: true
count_head: true           # a head says how many objects the action takes (before: a second one joined above p 0.7)
time_budget_min: 58        # the run stops (and saves) after this many minutes of training (two heads side by side: ~35)
use_knowledge: true        # the knowledge index (needs, names, attributes of each object type) is shipped with the model
hide_closest_needs: 2      # training: the two need phrases closest to each request are hidden from its features
tune_top_layer: false      # true: each head trains its own copy of MiniLM's top layer over the query (rounds 8 and 9, not shipped: model card)
bf16: false                # true: the training forward under bfloat16 autocast with the matrix-product attention kernel, faster on AVX512-BF16 cores (model card, rounds 13 and 14)
