"""The report's camera section: top-down and oblique side by side, per split, on the same items.

For each split run with both cameras (``--camera top-down`` and ``--camera oblique`` into one
output folder), one table over the items both cameras ran: the pipeline, the object name
withheld (when run), the task-blind baselines and the oracle upper bound, each with Part Selection, strict and
lenient Lift Success per camera; then time per frame, the selector's 2D/3D choice and the
views the oblique camera had (``metrics["cameras"]``, see ``summary.camera_comparison``).
"""
from __future__ import annotations

from typing import Any

from .report_headline import BASELINE_TITLES, ORACLE_KEY, ORACLE_TITLE, SPLIT_TITLES

CAMS = ("top-down", "oblique")


def _f(x: Any, digits: int = 2) -> str:
    if x is None:
        return "n/a"
    return f"{x:.{digits}f}" if isinstance(x, float) else str(x)


def _pair(ms: dict[str, dict[str, Any] | None], key: str, digits: int = 2) -> list[str]:
    return [_f((ms.get(c) or {}).get(key), digits) for c in CAMS]


def camera_section(metrics: dict[str, Any]) -> list[str]:
    cams = metrics.get("cameras") or {}
    if not cams:
        return []
    out = ["## Top-down vs oblique camera", "",
           ("The same items seen by the overhead camera (`scene=sim`) and by the oblique one "
            "(`scene=sim_oblique`: the camera on a sphere around the object, random azimuth, elevation "
            "drawn in 30-75 degrees per object, two neighbour objects touching it, stereo depth). Only "
            "the items both cameras ran are counted here; each camera's full figures are in the headline."), ""]
    for split, entry in cams.items():
        variants = entry.get("variants") or {}
        main = variants.get("main")
        if not main:
            continue
        n = (entry.get("n_common") or {}).get("main")
        only = entry.get("only") or {}
        out += [f"### {SPLIT_TITLES.get(split, split)}: {n} items seen by both cameras", ""]
        if any(only.values()):
            out += ["Left out (run by one camera only): " + ", ".join(f"{c} {k}" for c, k in only.items()) + ".", ""]
        lift = any((main.get(c) or {}).get("n_lifts") for c in CAMS)
        head = "| Method | Part Sel. top-down | Part Sel. oblique |"
        if lift:
            head += " Lift strict top-down | Lift strict oblique | Lift lenient top-down | Lift lenient oblique |"
        out += [head, "|" + "---|" * (head.count("|") - 1)]
        rows = [("ShapeGrasp", main)]
        if variants.get("heuristic_no_obj"):
            rows.append(("object name withheld", variants["heuristic_no_obj"]))
        for key, title in [*BASELINE_TITLES.items(), (ORACLE_KEY, ORACLE_TITLE)]:
            per_cam = {c: ((main.get(c) or {}).get("baselines") or {}).get(key) for c in CAMS}
            if any(per_cam.values()):
                rows.append((title, per_cam))
        for title, ms in rows:
            cells = [title, *_pair(ms, "part_selection")]
            if lift:
                cells += [*_pair(ms, "lift_success"), *_pair(ms, "lift_success_lenient")]
            out.append("| " + " | ".join(cells) + " |")
        td, ob = _pair(main, "time_median_s", 3), _pair(main, "decomposition_3d_share")
        errs = _pair(main, "n_errors")
        parts = _pair(main, "n_parts_mean")
        out += ["", ("Time per frame (median over the items of the summed stage times, scene render to lift, s): "
                     f"top-down {td[0]}, oblique {td[1]}. The selector chose the 3D decomposition for {ob[0]} "
                     f"(top-down) and {ob[1]} (oblique) of the items (2D for the rest); mean parts {parts[0]} / "
                     f"{parts[1]}; failed items {errs[0]} / {errs[1]}.")]
        view = entry.get("views") or {}
        if view.get("n"):
            out += ["", (f"Oblique views: elevation {_f(view.get('elevation_min'), 1)}-"
                         f"{_f(view.get('elevation_max'), 1)} degrees (median {_f(view.get('elevation_median'), 1)}), "
                         f"{_f(view.get('clutter_mean'), 1)} neighbours per scene on average, over {view['n']} scenes.")]
        out.append("")
    return out
