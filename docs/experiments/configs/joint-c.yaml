# Candidate C (docs/experiments/joint-model.md): the shipped config plus the first batch of
# hand-written cases, each seen six times an epoch, and the pointer trained on every turn. It was
# trained on one thread from step 800 (threads: 2 before); not shipped.
#   manigpt-bt train --config docs/experiments/configs/joint-c.yaml
family: joint
out: runs/manigpt-joint-c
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
