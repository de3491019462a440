# At the end of a multirun, summary.csv and summary.md in the sweep folder: one row per job
# (the overrides that differ, decomposition, parts, grasped part, score, time). shapegrasp/sweep_summary.py
sweep_summary:
  _target_: shapegrasp.sweep_summary.SweepSummary
