"""Run benchmark variants over the object-task items, writing each finished item as it goes.

For each (variant, item) not yet in ``results.jsonl``: compose the pipeline config (the
item's simulator scene, object name, task, attributes, then the user's overrides, then
the variant's), run it, score it against the simulator's ground truth, append the record.
An item that raises is recorded with its error and the run goes on; a variant whose
backend is missing (``MissingDependencyError``: no API key, no server) is skipped with the
reason and nothing recorded, so a later run with the key fills it in.

One :class:`shapegrasp.api.Session` sets up every run: it composes each variant's shared
config once and keeps the components (a managed LLM server) warm across the items; with
``jobs > 1`` each worker process holds its own.
"""
from __future__ import annotations

import time
from typing import Any, Callable, Iterator

from shapegrasp.api import Session
from shapegrasp.errors import InputError, MissingDependencyError, ShapeGraspError
from shapegrasp.objects.catalog import make_object, object_name

from .items import BenchItem, compose_item, run_subdir, select_items
from .metrics import score_run
from .results_store import ResultsLog
from .settings import BenchSettings
from .suites import Variant


# What a record keeps of the reasoner's conversation (PartReasoning.llm_stats), for the report.
LLM_STAT_KEYS = ("calls", "cached_calls", "repairs", "latency_s", "latency_per_call_s", "completion_tokens",
                 "tokens_per_s", "generation_tokens_per_s", "truncated_replies", "structured_modes")


def run_item(item: BenchItem, variant: Variant, settings: BenchSettings, session: Session) -> dict[str, Any]:
    """Run and score one item; errors become the record's ``error`` (except a missing backend)."""
    task = item.task
    category = make_object(task.object_id, settings.seed).category
    record: dict[str, Any] = {
        "variant": variant.name, "item_id": item.item_id, "index": item.index, "split": item.split,
        "group": item.group, "phrasing": item.phrasing, "tags": list(item.tags), "camera": item.camera,
        "object_id": task.object_id, "category": category, "object": object_name(task.object_id),
        "task": task.task, "attributes": list(task.attributes), "accepted_parts": list(task.accepted_parts),
        "avoid_parts": list(task.avoid_parts), "variant_overrides": list(variant.overrides),
        "user_overrides": list(settings.overrides), "seed": settings.seed,
        "executor_enabled": settings.executor,
    }
    t0 = time.perf_counter()
    try:
        cfg = compose_item(task, settings, variant, session)
        run_dir = settings.out_dir / run_subdir(variant.name, item.item_id)
        out = session.run(cfg, run_dir, write_pictures=settings.pictures)
        record.update(score_run(out.artifacts, accepted_parts=task.accepted_parts,
                                avoid_parts=task.avoid_parts, category=category))
        if settings.baselines and variant.table in ("main", ""):
            from .baselines import score_baselines

            record["baselines"] = score_baselines(out.artifacts, cfg, task.accepted_parts, task.avoid_parts)
        dec = out.result.get("decomposition") or {}
        record["decomposition"] = {k: dec.get(k) for k in ("source", "gamma", "n_parts", "reason")}
        source = out.artifacts["observation"].source
        if source.get("camera") or source.get("clutter"):
            record["view"] = {**(source.get("camera") or {}),
                              "clutter": [c.get("object_id") for c in source.get("clutter") or []]}
        record["timings_s"] = dict(out.result.get("timings_s") or out.timings_s)
        record["backend"] = (out.result.get("reasoner") or {}).get("backend")
        record["llm_stats"] = {k: v for k, v in ((out.result.get("reasoner") or {}).get("llm_stats") or {}).items()
                               if k in LLM_STAT_KEYS}
        record["components"] = {slot: {k: d.get(k) for k in ("plugin", "model", "title", "caveat", "knowledge_sha256")
                                       if d.get(k)}
                                for slot, d in (out.result.get("components") or {}).items()}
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


def variant_unavailable(variant: Variant, settings: BenchSettings, item: BenchItem, session: Session) -> str | None:
    """Why the variant cannot run at all (a component it needs is missing: no API key, no
    server, no model file), found by building its pipeline once; None when it can.

    The components stay built (warm) in the session for the items that follow."""
    try:
        session.pipeline(compose_item(item.task, settings, variant, session), settings.out_dir / "runs")
    except MissingDependencyError as exc:
        return str(exc)
    except Exception:  # noqa: BLE001 - a bad override or item: the items record it themselves
        return None
    return None


_WORKER_SESSION: Session | None = None  # a worker process's own session (jobs > 1)


def _start_worker() -> None:
    """Pool initializer: this process's session, closed when the process ends."""
    import multiprocessing.util

    global _WORKER_SESSION
    _WORKER_SESSION = Session()
    multiprocessing.util.Finalize(None, _WORKER_SESSION.close, exitpriority=10)


def _run_in_worker(item: BenchItem, variant: Variant, settings: BenchSettings) -> dict[str, Any]:
    assert _WORKER_SESSION is not None, "started without _start_worker"
    return run_item(item, variant, settings, _WORKER_SESSION)


def check_same_settings(log: ResultsLog, variant: Variant, settings: BenchSettings) -> None:
    """Refuse to mix results made with other overrides into one output folder (per camera:
    the two cameras' records may differ)."""
    for rec in log.for_variant(variant.name):
        if rec.get("camera", "top-down") != settings.camera:
            continue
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
                 session: Session | None = None) -> tuple[ResultsLog, dict[str, str]]:
    """Run every pending (variant, item); returns the log and the variants left out, with why.
    A ``session`` given is used (and left open); otherwise one is made and closed here."""
    if session is None:
        with Session() as own:
            return run_variants(variants, settings, progress=progress, on_record=on_record, session=own)
    settings.out_dir.mkdir(parents=True, exist_ok=True)
    log = ResultsLog(settings.out_dir / "results.jsonl")
    items = select_items(settings.tasks, settings.first, settings.split, phrasings=settings.phrasings,
                         camera=settings.camera, sample=settings.sample, seed=settings.seed)
    unavailable: dict[str, str] = {}
    todo: list[tuple[Variant, BenchItem]] = []
    for v in variants:
        check_same_settings(log, v, settings)
        pending = [it for it in v.select(items)
                   if (rec := log.get((v.name, it.item_id))) is None
                   or (settings.retry_failed and rec.get("status") != "ok")]
        why = variant_unavailable(v, settings, pending[0], session) if pending else None
        if why:
            unavailable[v.name] = why
            continue
        todo += [(v, it) for it in pending]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(todo), unit="item", dynamic_ncols=True,
                   desc=f"bench ({len(log)} done before)")
    try:
        for v, rec, err in _execute(todo, settings, unavailable, session):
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


def _execute(todo: list[tuple[Variant, BenchItem]], settings: BenchSettings, unavailable: dict[str, str],
             session: Session) -> Iterator[tuple[Variant, dict[str, Any] | None, str | None]]:
    """Run the items, in this process or in ``settings.jobs`` worker processes, as they finish."""
    if settings.jobs <= 1:
        for v, it in todo:
            if v.name in unavailable:
                yield v, None, None
                continue
            try:
                yield v, run_item(it, v, settings, session), None
            except MissingDependencyError as exc:
                yield v, None, str(exc)
        return
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    pool = ProcessPoolExecutor(max_workers=settings.jobs, mp_context=multiprocessing.get_context("spawn"),
                               initializer=_start_worker)
    try:
        futures = {pool.submit(_run_in_worker, it, v, settings): v for v, it in todo}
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
