# The shipped default decision model: all-MiniLM-L6-v2 fine-tuned end to end with action,
# pointer and harm heads (manigpt_bt/model/joint_model.py). One command rebuilds it from scratch:
#   manigpt-bt train --config configs/joint.yaml          (add --resume after a kill)
# It generates its own data into <out>/data (dialogue generator + language phenomena + harm
# taxonomy, each split by template, scene and object), trains, fits the temperatures on the
# development split and saves <out>/model; copy that folder to manigpt_bt/assets/models/manigpt-joint to ship it.
family: joint
out: runs/manigpt-joint
seed: 0
generator_dialogues: 12000
phenomena_cases: 36000
safety_cases: 20000
dev_cases: 3000
max_steps: 3000
time_budget_min: 110
batch_size: 32
lr: 6.0e-5
head_lr: 1.0e-3
warmup_steps: 150
freeze_layers: 0
threads: 2
checkpoint_every: 100
