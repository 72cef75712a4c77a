# The joint decision model's training config, resolved (every option written out).
#   manigpt-bt train --config <this file>     (meanings: manigpt-bt train --help-config)
family: joint  # which model family this config trains
out: runs/manigpt-joint  # run folder: checkpoints, the data made for this run, and the final model in <out>/model
seed: 0  # seed of the data, the label shuffling, the batch order and the initialisation
data:  # What the run trains and calibrates on; made into ``<out>/data`` on the first run.
  generator_dialogues: 12000  # dialogues from the dialogue generator (`data generate`), split by template, scene and object
  phenomena_cases: 36000  # cases from the language phenomena (manigpt_bt/data/phenomena/)
  safety_cases: 20000  # cases from the harm taxonomy, both sides (manigpt_bt/data/safety/)
  handwritten: []  # hand-written case files (stems, in manigpt_bt/data/handwritten/)
  handwritten_repeat: 1  # times each hand-written case is seen per epoch
  dev_cases: 3000  # development cases (held-out templates, scenes, objects), for calibration
model:  # The model's shape (saved in its config.json).
  max_len: 160  # tokens in an input sequence at most (the history is cut to fit)
  history_turns: 3  # the newest dialogue turns read as history (plus a pinned harmful turn, see sequence.py)
training:  # The optimiser, the loss and the run's schedule.
  max_steps: 3000  # optimiser steps (the schedule's length)
  time_budget_min: 110.0  # stop (and save) after this many minutes of training
  stop_at_step: 0  # 0: run the schedule; N: stop (and save) at step N, for a later --resume
  batch_size: 32  # sequences per optimiser step (of like length: sorted within windows of 50 batches)
  lr: 6.0e-05  # peak learning rate of the encoder (linear warm-up, then linear decay to 0)
  head_lr: 0.001  # peak learning rate of the heads and the part embedding
  warmup_steps: 150  # steps of linear learning-rate warm-up
  weight_decay: 0.01  # AdamW weight decay
  pointer_weight: 1.0  # weight of the pointer loss (L = L_action + w_p·L_pointer + w_h·L_harm)
  pointer_all_turns: false  # train the pointer on turns that name no object too (all labels 0)
  harm_weight: 1.0  # weight of the harm loss
  freeze_layers: 0  # the lowest N encoder layers (and the embeddings) stay as pretrained; 0: end to end, word embeddings included
  threads: 2  # torch CPU threads
  checkpoint_every: 100  # steps between checkpoints (<out>/checkpoint.pt, for --resume)
export:  # What is saved where once trained (always: <out>/model, float16, with the tokenizer, the temperatures fitted on the development split, and train_config.yaml).
  copy_to: ''  # also copy the saved model folder here (e.g. manigpt_bt/assets/models/manigpt-joint to ship it); empty: leave it in <out>/model only
