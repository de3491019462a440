"""Time the CLI's start: ``--help``, ``--cfg job`` and the bundled sample run, against
``python -c pass`` measured in the same run (the interpreter's own start on this machine).

The commands run round-robin (one of each, then again) so that a change in the machine's
load falls on all of them alike; each figure is the median wall time over ``--runs``, with
its ratio to ``python -c pass``. The sample runs with a warm cache (one untimed run first,
into a temporary cache and output folder), as a user's second run does. The load average is
printed first: on a busy machine, repeat at a quiet moment. ``--repo`` times another
checkout (e.g. an unpacked ``git archive`` of an older commit, with ``shapegrasp_plugins``
and ``shapegrasp_conf`` links to ``plugins`` and ``conf``) with the same interpreter.

    .venv/bin/python benchmarks/bench_startup.py [--runs 5] [--repo DIR]
"""
from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def commands(tmp: Path) -> dict[str, list[str]]:
    py = [sys.executable]
    run = [f"hydra.run.dir={tmp}/run", f"cache_dir={tmp}/cache"]  # as `python -m shapegrasp`, pictures too
    return {"python -c pass": py + ["-c", "pass"],
            "--help": py + ["-m", "shapegrasp", "--help"],
            "--cfg job": py + ["-m", "shapegrasp", "--cfg", "job"],
            "sample run": py + ["-m", "shapegrasp", *run]}


def timed(cmd: list[str], repo: Path, env: dict[str, str]) -> float:
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=repo, env=env, capture_output=True, text=True, timeout=300)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({proc.returncode}): {proc.stderr.strip()[-500:]}")
    return wall


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--repo", type=Path, default=REPO, help="checkout to time (default: this one)")
    args = ap.parse_args()
    repo = args.repo.resolve()
    env = {**os.environ, "PYTHONPATH": str(repo), "LITELLM_LOCAL_MODEL_COST_MAP": "True",
           "OPENAI_API_KEY": ""}
    print(f"repo {repo}; load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}; "
          f"{os.cpu_count()} cores; {args.runs} runs each, round-robin")
    with tempfile.TemporaryDirectory(prefix="sg-startup-") as tmp:
        cmds = commands(Path(tmp))
        timed(cmds["sample run"], repo, env)  # warm the cache (CoACD, replies) and the OS file cache
        times: dict[str, list[float]] = {name: [] for name in cmds}
        for _ in range(args.runs):
            for name, cmd in cmds.items():
                times[name].append(timed(cmd, repo, env))
    base = statistics.median(times["python -c pass"])
    print(f"{'command':<16} {'median s':>9} {'min s':>7} {'x python -c pass':>17} {'- python -c pass s':>19}")
    for name, ts in times.items():
        med = statistics.median(ts)
        print(f"{name:<16} {med:9.3f} {min(ts):7.3f} {med / base:17.1f} {med - base:19.3f}")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
