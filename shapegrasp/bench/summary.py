"""Turn the result log into metrics.json, report.md and the threshold plot."""
from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from shapegrasp.atomic_io import write_json_atomic

from .aggregate import aggregate
from .items import base_item_id, split_key
from .protocol import protocol_status
from .report import PAPER, render_report
from .results_store import ResultsLog
from .suites import THRESHOLD_OBJECTS, Variant, experiments

__all__ = ["split_key", "write_outputs"]


def _gamma_of(name: str) -> tuple[str, float] | None:
    m = re.fullmatch(r"gamma_(2d|3d)_([0-9.]+)", name)
    return (m.group(1), float(m.group(2))) if m else None


def threshold_series(log: ResultsLog, executor: bool) -> dict[str, Any]:
    """Per decomposer and object: [{gamma, n_parts, success}] sorted by gamma."""
    out: dict[str, Any] = {"success_metric": "Lift Success" if executor else "Part Selection"}
    for rec in log:
        g = _gamma_of(str(rec.get("variant", "")))
        if g is None:
            continue
        d, gamma = g
        n_parts = (rec.get("decomposition") or {}).get("n_parts") if rec.get("status") == "ok" else None
        hit = rec.get("lift_success") if executor else rec.get("part_selection")
        out.setdefault(d, {}).setdefault(rec["object_id"], []).append(
            {"gamma": gamma, "n_parts": n_parts, "success": bool(hit) and (n_parts or 0) >= 2})
    for d in ("2d", "3d"):
        for series in (out.get(d) or {}).values():
            series.sort(key=lambda p: p["gamma"])
    return out if any(k in out for k in ("2d", "3d")) else {}


