# Submitit's local executor (pip install hydra-submitit-launcher==1.2.0): the Slurm setup's
# behaviour on one machine, to check a cluster sweep before submitting it.
defaults:
  - submitit_local
  - _self_

timeout_min: 30
cpus_per_task: 1
mem_gb: 4
