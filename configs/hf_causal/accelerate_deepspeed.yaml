# accelerate launch config: one machine, 4 GPUs, DeepSpeed ZeRO-2 (the paper's 4×A100).
# The DeepSpeed settings live in deepspeed_zero2.json, which the training YAML names too.
compute_environment: LOCAL_MACHINE
distributed_type: DEEPSPEED
deepspeed_config:
  deepspeed_config_file: configs/hf_causal/deepspeed_zero2.json
  zero3_init_flag: false
machine_rank: 0
main_training_function: main
num_machines: 1
num_processes: 4
rdzv_backend: static
same_network: true
use_cpu: false
