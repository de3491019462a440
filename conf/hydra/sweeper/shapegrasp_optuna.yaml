# Tune the decomposition heuristic (gamma start, omega, alpha) for benchmark Part Selection
# with Hydra's Optuna sweeper (pip install hydra-optuna-sweeper==1.2.0). The objective is
# a whole (small) benchmark per trial, so run it through the benchmark's tuning app:
#   python -m shapegrasp.bench.tune -m hydra/sweeper=shapegrasp_optuna +bench.first=12
# (+bench.* keys: tasks, first, executor, seed, segmenter; see shapegrasp/bench/tune.py).
defaults:
  - optuna
  - _self_

direction: maximize        # Part Selection
study_name: shapegrasp_part_selection
storage: null              # e.g. sqlite:///optuna.db to keep and resume the study
n_trials: 20
n_jobs: 1                  # trials at once (each runs its own benchmark)
sampler:
  seed: 0
params:
  decomposer_2d.gamma_start: interval(0.05, 0.3)
  decomposer_3d.gamma_start: interval(0.05, 0.35)
  selector.omega: range(3, 16)
  selector.alpha: interval(0.5, 0.95)
