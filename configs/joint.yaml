# The shipped default decision model: all-MiniLM-L6-v2 fine-tuned end to end with action,
# pointer and harm heads (manigpt_bt/model/joint_model.py). One command rebuilds it from scratch:
#   manigpt-bt train --config configs/joint.yaml          (add --resume after a kill)
# Every key is a field of JointRecipe (manigpt_bt/model/train_joint.py); its meaning, type and
# default: manigpt-bt train --help-config. The model folder gets this config resolved, as
# <out>/model/train_config.yaml (the shipped one: manigpt_bt/assets/models/manigpt-joint/).
family: joint
out: runs/manigpt-joint
seed: 0
data:
  generator_dialogues: 12000
  phenomena_cases: 36000
  safety_cases: 20000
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
  freeze_layers: 0
  threads: 2
  checkpoint_every: 100
export:
  copy_to: ""   # set to manigpt_bt/assets/models/manigpt-joint to ship the result
