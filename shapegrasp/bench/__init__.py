"""The simulated benchmark: run the pipeline over the object-task items, score, report.

`python -m shapegrasp.bench --help`; see shapegrasp/bench/cli.py.
"""
