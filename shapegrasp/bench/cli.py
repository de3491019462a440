"""`python -m shapegrasp.bench`: the simulated evaluation of the paper (Sec. IV).

Examples:
  python -m shapegrasp.bench                              # 49 items, default pipeline, no executor
  python -m shapegrasp.bench --executor --out outputs/bench_lift
  python -m shapegrasp.bench llm=starling decomp=2d --first 5
  python -m shapegrasp.bench --split dev --sample 8 --pictures --out /tmp/bench_look   # report.html
  python -m shapegrasp.bench --suite paper --backends gpt4,starling
  python -m shapegrasp.bench --report-only --out outputs/bench
  python -m shapegrasp.bench --split dev --camera oblique --executor --out outputs/bench_dev
      # oblique views with clutter, beside the top-down records already in outputs/bench_dev

Running again with the same --out resumes: finished items (in results.jsonl) are kept and
only the others run. Pipeline overrides are Hydra overrides, as for `python -m shapegrasp`.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from shapegrasp.errors import InputError, ShapeGraspError

from .items import CAMERAS, PHRASINGS, SPLITS
from .suites import SUITES


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="python -m shapegrasp.bench", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("overrides", nargs="*", help="pipeline overrides, e.g. llm=starling decomp=2d "
                   "reasoner.part_identification=false (applied to every item)")
    p.add_argument("--out", type=Path, default=Path("outputs/bench"),
                   help="output folder (results.jsonl, metrics.json, report.md, runs/); "
                        "reusing it resumes (default: %(default)s)")
    p.add_argument("--split", choices=SPLITS, default="paper",
                   help="paper: the paper's 49 object-task pairs; dev / test: the task set (every "
                        "paraphrase of every task; test is held out: never tune on it) (default: %(default)s)")
    p.add_argument("--suite", choices=SUITES, default=None,
                   help="main: the configuration as given; headline: + the object-name-withheld row "
                        "(default for dev/test); variants: + Table I rows; ablation: + Table III rows; "
                        "threshold: the gamma figure; backends: + --backends rows; paper: all of them "
                        "(default for --split paper: main)")
    p.add_argument("--baselines", action=argparse.BooleanOptionalAction, default=True,
                   help="score the trivial baselines (random, largest, most elongated, nearest the "
                        "centroid) on every item's graph with the same planner (default: on)")
    p.add_argument("--test-log", type=Path, default=None,
                   help="the log of first test-split runs per reasoner version (default: "
                        "docs/benchmark/test_split_log.json in a checkout, else <out>/test_split_log.json)")
    p.add_argument("--tasks", default="all", help="'all' or comma-separated item indices, item ids "
                   "(e.g. 07_hammer_02_hand_over) or object ids (default: all)")
    pick = p.add_mutually_exclusive_group()
    pick.add_argument("--first", type=int, default=None,
                      help="only the first N of the selected items, in split order (grouped by object: "
                           "--first 5 of the paper split is five mugs, one category)")
    pick.add_argument("--sample", type=int, default=None,
                      help="N of the selected items spread over the categories: round-robin over the "
                           "categories, then their tasks and phrasings, in orders drawn from --seed "
                           "(the same N items for the same seed)")
    p.add_argument("--camera", choices=tuple(CAMERAS), default="top-down",
                   help="top-down: the overhead camera (scene=sim); oblique: scene=sim_oblique, the camera "
                        "on a sphere around the object at a random azimuth and an elevation of 30-75 degrees, "
                        "two neighbour objects touching it, stereo depth. Records are tagged with the camera "
                        "(oblique item ids end in @oblique), so both can share one --out folder and the report "
                        "sets them side by side (default: %(default)s)")
    p.add_argument("--phrasings", choices=PHRASINGS, default=None,
                   help="all: every phrasing of every task; first: each task's first phrasing only "
                        "(default: first with --camera oblique, else all)")
    p.add_argument("--executor", action=argparse.BooleanOptionalAction, default=False,
                   help="attempt the lift with the simulated Jaco (executor=jaco_sim)")
    p.add_argument("--seed", type=int, default=0, help="object/scene/pipeline seed (default: 0)")
    p.add_argument("--segmenter", default="mask", help="segmenter plugin; 'mask' takes the "
                   "simulator's exact mask, as a stand-in for SAM (default: %(default)s)")
    p.add_argument("--backends", default="", help="Table II rows to add, comma-separated: the experiment "
                   "files conf/experiment/backend_<name>.yaml (e.g. gpt4,starling); one whose backend "
                   "is not available (no key, no server) is reported as not run")
    p.add_argument("--pictures", action="store_true", help="write each run's pictures into runs/")
    p.add_argument("--cache-dir", type=Path, default=None,
                   help="CoACD/LLM cache (default: <out>/cache, so a first run is timed cold)")
    p.add_argument("--jobs", type=int, default=1, help="items run at once in worker processes "
                   "(default: %(default)s; each worker starts its own SAPIEN)")
    p.add_argument("--retry-failed", action="store_true", help="run items recorded as failed again")
    p.add_argument("--report-only", action="store_true",
                   help="only rebuild metrics.json and report.md from results.jsonl")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    return p.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        return _run(args)
    except ShapeGraspError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"interrupted: finished items are in {args.out / 'results.jsonl'}; run the same "
              f"command again to resume", file=sys.stderr)
        return 130


def bench_settings(args: argparse.Namespace):
    """The run's BenchSettings from the parsed command line (oblique: first phrasings by default)."""
    from .settings import BenchSettings

    phrasings = args.phrasings or ("first" if args.camera == "oblique" else "all")
    return BenchSettings(out_dir=args.out, overrides=list(args.overrides), split=args.split, tasks=args.tasks,
                         first=args.first, sample=args.sample, executor=args.executor, seed=args.seed,
                         segmenter=args.segmenter, pictures=args.pictures,
                         cache_dir=args.cache_dir, retry_failed=args.retry_failed,
                         jobs=max(1, args.jobs), baselines=args.baselines, camera=args.camera,
                         phrasings=phrasings)


