# The paper's setting: GPT-Neo 2.7B fine-tuned on 4×A100 with DeepSpeed, lr 2e-5, 3 epochs, Adam.
# Launch (docs/hf_causal.md):
#   accelerate launch --config_file configs/hf_causal/accelerate_deepspeed.yaml \
#     -m manigpt_bt.model.train_hf --config configs/hf_causal/paper.yaml
family: hf_causal
# A local copy of EleutherAI/gpt-neo-2.7B (config.json, weights, tokenizer files): nothing is downloaded.
model: /models/gpt-neo-2.7B
train_file: data/dialogues/train.jsonl
eval_file: data/dialogues/validation.jsonl
output_dir: runs/hf_causal/gpt-neo-2.7b
reply_weight: 1.0          # λ in L = L_a + λ·L_r
epochs: 3
learning_rate: 2.0e-5
weight_decay: 0.0          # AdamW with no decay is Adam
warmup: 0.03               # fraction of all steps
lr_scheduler: linear
batch_size: 4              # per GPU; 4 GPUs × 4 × grad_accum 2 = 32 sequences per update
grad_accum: 2
max_length: 1024           # tokens; GPT-Neo accepts 2048, dialogue prompts are far shorter
max_history_turns: 8
bf16: true
gradient_checkpointing: true
deepspeed: configs/hf_causal/deepspeed_zero2.json
save_steps: 500
save_total_limit: 2
logging_steps: 10
seed: 0
