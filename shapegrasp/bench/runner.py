"""Run benchmark variants over the object-task items, writing each finished item as it goes.

For each (variant, item) not yet in ``results.jsonl``: compose the pipeline config (the
item's simulator scene, object name, task, attributes, then the user's overrides, then
the variant's), run it, score it against the simulator's ground truth, append the record.
An item that raises is recorded with its error and the run goes on; a variant whose
backend is missing (``MissingDependencyError``: no API key, no server) is skipped with the
reason and nothing recorded, so a later run with the key fills it in.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator

from shapegrasp.errors import InputError, MissingDependencyError, ShapeGraspError
from shapegrasp.objects.catalog import load_tasks, make_object, object_name, task_id
from shapegrasp.sim.object_spec import TaskSpec

from .metrics import score_run
from .results_store import ResultsLog
from .suites import Variant


@dataclass
class BenchSettings:
    """What a benchmark run does (the command line, parsed)."""

    out_dir: Path
    overrides: list[str] = field(default_factory=list)  # the user's pipeline overrides
    tasks: str = "all"  # all | comma-separated item ids, object ids or item indices
    first: int | None = None  # then keep only the first N of those
    executor: bool = False
    seed: int = 0
    segmenter: str = "mask"
    pictures: bool = False
    cache_dir: Path | None = None  # CoACD/LLM cache; default <out_dir>/cache
    retry_failed: bool = False
    jobs: int = 1  # items run at once, each in its own worker process


def select_items(spec: str = "all", first: int | None = None,
                 tasks: list[TaskSpec] | None = None) -> list[tuple[int, TaskSpec]]:
    """Items by a selection: 'all' or entries, comma-separated; then the first N of them.

    An entry may be an item index ('7'), an item id ('07_hammer_01_hand_over'), or an
    object id ('hammer_01': all its tasks).
    """
    tasks = load_tasks() if tasks is None else tasks
    items = list(enumerate(tasks))
    spec = str(spec).strip()
    if spec not in ("", "all"):
        items = _pick_items(spec, items)
    if first is not None:
        if first < 1:
            raise InputError(f"--first must be at least 1, got {first}")
        items = items[:first]
    return items


def _pick_items(spec: str, items: list[tuple[int, TaskSpec]]) -> list[tuple[int, TaskSpec]]:
    chosen: dict[int, TaskSpec] = {}
    for raw in (s.strip() for s in spec.split(",")):
        if not raw:
            continue
        hits = [(i, t) for i, t in items
                if raw == task_id(i, t) or raw == t.object_id or (raw.isdigit() and int(raw) == i)]
        if not hits:
            raise InputError(f"--tasks: no item {raw!r} (give 'all', item indices 0-"
                             f"{len(items) - 1}, item ids or object ids)")
        chosen.update(hits)
    return sorted(chosen.items())


def _quote(value: str) -> str:
    return "'" + value.replace("\\", "\\\\").replace("'", "\\'") + "'"


def _key(override: str) -> str:
    return override.split("=", 1)[0].lstrip("+~")


def item_overrides(task: TaskSpec, settings: BenchSettings) -> list[str]:
    """The overrides that put one item into the simulator scene."""
    attrs = ",".join(_quote(a) for a in task.attributes)
    cache = settings.cache_dir or (settings.out_dir / "cache")
    out = ["scene=sim", f"scene.object={task.object_id}", f"scene.seed={settings.seed}",
           f"seed={settings.seed}", f"object={_quote(object_name(task.object_id))}",
           f"task={_quote(task.task)}", f"object_attributes=[{attrs}]",
           f"segmenter={settings.segmenter}",
           f"executor={'jaco_sim' if settings.executor else 'none'}",
           f"cache_dir={_quote(str(Path(cache).resolve()))}"]
    if task.gripper_max_width_cm is not None:
        out += [f"robot.gripper_max_width_cm={task.gripper_max_width_cm}",
                "robot.tell_llm_gripper_width=true"]
    return out


def item_values(task: TaskSpec) -> dict[str, Any]:
    """The item's own config values (those ``item_overrides`` sets as key=value), as Python values."""
    out: dict[str, Any] = {"scene.object": task.object_id, "object": object_name(task.object_id),
                           "task": task.task, "object_attributes": list(task.attributes)}
    if task.gripper_max_width_cm is not None:
        out["robot.gripper_max_width_cm"] = task.gripper_max_width_cm
        out["robot.tell_llm_gripper_width"] = True
    return out


