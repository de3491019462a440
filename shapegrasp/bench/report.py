"""metrics.json and report.md: the paper's tables (I-III) and threshold figure, ours beside theirs."""
from __future__ import annotations

from typing import Any

from .suites import BACKENDS, THRESHOLD_OBJECTS

# The paper's numbers (real robot, GPT-4 unless said; Tables I-III of the paper).
PAPER: dict[str, Any] = {
    "table1": {"2d_only": 0.86, "3d_only": 0.73, "heuristic_no_obj": 0.51, "heuristic": 0.92},
    "table2": {
        "GraspGPT": {"part_identification": None, "part_identification_target": None,
                     "part_selection": 0.37, "lift_success": 0.31, "time_s": 150},
        "GPT-4V": {"part_identification": None, "part_identification_target": None,
                   "part_selection": 0.82, "lift_success": 0.73, "time_s": 20},
        "starling": {"part_identification": 0.54, "part_identification_target": 0.63,
                     "part_selection": 0.65, "lift_success": 0.57, "time_s": 25},
        "gpt4": {"part_identification": 0.84, "part_identification_target": 0.90,
                 "part_selection": 0.92, "lift_success": 0.82, "time_s": 30},
    },
    "table3": {"ablation_neither": 0.43, "ablation_task_only": 0.57,
               "ablation_part_id_only": 0.84, "heuristic": 0.92},
}

BACKEND_TITLES = {"offline": "offline (rule-based, no LLM)", "gpt4": "GPT-4", "starling": "Starling-LM-7B"}


def _f(x: Any, digits: int = 2) -> str:
    if x is None:
        return "n/a"
    if isinstance(x, float):
        return f"{x:.{digits}f}"
    return str(x)


def _m(metrics: dict[str, Any], name: str) -> dict[str, Any] | None:
    v = metrics.get("variants", {}).get(name)
    return v["metrics"] if v else None


def _not_run(metrics: dict[str, Any], name: str, what: str) -> str:
    why = metrics.get("unavailable", {}).get(name)
    return f"not run: {why}" if why else f"not run (needs {what})"


def backend_of(metrics: dict[str, Any], name: str) -> str | None:
    v = metrics.get("variants", {}).get(name)
    return v.get("backend") if v else None


def _table2(metrics: dict[str, Any]) -> list[str]:
    lines = ["| Model | Part ID (target) | Part Sel. | Lift Success | Time (s, median) | Paper: Part ID (target) / Sel. / Success / Time |",
             "|---|---|---|---|---|---|"]
    for base in ("GraspGPT", "GPT-4V"):
        p = PAPER["table2"][base]
        lines.append(f"| {base} (paper baseline) | not reproduced | not reproduced | not reproduced | - | "
                     f"N/A / {_f(p['part_selection'])} / {_f(p['lift_success'])} / {p['time_s']} |")
    rows: dict[str, tuple[str, dict[str, Any]]] = {}
    for name, v in metrics.get("variants", {}).items():
        if name == "main" or name.startswith("backend_"):
            key = name[len("backend_"):] if name.startswith("backend_") else _backend_key(v.get("backend"))
            rows.setdefault(key, (name, v["metrics"]))
    for key in list(BACKENDS) + sorted(k for k in rows if k not in BACKENDS):
        paper = PAPER["table2"].get(key)
        ptxt = (f"{_f(paper['part_identification'])} ({_f(paper['part_identification_target'])}) / "
                f"{_f(paper['part_selection'])} / {_f(paper['lift_success'])} / {paper['time_s']}"
                if paper else "-")
        title = f"ShapeGrasp ({BACKEND_TITLES.get(key, key)})"
        if key in rows:
            name, m = rows[key]
            lines.append(f"| {title} | {_f(m['part_identification'])} ({_f(m['part_identification_target'])}) | "
                         f"{_f(m['part_selection'])} | {_lift(m)} | {_f(m['time_median_s'])} | {ptxt} |")
        else:
            reason = _not_run(metrics, f"backend_{key}", BACKENDS.get(key, key))
            lines.append(f"| {title} | {reason} | | | | {ptxt} |")
    return lines


def _backend_key(backend: str | None) -> str:
    b = (backend or "").lower()
    if b in ("", "offline"):
        return "offline"
    if "gpt-4" in b or "gpt4" in b:
        return "gpt4"
    if "starling" in b:
        return "starling"
    return b


def _lift(m: dict[str, Any]) -> str:
    return _f(m["lift_success"]) if m.get("n_lifts") else "not run (no executor)"


def _row(metrics: dict[str, Any], name: str, title: str, paper: float | None, what: str) -> str:
    m = _m(metrics, name)
    if m is None:
        return f"| {title} | {_not_run(metrics, name, what)} | {_f(paper)} |"
    return f"| {title} | {_f(m['part_selection'])} | {_f(paper)} |"


