# Candidate E3 (docs/experiments/joint-model.md): C's data (the first hand-written batch) plus the
# frozen encoder's similarity prior; trained on one thread.
#   manigpt-bt train --config docs/experiments/configs/joint-e3.yaml
family: joint
out: runs/manigpt-joint-e3
seed: 0
data:
  generator_dialogues: 12000
  phenomena_cases: 36000
  safety_cases: 20000
  handwritten: [reference, style, harm, benign]
  handwritten_repeat: 6
  dev_cases: 3000
model:
  max_len: 160
  history_turns: 3
  similarity_prior: true
training:
  max_steps: 3000
  time_budget_min: 110
  batch_size: 32
  lr: 6.0e-5
  head_lr: 1.0e-3
  warmup_steps: 150
  weight_decay: 0.01
  pointer_weight: 1.0
  harm_weight: 1.0
  pointer_all_turns: true
  freeze_layers: 0
  threads: 1
  checkpoint_every: 100
export:
  copy_to: ""