def check_overrides(items: list, settings, variants: list, session=None) -> None:
    """Fail in one line, before any item runs, on an override the pipeline's config cannot take
    (a typo, an unknown key or option): the first item's config is composed for every variant,
    as each item's will be (in ``session``, which keeps the composed configs for the run)."""
    from shapegrasp.cli import override_syntax_error

    from .items import compose_item

    problem = override_syntax_error(list(settings.overrides))
    if problem:
        raise InputError(problem)
    for variant in variants if items else ():
        compose_item(items[0].task, settings, variant, session)


def _run(args: argparse.Namespace) -> int:
    from .items import select_items
    from .protocol import default_log_path, record_test_run
    from .results_store import ResultsLog
    from .runner import run_variants
    from .suites import suite_variants
    from .summary import split_key, write_outputs

    backends = [b.strip() for b in args.backends.split(",") if b.strip()]
    suite = args.suite or ("main" if args.split == "paper" else "headline")
    variants = suite_variants(suite, backends)
    settings = bench_settings(args)
    items = select_items(args.tasks, args.first, args.split, phrasings=settings.phrasings, camera=args.camera,
                         sample=args.sample, seed=args.seed)
    n_items = len(items)
    test_log = args.test_log or default_log_path(args.out)
    if args.report_only:
        log, unavailable = ResultsLog(args.out / "results.jsonl"), {}
    else:
        from shapegrasp.api import Session

        with Session() as session:
            check_overrides(items, settings, variants, session)
            log, unavailable = run_variants(variants, settings, progress=not args.no_progress, session=session)
        if log.repaired_bytes:
            print(f"note: dropped a truncated last line ({log.repaired_bytes} bytes) of "
                  f"{log.path}; that item ran again", file=sys.stderr)
    if args.split == "test" and not args.report_only:
        record_test_run(test_log, list(log))
    info = {"suite": suite, "split": args.split, "camera": args.camera, "phrasings": settings.phrasings,
            "overrides": list(args.overrides), "seed": args.seed,
            "executor": args.executor, "segmenter": args.segmenter, "tasks": args.tasks,
            "first": args.first, "sample": args.sample, "n_items": n_items, "backends": backends, "test_log": str(test_log)}
    if args.report_only:  # the report describes the last run, not this command's defaults
        last = last_run_settings(args.out)
        if last:
            info = {**last, "test_log": str(test_log)}
    metrics = write_outputs(args.out, log, variants, unavailable, info)
    key = split_key(info.get("split", args.split), info.get("camera", args.camera))
    split_m = ((metrics["splits"].get(key) or {}).get("variants") or {}).get("main")
    main_m = split_m["metrics"] if split_m else None
    if main_m:
        print(console_line(key, main_m))
    print(f"wrote {args.out / 'metrics.json'}, {args.out / 'report.md'} and {args.out / 'report.html'}")
    return 0


def last_run_settings(out: Path) -> dict:
    """The settings of the last run written to ``out`` (its metrics.json), {} when there is none."""
    try:
        return dict(json.loads((out / "metrics.json").read_text(encoding="utf-8")).get("settings") or {})
    except (OSError, ValueError):
        return {}


def _num(x: object) -> str:
    return "n/a" if x is None else str(x)


def console_line(key: str, m: dict) -> str:
    """The one line a run ends with: the main variant's figures; a figure that was not measured
    says why instead of 'None' (no executor, no labelled node, no item finished)."""
    pid = (f"part id {m['part_identification']} ({_num(m.get('part_identification_target'))})"
           if m.get("part_identification") is not None else "part id: n/a (no labelled node)")
    lift = (f"lift {_num(m.get('lift_success'))} (strict), {_num(m.get('lift_success_lenient'))} (lenient)"
            if m.get("n_lifts") else "lift: not run (no --executor)")
    time = (f"median {m['time_median_s']} s/item" if m.get("time_median_s") is not None
            else "median time: n/a (no item finished)")
    return (f"{key} main: part selection {_num(m.get('part_selection'))}, {pid}, {lift}, "
            f"{m.get('n_errors', 0)} errors, {time}")