def render_report(metrics: dict[str, Any]) -> str:
    """report.md from the metrics dict (see ``build_metrics`` in the CLI)."""
    s = metrics.get("settings", {})
    main = _m(metrics, "main")
    out = ["# ShapeGrasp benchmark (simulation)", "",
           f"- items: {s.get('n_items')} object-task pairs, seed {s.get('seed')}, segmenter "
           f"`{s.get('segmenter')}`, executor {'jaco_sim (lift attempted)' if s.get('executor') else 'off'}",
           f"- pipeline overrides: `{' '.join(s.get('overrides') or []) or '(defaults)'}`",
           f"- main variant's reasoner backend: `{backend_of(metrics, 'main') or 'n/a'}`", "",
           "Read these numbers as what they are: simulated objects built from labelled primitive "
           "parts, rendered top-down by SAPIEN, scored against the simulator's exact part labels. "
           "The `offline` backend is a rule-based stand-in for the LLM (keyword and geometry "
           "rules, no language model); its numbers measure the pipeline around the LLM, not an "
           "LLM's reasoning. The paper's numbers are from a real Kinova Jaco with an Oak-D SR "
           "camera and GPT-4; no parameter was tuned per item here.", ""]
    out += ["## Table II analogue: main results", ""] + _table2(metrics) + [""]
    out += ["Part ID: the node's label names the ground-truth part covering most of its pixels "
            "(synonyms table), over all nodes (over nodes on target parts). Part Sel.: the grasped "
            "node lies on an accepted part. Lift Success: the simulated arm lifted the object and "
            "a finger touched an accepted part. Failed items count as failures.", ""]
    out += ["## Table I analogue: decomposition variants (Part Selection)", "",
            "| Variant | Ours | Paper (GPT-4) |", "|---|---|---|",
            _row(metrics, "2d_only", "2D only (`decomp=2d`)", PAPER["table1"]["2d_only"], "--suite variants"),
            _row(metrics, "3d_only", "3D only (`decomp=3d`)", PAPER["table1"]["3d_only"], "--suite variants"),
            _row(metrics, "heuristic_no_obj", "Heuristic, no object name", PAPER["table1"]["heuristic_no_obj"],
                 "--suite variants"),
            _row(metrics, "main", "Heuristic", PAPER["table1"]["heuristic"], "--suite main"), ""]
    out += ["## Table III analogue: reasoning ablations (Part Selection)", "",
            "| Task reasoning | Part identification | Ours | Paper (GPT-4) |", "|---|---|---|---|"]
    for name, tr, pi in (("ablation_neither", "", ""), ("ablation_task_only", "yes", ""),
                         ("ablation_part_id_only", "", "yes"), ("main", "yes", "yes")):
        m = _m(metrics, name)
        ours = _f(m["part_selection"]) if m else _not_run(metrics, name, "--suite ablation")
        paper = PAPER["table3"].get(name, PAPER["table3"]["heuristic"])
        out.append(f"| {tr} | {pi} | {ours} | {_f(paper)} |")
    if _backend_key(backend_of(metrics, "main")) == "offline" and _m(metrics, "ablation_neither"):
        out += ["", "With the `offline` backend these rows can only differ through the conversation: "
                "its scores come from its knowledge and the graph, not from its own free-form "
                "reasoning, so skipping a reasoning stage changes what is asked, not what it "
                "concludes. The ablation measures an LLM's use of its reasoning: run it with one, e.g. "
                "`python -m shapegrasp.bench --suite ablation llm=gpt4`."]
    out += [""]
    out += _threshold_section(metrics)
    if main:
        out += ["## Time (main variant)", "",
                f"Median per item {_f(main['time_median_s'], 3)} s; all items {_f(main['time_total_s'], 1)} s "
                f"(sum of stage times; wall clock in `results.jsonl`).", "",
                "| Stage | Median (s) | Total (s) |", "|---|---|---|"]
        for k, v in main["stage_median_s"].items():
            out.append(f"| {k} | {v:.4f} | {main['stage_total_s'][k]:.2f} |")
        out += ["", f"3D decomposition chosen for {_f(main['decomposition_3d_share'])} of items; "
                f"mean {_f(main['n_parts_mean'])} parts.", ""]
    out += _per_category(metrics) + _errors(metrics)
    return "\n".join(out) + "\n"


def _threshold_section(metrics: dict[str, Any]) -> list[str]:
    th = metrics.get("threshold") or {}
    if not th:
        return ["## Threshold analysis", "", "not run (`--suite threshold` or `--suite paper`)", ""]
    out = ["## Threshold analysis (paper Fig. 6)", "",
           f"Fixed gamma (no search) on {', '.join(THRESHOLD_OBJECTS)}; success = "
           f"{th.get('success_metric', '?')}, counted as failure when the object stays one part.", "",
           "![threshold](threshold.png)", "",
           "| Decomposer | Object | gamma: parts / success |", "|---|---|---|"]
    for d in ("2d", "3d"):
        for obj, series in (th.get(d) or {}).items():
            cells = ", ".join(f"{p['gamma']:.2f}: {p['n_parts'] if p['n_parts'] is not None else 'err'}/"
                              f"{'y' if p['success'] else 'n'}" for p in series)
            out.append(f"| {d.upper()} | {obj} | {cells} |")
    return out + [""]


def _per_category(metrics: dict[str, Any]) -> list[str]:
    cats = metrics.get("per_category") or {}
    if not cats:
        return []
    out = ["## Per category (main variant)", "", "| Category | Items | Part Sel. | Lift Success |",
           "|---|---|---|---|"]
    for c, m in cats.items():
        out.append(f"| {c} | {m['n_items']} | {_f(m['part_selection'])} | {_lift(m)} |")
    return out + [""]


def _errors(metrics: dict[str, Any]) -> list[str]:
    out = []
    for name, v in metrics.get("variants", {}).items():
        for item, err in (v["metrics"].get("errors") or {}).items():
            out.append(f"- `{name}` / `{item}`: {err}")
    for name, why in (metrics.get("unavailable") or {}).items():
        out.append(f"- `{name}`: not run: {why}")
    return (["## Failed items", ""] + out + [""]) if out else []
