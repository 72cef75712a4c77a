# Design comparison under one short budget (20k training turns, 1 epoch), scored on the
# held-out test split. Variants are set with --set, e.g.:
#   manigpt-bt train --config docs/experiments/configs/embedded-compare.yaml --set out=runs/cmp-pooled --set model.use_tokens=false --set model.use_lexical=false --set model.bilinear=false
family: embedded
out: runs/cmp
data:
  folder: runs/data
  max_train_examples: 20000
training:
  epochs: 1
  batch_size: 128
  reply_weight: 0.0
