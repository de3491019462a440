"""Aggregate benchmark records: the metrics of one variant (or one category, one tag).

Part Identification is micro-averaged over nodes; Part Selection and Lift Success are over
items, a failed item (an error) counting as a failure. Baselines are scored on the same
items and nodes (``record["baselines"]``, see :mod:`.baselines`); the random baseline is an
expected value. Paraphrase consistency: the share of tasks (groups of phrasings) whose
phrasings all had their grasp on the same ground-truth part.
"""
from __future__ import annotations

import statistics
from typing import Any, Iterable

from .lift_failures import failure_counts


def paraphrase_consistency(ok: list[dict[str, Any]]) -> dict[str, Any] | None:
    """Share of tasks with >= 2 phrasings run whose phrasings all selected the same part."""
    groups: dict[str, list[dict[str, Any]]] = {}
    for r in ok:
        groups.setdefault(str(r.get("group") or r["item_id"]), []).append(r)
    multi = {g: rs for g, rs in groups.items() if len(rs) >= 2}
    if not multi:
        return None
    same = [g for g, rs in multi.items() if len({_grasped_part(r) for r in rs}) == 1]
    return {"share": round(len(same) / len(multi), 4), "n_tasks": len(multi),
            "inconsistent": sorted(set(multi) - set(same))}


def _grasped_part(r: dict[str, Any]) -> str | None:
    sel = r.get("selected") or {}
    parts = sel.get("contact_parts") or []
    return "+".join(sorted(set(p or "-" for p in parts))) if parts else sel.get("gt_part")


def baseline_rates(recs: list[dict[str, Any]]) -> dict[str, dict[str, float | None]]:
    """Each baseline's Part Selection (and strict / lenient Lift Success where its grasps were
    tried) over the same items; an item without its score (an error) counts as a failure."""
    names = sorted({b for r in recs for b in (r.get("baselines") or {})})
    out: dict[str, dict[str, float | None]] = {}
    for b in names:
        entries = [(r.get("baselines") or {}).get(b) or {} for r in recs]
        row: dict[str, float | None] = {}
        for metric in ("part_selection", "lift_success", "lift_success_lenient"):
            if metric == "part_selection" or any(metric in e for e in entries):
                vals = [float(e.get(metric) or 0.0) for e in entries]
                row[metric] = round(sum(vals) / len(vals), 4) if vals else None
        out[b] = row
    return out


def _ratio(hits: int, total: int) -> float | None:
    return round(hits / total, 4) if total else None


def aggregate(records: Iterable[dict[str, Any]]) -> dict[str, Any]:
    """The benchmark's metrics over the records of one variant (see module docstring)."""
    recs = list(records)
    ok = [r for r in recs if r.get("status") == "ok"]
    labelled = [n for r in ok if r.get("labels_available") for n in r.get("nodes", [])
                if n.get("gt_part") is not None]
    target = [n for r in ok if r.get("labels_available") for n in r.get("nodes", [])
              if n.get("gt_part") in r.get("accepted_parts", [])]
    executed = [r for r in recs if r.get("lift") is not None or r.get("executor_enabled")]
    totals = [r["timings_s"]["total"] for r in ok if "total" in (r.get("timings_s") or {})]
    stages: dict[str, list[float]] = {}
    for r in ok:
        for k, v in (r.get("timings_s") or {}).items():
            if k != "total" and v is not None:
                stages.setdefault(k, []).append(float(v))
    sources = [(r.get("decomposition") or {}).get("source") for r in ok]
    n_parts = [(r.get("decomposition") or {}).get("n_parts") for r in ok]
    n_parts = [n for n in n_parts if n is not None]
    llm = [r["llm_stats"] for r in ok if (r.get("llm_stats") or {}).get("calls")]
    return {
        "n_items": len(recs),
        "n_ok": len(ok),
        "n_errors": len(recs) - len(ok),
        "errors": {r["item_id"]: r.get("error", "") for r in recs if r.get("status") != "ok"},
        "part_identification": _ratio(sum(bool(n.get("label_correct")) for n in labelled),
                                      len(labelled)),
        "part_identification_target": _ratio(sum(bool(n.get("label_correct")) for n in target),
                                             len(target)),
        "n_nodes_scored": len(labelled),
        "part_selection": _ratio(sum(bool(r.get("part_selection")) for r in ok), len(recs)),
        "part_selection_node": _ratio(sum(bool(r.get("part_selection_node")) for r in ok), len(recs)),
        "reasoner_top_selection": _ratio(sum(bool(r.get("reasoner_top_correct")) for r in ok),
                                         len(recs)),
        "selected_avoided_part": _ratio(sum(bool(r.get("selected_avoided_part")) for r in ok),
                                        len(recs)),
        "n_task_not_placed": sum(bool(r.get("task_not_placed")) for r in ok),
        "lift_success": _ratio(sum(bool(r.get("lift_success")) for r in executed), len(executed))
        if executed else None,
        "lift_success_lenient": _ratio(sum(bool(r.get("lift_success_lenient")) for r in executed), len(executed))
        if executed else None,
        "lift_success_2_attempts": _ratio(sum(bool(r.get("lift_success_within_2", r.get("lift_success")))
                                              for r in executed), len(executed)) if executed else None,
        "paraphrase_consistency": paraphrase_consistency(ok),
        "baselines": baseline_rates(recs),
        "n_lifts": len(executed),
        "lift_failures": failure_counts(executed) if executed else None,
        "time_median_s": round(statistics.median(totals), 4) if totals else None,
        "time_total_s": round(sum(totals), 3) if totals else None,
        "stage_median_s": {k: round(statistics.median(v), 4) for k, v in stages.items()},
        "stage_total_s": {k: round(sum(v), 3) for k, v in stages.items()},
        "decomposition_3d_share": _ratio(sum(s == "3d" for s in sources), len(sources)),
        "n_parts_mean": round(sum(n_parts) / len(n_parts), 2) if n_parts else None,
        "llm": llm_summary(llm),
    }


def llm_summary(stats: list[dict[str, Any]]) -> dict[str, Any] | None:
    """Medians over items of the LLM conversation's per-call latency and speed; None without LLM calls."""
    if not stats:
        return None

    def med(key: str) -> float | None:
        vals = [float(s[key]) for s in stats if s.get(key) is not None]
        return round(statistics.median(vals), 3) if vals else None

    calls = sum(int(s.get("calls") or 0) for s in stats)
    return {"items": len(stats), "calls": calls, "latency_per_call_s": med("latency_per_call_s"),
            "latency_per_item_s": med("latency_s"), "tokens_per_s": med("tokens_per_s"),
            "generation_tokens_per_s": med("generation_tokens_per_s"),
            "repairs": sum(int(s.get("repairs") or 0) for s in stats),
            "truncated_replies": sum(int(s.get("truncated_replies") or 0) for s in stats)}
