"""The report's headline: every split's figures beside the baselines on the same items.

For each split (dev, test, then the paper suite) and camera (top-down, then oblique) one table: the pipeline, the object name
withheld, and the trivial baselines (random, largest, most elongated, nearest the
centroid), with Part Selection (where the fingers close), strict and lenient Lift Success,
lift within two attempts, paraphrase consistency and Part Identification; the table leads
with the pipeline's margin over the best baseline, and the same margin per category and
per tag follows. The protocol section says which reasoner version ran on the test split.
"""
from __future__ import annotations

from typing import Any

BASELINE_TITLES = {"random": "random node (expected)", "largest": "largest node",
                   "most_elongated": "most elongated node", "nearest_centroid": "node nearest the centroid"}
# the upper bound that ranks the nodes by the item's accepted parts (bench/baselines.py): shown
# below the baselines, never counted as one
ORACLE_KEY, ORACLE_TITLE = "oracle", "oracle (accepted part; upper bound, not a baseline)"
SPLIT_TITLES = {"dev": "dev split (task set; knowledge and rules may be developed on it)",
                "test": "test split (held out: categories, objects and phrasings nothing was tuned on)",
                "paper": "paper suite (the 49 object-task pairs of Tables I-III)"}
CAMERA_TITLES = {"oblique": "oblique camera (scene=sim_oblique: random azimuth, elevation 30-75 degrees, "
                            "neighbours touching the object, stereo depth)"}


HEADLINE_TEXT = ("Part Sel.: both planned finger contacts lie on pixels of an accepted part. Lift (strict): "
                 "the object rose at least 5 cm and, at the end of the hold, is pinched between the thumb and "
                 "a finger whose pads press on an accepted part and on no avoided part; lenient: lifted, "
                 "still in the hand, a finger touched an accepted part at some moment. Baselines rank the "
                 "graph's nodes by a task-blind rule and use the same planner; 'object name withheld' is "
                 "the pipeline with \"an object\" in the prompt. The oracle row is an upper bound, not a "
                 "baseline: it ranks the nodes by the item's accepted parts (ground truth) and uses the same "
                 "planner and arm, so it measures perception + planning + execution when the part is right. "
                 "Paraphrase consistency: the share of tasks "
                 "whose phrasings all had their grasp on the same part.")


def split_title(key: str) -> str:
    """The heading of a metrics split key ('dev', 'dev@oblique')."""
    split, _, camera = key.partition("@")
    title = SPLIT_TITLES.get(split, split)
    return f"{title}, {CAMERA_TITLES.get(camera, camera + ' camera')}" if camera else title


def _f(x: Any, digits: int = 2) -> str:
    if x is None:
        return "n/a"
    return f"{x:.{digits}f}" if isinstance(x, float) else str(x)


def _signed(x: float | None) -> str:
    return "n/a" if x is None else f"{x:+.2f}"


def best_baseline(m: dict[str, Any], no_name: dict[str, Any] | None) -> tuple[str, float | None]:
    """(name, Part Selection) of the best baseline, the object-name-withheld row included."""
    cands = {BASELINE_TITLES.get(k, k): v.get("part_selection") for k, v in (m.get("baselines") or {}).items()
             if k != ORACLE_KEY}
    if no_name is not None:
        cands["object name withheld"] = no_name.get("part_selection")
    cands = {k: v for k, v in cands.items() if v is not None}
    if not cands:
        return "-", None
    name = max(cands, key=lambda k: cands[k])
    return name, cands[name]


def _cells(title: str, m: dict[str, Any], *, lift: bool, pipeline: bool) -> list[str]:
    cons = (m.get("paraphrase_consistency") or {}).get("share") if pipeline else None
    pid = f"{_f(m.get('part_identification'))} ({_f(m.get('part_identification_target'))})" if pipeline else "-"
    cells = [title, _f(m.get("part_selection"))]
    if lift:
        cells += [_f(m.get("lift_success")), _f(m.get("lift_success_lenient")),
                  _f(m.get("lift_success_2_attempts")) if pipeline else "-"]
    cells += [_f(cons) if pipeline else "-", pid]
    return cells


