# A small GPT-Neo trained from scratch (no pretrained weights needed) on the CPU: for smoke runs
# and tests. The byte-level BPE tokenizer is trained on the dialogues themselves.
#   python -m manigpt_bt.model.train_hf --config configs/hf_causal/tiny.yaml
family: hf_causal
train_file: data/dialogues/train.jsonl
output_dir: runs/hf_causal/tiny
scratch:
  layers: 4
  hidden: 128
  heads: 4
  vocab_size: 2000
  max_positions: 512
reply_weight: 1.0
epochs: 3
learning_rate: 1.0e-3      # from scratch: far above the fine-tuning rate
warmup: 0.05
lr_scheduler: cosine
batch_size: 16
max_length: 512
save_steps: 200
logging_steps: 20
cpu: true
