# Design comparison under one short budget (20k training turns, 1 epoch), scored on the
# held-out test split. Variants are set with --set, e.g.:
#   manigpt-bt train --config docs/experiments/configs/embedded-compare.yaml --set out=runs/cmp-pooled --set use_tokens=false --set use_lexical=false --set bilinear=false
family: embedded
data: runs/data
out: runs/cmp
epochs: 1
batch_size: 128
max_train_examples: 20000
reply_weight: 0.0
