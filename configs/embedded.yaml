# The shipped default model: frozen all-MiniLM-L6-v2 + a small trained head and reply decoder.
#   manigpt-bt data generate --n 20000 --seed 0 --out runs/data
#   manigpt-bt train --config configs/embedded.yaml
# then copy config.json, model.safetensors and knowledge_index.* from runs/manigpt-embedded to
# manigpt_bt/assets/models/manigpt-embedded (the model card says which data and settings the shipped one had;
# the shipped folder's train_config.yaml is the config it was trained with, and rebuilds it).
# Every option and its meaning: manigpt-bt train --help-config embedded.
# The shipped model is an ensemble of two heads trained side by side on data made with
# `--more-templates` (round 13; the model card gives both commands): this config with
#   --set seed=0 --set training.bf16=true                  (the main head, which writes the replies)
#   --set seed=1 --set training.bf16=true --set model.tune_top_layer=true --set training.reply_weight=0
# the second's config.json and model.safetensors go to manigpt_bt/assets/models/manigpt-embedded/members/<name>/.
# Round 21 then trained both one more epoch on data with more harmful requests and the third
# template set (data-v21: --more-templates --extra-templates --weight harmful=0.2), from their weights:
#   --set model.init_from=DIR --set training.epochs=1 --set training.lr=2e-4 --set training.warmup_steps=40
#   (the model card has the rest)
family: embedded
out: runs/manigpt-embedded
data:
  folder: runs/data
  extra_train: []          # the generator already mixes the seed dialogues (manigpt_bt/assets/seed/) into train.jsonl
model:
  bilinear: true
  count_head: true         # a head says how many objects the action takes (before: a second one joined above p 0.7)
  use_knowledge: true      # the knowledge index (needs, names, attributes of each object type) is shipped with the model
  tune_top_layer: false    # true: each head trains its own copy of MiniLM's top layer over the query (rounds 8 and 9, not shipped: model card)
training:
  epochs: 5                # the cosine schedule runs over 5 epochs, and the shipped heads are those after all 5
  stop_after_epoch: 0      # N > 0 stops after epoch N of that schedule (the previous round shipped epoch 3)
  batch_size: 128
  lr: 0.001
  reply_weight: 0.5
  time_budget_min: 58      # the run stops (and saves) after this many minutes of training (two heads side by side: ~35)
  hide_closest_needs: 2    # the two need phrases closest to each request are hidden from its features
  bf16: false              # true: the training forward under bfloat16 autocast with the matrix-product attention kernel, faster on AVX512-BF16 cores (model card, rounds 13 and 14)
