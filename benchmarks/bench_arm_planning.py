"""Planning time per grasp of the simulated arm (executor jaco_sim, motion=planned), from a benchmark run.

Every grasp the executor planned (the one it tried and each one it passed over, ``tried``) in
the run folders of a benchmark output (``runs/<variant>/<item>/result.json``): the median and
95th percentile of the planning time (IK, descent and lift checks, home -> pre-grasp), the
collision model's set-up time per item, how often the straight move from home was free and how
often RRTConnect was needed, and the reasons grasps were passed over.

    .venv/bin/python -m shapegrasp.bench --split dev --camera oblique --phrasings first --executor --out OUT
    .venv/bin/python benchmarks/bench_arm_planning.py OUT [--variant main]
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
from collections import Counter
from pathlib import Path


def _pct(values: list[float], q: float) -> float:
    s = sorted(values)
    return s[min(len(s) - 1, max(0, int(round(q * (len(s) - 1)))))]


def collect(out_dir: Path, variant: str) -> dict:
    plan_s, setup_s, kinds, passed_over = [], [], Counter(), Counter()
    items = 0
    for path in sorted((out_dir / "runs" / variant).glob("*/result.json")):
        ex = json.loads(path.read_text()).get("execution") or {}
        motion = (ex.get("details") or {}).get("motion") or {}
        tried = ex.get("tried") or []
        if not motion and not tried:
            continue  # no planned motion in this run (motion=direct, or no executor)
        items += 1
        if motion.get("setup_s") is not None:
            setup_s.append(float(motion["setup_s"]))
        for t in tried:
            if t.get("plan_s") is not None:
                plan_s.append(float(t["plan_s"]))
            passed_over[str(t.get("reason", "")).split(":")[0]] += 1
        if motion.get("plan_s") is not None and ex.get("attempted"):
            plan_s.append(float(motion["plan_s"]))
            kinds["sampled (RRTConnect)" if not motion.get("direct") else "straight move free"] += 1
    if not plan_s:
        raise SystemExit(f"error: no planned grasp in {out_dir / 'runs' / variant} (run the benchmark with "
                         "the executor, motion=planned)")
    return {"items": items, "grasps_planned": len(plan_s),
            "plan_s": {"median": round(statistics.median(plan_s), 3), "p95": round(_pct(plan_s, 0.95), 3),
                       "max": round(max(plan_s), 3)},
            "setup_s": {"median": round(statistics.median(setup_s), 3)} if setup_s else None,
            "approach": dict(kinds), "passed_over": dict(passed_over)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out", type=Path, help="a benchmark output folder (with runs/)")
    p.add_argument("--variant", default="main")
    a = p.parse_args(argv)
    if not (a.out / "runs").is_dir():
        print(f"error: {a.out} has no runs/ folder: not a benchmark output", file=sys.stderr)
        return 2
    print(json.dumps(collect(a.out, a.variant), indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