def merge_overrides(*groups: list[str]) -> list[str]:
    """Later groups replace earlier overrides of the same key; order otherwise kept."""
    merged: dict[str, str] = {}
    for group in groups:
        for ov in group:
            merged.pop(_key(ov), None)
            merged[_key(ov)] = ov
    return list(merged.values())


def compose(overrides: list[str]):
    """Compose the root config; inside a running Hydra app (the tuning app) use its Hydra."""
    from hydra.core.global_hydra import GlobalHydra

    from shapegrasp.app import compose_config

    if GlobalHydra.instance().is_initialized():
        from hydra import compose as hydra_compose

        return hydra_compose(config_name="config", overrides=list(overrides))
    return compose_config(overrides)


_BASE_CONFIGS: dict[tuple[str, ...], Any] = {}


def compose_item(task: TaskSpec, settings: BenchSettings, variant: Variant):
    """The item's config: the variant's base config (composed once per process for the
    overrides every item shares), with the item's own values set on a copy.

    Hydra applies plain ``key=value`` overrides after composing the defaults list, so
    setting them on a copy of the composed config gives the config ``compose`` would
    (a test checks they are equal, ``hydra`` node aside); composing costs ~0.2 s, the copy
    a few ms. Item keys
    the user's or the variant's overrides set are left to those overrides.
    """
    import copy

    from omegaconf import OmegaConf

    shared = merge_overrides(item_overrides(task, settings), settings.overrides, variant.overrides)
    own = {_key(ov): ov for ov in item_overrides(task, settings)}
    values = {k: v for k, v in item_values(task).items() if own.get(k) in shared}
    base = tuple(ov for ov in shared if not (_key(ov) in values and own.get(_key(ov)) == ov))
    if base not in _BASE_CONFIGS:
        if len(_BASE_CONFIGS) > 32:
            _BASE_CONFIGS.clear()
        _BASE_CONFIGS[base] = compose(list(base))
    cfg = copy.deepcopy(_BASE_CONFIGS[base])
    for key, value in values.items():
        OmegaConf.update(cfg, key, value, merge=False)
    return cfg


def run_item(index: int, task: TaskSpec, variant: Variant, settings: BenchSettings) -> dict[str, Any]:
    """Run and score one item; errors become the record's ``error`` (except a missing backend)."""
    from shapegrasp.app import run_pipeline

    item = task_id(index, task)
    category = make_object(task.object_id, settings.seed).category
    record: dict[str, Any] = {
        "variant": variant.name, "item_id": item, "index": index, "object_id": task.object_id,
        "category": category, "object": object_name(task.object_id), "task": task.task,
        "attributes": list(task.attributes), "accepted_parts": list(task.accepted_parts),
        "avoid_parts": list(task.avoid_parts), "variant_overrides": list(variant.overrides),
        "user_overrides": list(settings.overrides), "seed": settings.seed,
        "executor_enabled": settings.executor,
    }
    t0 = time.perf_counter()
    try:
        cfg = compose_item(task, settings, variant)
        run_dir = settings.out_dir / "runs" / variant.name / item
        out = run_pipeline(cfg, run_dir, write_pictures=settings.pictures)
        record.update(score_run(out.artifacts, accepted_parts=task.accepted_parts,
                                avoid_parts=task.avoid_parts, category=category))
        dec = out.result.get("decomposition") or {}
        record["decomposition"] = {k: dec.get(k) for k in ("source", "gamma", "n_parts", "reason")}
        record["timings_s"] = dict(out.result.get("timings_s") or out.timings_s)
        record["backend"] = (out.result.get("reasoner") or {}).get("backend")
        record["status"] = "ok"
    except MissingDependencyError:
        raise
    except ShapeGraspError as exc:
        record.update(status="error", error=str(exc), error_type=type(exc).__name__,
                      stage=getattr(exc, "stage_slot", None))
    except Exception as exc:  # noqa: BLE001 - one bad item must not end the benchmark
        record.update(status="error", error=f"{type(exc).__name__}: {exc}", error_type="internal",
                      stage=getattr(exc, "stage_slot", None))
    record["wall_s"] = round(time.perf_counter() - t0, 4)
    return record


