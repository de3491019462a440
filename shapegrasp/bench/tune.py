"""`python -m shapegrasp.bench.tune`: one benchmark as a Hydra job that returns Part Selection.

This is what Hydra's Optuna sweeper optimises (``hydra/sweeper=shapegrasp_optuna``):
every trial's pipeline overrides (e.g. ``selector.omega=7``) are applied to every
benchmark item and the trial's value is the benchmark's Part Selection. Benchmark
options go under ``+bench.``: ``split`` (paper, the default, or dev; never test, which is
for the figures), ``tasks`` (default all), ``first``, ``executor`` (false), ``seed`` (0),
``segmenter`` (mask). Each trial writes a normal benchmark folder (results,
metrics.json, report.md) into its Hydra job directory under ``bench/``.

  python -m shapegrasp.bench.tune -m hydra/sweeper=shapegrasp_optuna +bench.first=12
  python -m shapegrasp.bench.tune +bench.first=5 selector.omega=7     # one trial
"""
from __future__ import annotations

from pathlib import Path

import hydra
from omegaconf import DictConfig

from shapegrasp.api import CONF_DIR


def _pipeline_overrides(task_overrides: list[str]) -> list[str]:
    return [o for o in task_overrides if not o.lstrip("+~").startswith(("bench.", "bench="))]


@hydra.main(version_base="1.3", config_path=str(CONF_DIR), config_name="config")
def tune_main(cfg: DictConfig) -> float:
    from hydra.core.hydra_config import HydraConfig

    from .items import select_items
    from .runner import run_variants
    from .settings import BenchSettings
    from .suites import main_variant
    from .summary import write_outputs
    from ..errors import InputError

    hc = HydraConfig.get()
    bench = cfg.get("bench") or {}
    split = str(bench.get("split", "paper"))
    if split not in ("paper", "dev"):
        raise InputError(f"+bench.split: tune on paper or dev, got {split!r} (the test split is never tuned on)")
    overrides = _pipeline_overrides(list(hc.overrides.task))
    out_dir = Path(hc.runtime.output_dir) / "bench"
    settings = BenchSettings(out_dir=out_dir, overrides=overrides, split=split, tasks=str(bench.get("tasks", "all")),
                             first=bench.get("first"), executor=bool(bench.get("executor", False)),
                             seed=int(bench.get("seed", 0)), segmenter=str(bench.get("segmenter", "mask")))
    variants = [main_variant()]
    log, unavailable = run_variants(variants, settings, progress=False)
    info = {"suite": "main", "overrides": overrides, "seed": settings.seed, "executor": settings.executor,
            "segmenter": settings.segmenter, "tasks": settings.tasks, "first": settings.first,
            "split": split,
            "n_items": len(select_items(settings.tasks, settings.first, settings.split))}
    metrics = write_outputs(out_dir, log, variants, unavailable, info)
    value = (metrics["variants"].get("main") or {}).get("metrics", {}).get("part_selection")
    print(f"part selection {value} with {' '.join(overrides) or 'the defaults'} ({out_dir})")
    return float(value or 0.0)


if __name__ == "__main__":
    from shapegrasp.config_schema import register_schemas

    register_schemas()
    tune_main()
