# The embedded head's training config, resolved (every option written out).
#   manigpt-bt train --config <this file>     (meanings: manigpt-bt train --help-config embedded)
family: embedded  # which model family this config trains
out: runs/r29/u0  # where checkpoints and the final model go
seed: 0  # shuffling and initialisation seed
data:  # What the run trains and validates on (a folder made by `manigpt-bt data generate`).
  folder: runs/data-v23  # folder with train.jsonl and validation.jsonl from `manigpt-bt data generate`
  extra_train: []  # more dialogue JSONL files to train on (e.g. the seed set)
  max_train_examples: 0  # 0 = all; otherwise a random subset of this size
  max_val_examples: 3000  # validation examples scored after each epoch
  encoding_cache: runs/enc29.pt  # file of cached frozen-encoder outputs ("" = <folder>/encodings.pt); reused across runs
model:  # The head's shape and inputs (saved in its config.json).
  d_model: 128  # head width
  n_layers: 2  # head encoder layers
  n_heads: 4  # attention heads
  d_ff: 256  # feed-forward width
  dec_layers: 1  # reply decoder layers
  dropout: 0.0  # dropout in head and decoder (costly on CPU; the frozen encoder already regularises)
  reply_vocab_size: 6000  # most WordPieces the decoder writes itself (the rest it copies)
  use_tokens: true  # ablation: feed the query's token states (false = sentence embedding only)
  use_lexical: true  # ablation: lexical/typo match features of labels in the query
  use_similarity: true  # ablation: frozen-encoder cosine of query and label
  exclusion_feature: true  # a label column: the query names it to rule it out ("not the fork")
  clause_feature: true  # label columns from each part of a request that states two needs, compared with the knowledge index ("it's cold in here and the desk is too shiny for the mouse"); off without use_knowledge
  bilinear: true  # learned metric between query and label sentence embeddings in the object score
  count_head: true  # predict how many objects the action takes (false: a fixed p threshold adds extras)
  use_knowledge: true  # read the knowledge base's needs, names and attributes (index shipped with the model)
  tune_top_layer: false  # the head gets its own copy of MiniLM's top layer over the query, trained
  fallback_threshold: 0.0  # default confirm-fallback threshold stored with the model
  init_from: runs/r13/d  # a trained head's folder: start from its weights and architecture instead of random ones, to train a shipped head further on new data (the size and feature options above are then its own, but exclusion_feature and clause_feature give a head without them their weights, at zero)
training:  # The optimiser, the loss and the run's schedule.
  epochs: 1  # passes over the training examples (the cosine schedule's length)
  stop_after_epoch: 0  # 0 = train all epochs; N = stop (and save) after epoch N, on the schedule of `epochs`
  time_budget_min: 30.0  # stop training (and save) after this many minutes
  batch_size: 128  # examples per step
  lr: 0.0002  # peak AdamW learning rate (cosine decay, linear warm-up)
  warmup_steps: 40  # linear warm-up steps
  weight_decay: 0.01  # AdamW weight decay
  reply_weight: 0.5  # λ in L = L_a + λ·L_r
  exclusion_lr: 0.002  # peak learning rate of the exclusion column's vector (0 = lr); a head given the column by init_from starts it at zero, and at a fine-tune's small lr one epoch barely moves it
  clause_lr: 0.002  # peak learning rate of the map that reads the clause columns (0 = lr); init_from starts it at zero
  top_layer_lr: 0.0001  # peak learning rate of the top-layer copy (tune_top_layer; it starts from MiniLM's weights)
  hide_closest_needs: 2  # need phrases closest to each training request that its features do not see (the request was made from one of them; a stranger's phrasing is in no knowledge base)
  bf16: true  # run the training forward under bfloat16 autocast (weights, optimiser and validation stay float32) and with the matrix-product attention kernel (`attention_kernel`): on cores with AVX512-BF16 a step is faster (the model card has the times)
  threads: 1  # torch CPU threads (one is faster on a shared two-core machine: no spin-waiting)
  log_every: 50  # steps between loss logs