def unreachable_backend(variant: Variant, settings: BenchSettings, task: TaskSpec) -> str | None:
    """Why the variant's LLM server cannot be reached (a TCP connect to llm.api_base), or None.

    Saves running every item into the backend's connection retries when no server runs.
    """
    import socket
    from urllib.parse import urlparse

    try:
        cfg = compose(merge_overrides(item_overrides(task, settings), settings.overrides, variant.overrides))
    except ShapeGraspError:
        return None  # the items will fail with this error themselves
    except Exception:  # noqa: BLE001 - a bad override: let the items record it
        return None
    llm = cfg.get("llm") or {}
    base = llm.get("api_base")
    if not base:
        return None
    url = urlparse(str(base))
    if not url.hostname:
        return None
    port = url.port or (443 if url.scheme == "https" else 80)
    try:
        with socket.create_connection((url.hostname, port), timeout=3):
            return None
    except OSError as exc:
        return (f"cannot reach the {llm.get('plugin')} server at {base} ({exc.strerror or exc}); "
                f"start it or set llm.api_base")


def check_same_settings(log: ResultsLog, variant: Variant, settings: BenchSettings) -> None:
    """Refuse to mix results made with other overrides into one output folder."""
    for rec in log.for_variant(variant.name):
        if (rec.get("variant_overrides") != list(variant.overrides)
                or rec.get("user_overrides") != list(settings.overrides)
                or rec.get("seed") != settings.seed
                or rec.get("executor_enabled") != settings.executor):
            raise InputError(f"{log.path} holds results of variant '{variant.name}' made with other "
                             f"settings (overrides {rec.get('user_overrides')} + "
                             f"{rec.get('variant_overrides')}, seed {rec.get('seed')}, executor "
                             f"{rec.get('executor_enabled')}): use another --out folder")


def run_variants(variants: list[Variant], settings: BenchSettings, *,
                 progress: bool = True, on_record: Callable[[dict[str, Any]], None] | None = None,
                 ) -> tuple[ResultsLog, dict[str, str]]:
    """Run every pending (variant, item); returns the log and the variants left out, with why."""
    settings.out_dir.mkdir(parents=True, exist_ok=True)
    log = ResultsLog(settings.out_dir / "results.jsonl")
    items = select_items(settings.tasks, settings.first)
    unavailable: dict[str, str] = {}
    todo: list[tuple[Variant, int, TaskSpec]] = []
    for v in variants:
        check_same_settings(log, v, settings)
        pending = [(idx, t) for idx, t in v.select(items)
                   if (rec := log.get((v.name, task_id(idx, t)))) is None
                   or (settings.retry_failed and rec.get("status") != "ok")]
        why = unreachable_backend(v, settings, pending[0][1]) if pending else None
        if why:
            unavailable[v.name] = why
            continue
        todo += [(v, idx, t) for idx, t in pending]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(todo), unit="item", dynamic_ncols=True,
                   desc=f"bench ({len(log)} done before)")
    try:
        for v, rec, err in _execute(todo, settings, unavailable):
            if err is not None:
                unavailable.setdefault(v.name, err)
            elif rec is not None:
                log.append(rec)
                if on_record is not None:
                    on_record(rec)
            if bar is not None:
                bar.set_postfix_str(f"{v.name} {rec['item_id'] if rec else ''}", refresh=False)
                bar.update(1)
    finally:
        if bar is not None:
            bar.close()
    return log, unavailable


def _execute(todo: list[tuple[Variant, int, TaskSpec]], settings: BenchSettings,
             unavailable: dict[str, str]) -> Iterator[tuple[Variant, dict[str, Any] | None, str | None]]:
    """Run the items, in this process or in ``settings.jobs`` worker processes, as they finish."""
    if settings.jobs <= 1:
        for v, idx, t in todo:
            if v.name in unavailable:
                yield v, None, None
                continue
            try:
                yield v, run_item(idx, t, v, settings), None
            except MissingDependencyError as exc:
                yield v, None, str(exc)
        return
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    pool = ProcessPoolExecutor(max_workers=settings.jobs,
                               mp_context=multiprocessing.get_context("spawn"))
    try:
        futures = {pool.submit(run_item, idx, t, v, settings): v for v, idx, t in todo}
        for fut in as_completed(futures):
            v = futures[fut]
            try:
                rec = fut.result()
            except MissingDependencyError as exc:
                yield v, None, str(exc)
            else:
                yield v, (None if v.name in unavailable else rec), None
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