def headline_tables(metrics: dict[str, Any]) -> list[dict[str, Any]]:
    """The headline's figures per split and camera, formatted once for report.md and report.html:
    ``key``, ``title``, ``n``, ``margin`` (text), ``ours``, ``best_name``, ``best``, ``header`` and
    ``rows`` (cells as printed), ``inconsistent`` (tasks whose phrasings disagreed) and the
    ``per_category`` / ``per_tag`` breakdowns (header and rows, or None)."""
    out = []
    for split, entry in (metrics.get("splits") or {}).items():
        main = ((entry or {}).get("variants") or {}).get("main")
        if not main:
            continue
        m = main["metrics"]
        no_name = ((entry.get("variants") or {}).get("heuristic_no_obj") or {}).get("metrics")
        lift = bool(m.get("n_lifts"))
        name, best = best_baseline(m, no_name)
        margin = None if best is None or m.get("part_selection") is None else m["part_selection"] - best
        header = ["Method", "Part Sel."] + (["Lift (strict)", "Lift (lenient)", "Lift (strict, 2 attempts)"]
                                            if lift else []) + ["Paraphrase consistency", "Part ID (target)"]
        rows = [_cells(f"ShapeGrasp ({main.get('backend_title') or main.get('backend') or 'n/a'})", m,
                       lift=lift, pipeline=True)]
        if no_name is not None:
            rows.append(_cells("object name withheld", no_name, lift=lift, pipeline=True))
        for key, title in [*BASELINE_TITLES.items(), (ORACLE_KEY, ORACLE_TITLE)]:
            b = (m.get("baselines") or {}).get(key)
            if b is not None:  # a baseline whose grasps were not tried by the arm shows n/a for the lift
                rows.append(_cells(title, b, lift=lift, pipeline=False))
        cons = m.get("paraphrase_consistency") or {}
        out.append({"key": split, "title": split_title(split), "n": m["n_items"], "margin": _signed(margin),
                    "ours": _f(m.get("part_selection")), "best_name": name, "best": _f(best),
                    "header": header, "rows": rows, "inconsistent": list(cons.get("inconsistent") or []),
                    "n_tasks": cons.get("n_tasks"),
                    "per_category": breakdown_rows(entry, "per_category", "category"),
                    "per_tag": breakdown_rows(entry, "per_tag", "tag")})
    return out


def _md_table(header: list[str], rows: list[list[str]]) -> list[str]:
    return (["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
            + ["| " + " | ".join(r) + " |" for r in rows])


def headline(metrics: dict[str, Any]) -> list[str]:
    out = ["## Headline: the pipeline beside its baselines, on the same items and nodes", "", HEADLINE_TEXT, ""]
    for t in headline_tables(metrics):
        out += [f"### {t['title']}: {t['n']} runs", "",
                f"**Margin over the best baseline (Part Selection): {t['margin']}** "
                f"(ShapeGrasp {t['ours']} vs {t['best_name']} {t['best']}).", ""]
        out += _md_table(t["header"], t["rows"])
        if t["inconsistent"]:
            out += ["", f"Tasks whose phrasings disagreed ({len(t['inconsistent'])} of {t['n_tasks']}): "
                    + ", ".join(f"`{g}`" for g in t["inconsistent"])]
        out += [""]
        for what in ("category", "tag"):
            b = t[f"per_{what}"]
            if b:
                out += [f"Per {what}: ShapeGrasp's Part Selection, the best baseline's, the margin, strict Lift.",
                        ""] + _md_table(b["header"], b["rows"]) + [""]
    return out


def breakdown_rows(entry: dict[str, Any], key: str, what: str) -> dict[str, Any] | None:
    """The main variant's margin over its best baseline per category (or tag): header and rows."""
    rows = entry.get(key) or {}
    if not rows:
        return None
    out = []
    for name, m in rows.items():
        bname, best = best_baseline(m, None)
        margin = None if best is None or m.get("part_selection") is None else m["part_selection"] - best
        lift = _f(m.get("lift_success")) if m.get("n_lifts") else "-"
        out.append([name, str(m["n_items"]), _f(m.get("part_selection")), f"{_f(best)} ({bname})",
                    _signed(margin), lift])
    return {"header": [what.capitalize(), "Runs", "ShapeGrasp", "Best baseline", "Margin", "Lift (strict)"],
            "rows": out}


def protocol(metrics: dict[str, Any]) -> list[str]:
    p = metrics.get("protocol") or {}
    out = ["## Dev/test protocol", "",
           f"- test split data (categories, objects, phrasings, synonyms, builders): SHA-256 "
           f"`{p.get('test_split_sha256', 'n/a')}`", f"- log of first test-split runs: `{p.get('log')}`"]
    if not p.get("versions"):
        out.append("- the test split was not run in this report")
    for v in p.get("versions") or []:
        line = (f"- reasoner `{v['fingerprint']}`: first run on the test split {v.get('first_run_on_test') or 'n/a'}")
        if v.get("seen_before"):
            line += (" — **test split seen before this knowledge version** (it ran with "
                     + ", ".join(f"`{e}`" for e in v["earlier_versions"]) + " earlier)")
        cams = v.get("first_run_per_camera") or {}
        if len(cams) > 1 or set(cams) - {"top-down"}:
            line += " (" + ", ".join(f"{c}: {d}" for c, d in cams.items()) + ")"
        out.append(line)
    return out + [""]