def plot_threshold(series: dict[str, Any], path: Path) -> None:
    """Number of parts and success vs gamma; 2D top row, 3D bottom row."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    for row, d in enumerate(("2d", "3d")):
        for obj in THRESHOLD_OBJECTS:
            pts = (series.get(d) or {}).get(obj) or []
            g = [p["gamma"] for p in pts]
            axes[row][0].plot(g, [p["n_parts"] if p["n_parts"] is not None else float("nan") for p in pts],
                              marker="o", label=obj)
            axes[row][1].plot(g, [1.0 if p["success"] else 0.0 for p in pts], marker="o",
                              drawstyle="steps-mid", label=obj)
        axes[row][0].set_ylabel(f"{d.upper()}: number of parts")
        axes[row][1].set_ylabel(f"{d.upper()}: {series.get('success_metric', 'success')}")
        axes[row][1].set_ylim(-0.1, 1.1)
        for ax in axes[row]:
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
    for ax in axes[1]:
        ax.set_xlabel("CoACD threshold gamma")
    fig.suptitle("Threshold analysis: complex (sunglasses) vs simple (screwdriver)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def per_key(records: list[dict[str, Any]], key: str) -> dict[str, Any]:
    """Aggregates per value of ``key`` (a string field, or a list field such as ``tags``)."""
    groups: dict[str, list[dict[str, Any]]] = {}
    for r in records:
        values = r.get(key)
        for v in (values if isinstance(values, list) else [values if values is not None else "?"]):
            groups.setdefault(str(v), []).append(r)
    return {k: aggregate(rs) for k, rs in sorted(groups.items())}


SPLIT_ORDER = ("dev", "test", "paper")
CAMERA_ORDER = ("top-down", "oblique")


def record_camera(record: dict[str, Any]) -> str:
    return str(record.get("camera") or "top-down")


def _variant_entry(name: str, recs: list[dict[str, Any]], v: Variant | None) -> dict[str, Any]:
    backends = sorted({str(r.get("backend")) for r in recs if r.get("backend")})
    titles = sorted({str(c.get("title")) for r in recs for c in (r.get("components") or {}).values()
                     if isinstance(c, dict) and c.get("title")})
    return {"overrides": v.overrides if v else recs[0].get("variant_overrides", []),
            "table": v.table if v else "", "title": v.title if v else name,
            "paper": dict(v.paper) if v else {}, "needs": v.needs if v else None,
            "backend": ", ".join(backends) or None, "backend_title": ", ".join(titles) or None,
            "metrics": aggregate(recs)}


def build_metrics(log: ResultsLog, variants: list[Variant], unavailable: dict[str, str],
                  settings: dict[str, Any]) -> dict[str, Any]:
    """metrics.json's content: per split (paper, dev, test) and camera (key ``split_key``),
    every variant's aggregate, the main variant per category and per tag; the two cameras
    side by side on their common items; the threshold series; the test-split protocol."""

    out: dict[str, Any] = {"settings": settings, "splits": {}, "variants": {}, "unavailable": dict(unavailable),
                           "paper": PAPER, "not_run": {}}
    known = {v.name: v for v in [*experiments().values(), *variants]}
    records = list(log)
    present = {(r.get("split", "paper"), record_camera(r)) for r in records}
    for split, camera in [(sp, cam) for sp in SPLIT_ORDER for cam in CAMERA_ORDER if (sp, cam) in present]:
        recs = [r for r in records if r.get("split", "paper") == split and record_camera(r) == camera]
        names = list(dict.fromkeys([v.name for v in variants] + [str(r.get("variant")) for r in recs]))
        entry: dict[str, Any] = {"variants": {}}
        for name in names:
            vr = [r for r in recs if r.get("variant") == name]
            if vr and _gamma_of(name) is None:
                entry["variants"][name] = _variant_entry(name, vr, known.get(name))
        main = [r for r in recs if r.get("variant") == "main"]
        if main:
            entry["per_category"] = per_key(main, "category")
            entry["per_tag"] = per_key(main, "tags") if split != "paper" else {}
        out["splits"][split_key(split, camera)] = entry
    out["cameras"] = camera_comparison(records)
    out["variants"] = (out["splits"].get("paper") or {}).get("variants", {})
    if "paper" in out["splits"] and "per_category" in out["splits"]["paper"]:
        out["per_category"] = out["splits"]["paper"]["per_category"]
    for v in variants:  # rows that did not run still show in the report, with why
        if v.name not in out["variants"] and v.table in ("table1", "table2", "table3"):
            out["not_run"][v.name] = {"table": v.table, "title": v.title, "paper": dict(v.paper),
                                      "needs": v.needs}
    out["caveats"] = sorted({c.get("caveat") for r in records for c in (r.get("components") or {}).values()
                             if isinstance(c, dict) and c.get("caveat")})
    out["threshold"] = threshold_series(log, bool(settings.get("executor")))
    out["protocol"] = protocol_status(records, settings.get("test_log"))
    return out


def camera_comparison(records: list[dict[str, Any]]) -> dict[str, Any]:
    """Per split run with both cameras: each camera's aggregates of every variant over the items
    both cameras ran (matched by the item id without its camera suffix)."""

    out: dict[str, Any] = {}
    for split in SPLIT_ORDER:
        by_cam = {cam: [r for r in records if r.get("split", "paper") == split and record_camera(r) == cam
                        and _gamma_of(str(r.get("variant", ""))) is None] for cam in CAMERA_ORDER}
        if not all(by_cam.values()):
            continue
        keys = {cam: {(r.get("variant"), base_item_id(str(r.get("item_id")))) for r in rs} for cam, rs in by_cam.items()}
        common = set.intersection(*keys.values())
        if not common:
            continue
        entry: dict[str, Any] = {"n_common": {}, "only": {cam: len(k - common) for cam, k in keys.items()},
                                 "variants": {}}
        for name in dict.fromkeys(v for v, _ in sorted(common)):
            entry["variants"][name] = {
                cam: aggregate([r for r in rs if (r.get("variant"), base_item_id(str(r.get("item_id")))) in common
                                and r.get("variant") == name]) for cam, rs in by_cam.items()}
            entry["n_common"][name] = sum(1 for v, _ in common if v == name)
        entry["views"] = view_summary([r for r in by_cam["oblique"] if r.get("variant") == "main"
                                       and ("main", base_item_id(str(r.get("item_id")))) in common])
        out[split] = entry
    return out


def view_summary(records: list[dict[str, Any]]) -> dict[str, Any]:
    """The oblique views of the records (``record["view"]``): elevation range and median, neighbours."""
    import statistics

    views = [r["view"] for r in records if isinstance(r.get("view"), dict)]
    elev = [float(v["elevation_deg"]) for v in views if v.get("elevation_deg") is not None]
    if not views:
        return {"n": 0}
    return {"n": len(views), "elevation_min": min(elev, default=None), "elevation_max": max(elev, default=None),
            "elevation_median": statistics.median(elev) if elev else None,
            "clutter_mean": sum(len(v.get("clutter") or []) for v in views) / len(views)}


def write_outputs(out_dir: Path, log: ResultsLog, variants: list[Variant],
                  unavailable: dict[str, str], settings: dict[str, Any]) -> dict[str, Any]:
    """Write metrics.json, report.md, report.html and (when the threshold suite ran) threshold.png."""
    from .html_report import write_html

    metrics = build_metrics(log, variants, unavailable, settings)
    if metrics["threshold"]:
        plot_threshold(metrics["threshold"], out_dir / "threshold.png")
    write_json_atomic(out_dir / "metrics.json", metrics)
    (out_dir / "report.md").write_text(render_report(metrics), encoding="utf-8")
    write_html(out_dir, list(log), metrics)
    return metrics
