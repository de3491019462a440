# Slurm cluster through Hydra's Submitit launcher (pip install hydra-submitit-launcher==1.2.0).
#   python -m shapegrasp -m hydra/launcher=shapegrasp_slurm hydra.launcher.partition=<yours> \
#     decomposer_2d.gamma_start=0.1,0.15,0.2 selector.omega=5,10 selector.alpha=0.7,0.85
# Each job is one pipeline run: CPU only (CoACD, the offline reasoner, SAPIEN on lavapipe).
defaults:
  - submitit_slurm
  - _self_

timeout_min: 30            # a run takes seconds; the LLM backends' retries can take minutes
cpus_per_task: 2
mem_gb: 4
nodes: 1
tasks_per_node: 1
partition: null            # your Slurm partition
array_parallelism: 64      # most jobs running at once
