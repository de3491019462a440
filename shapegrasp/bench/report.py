"""metrics.json and report.md: the paper's tables (I-III) and threshold figure, ours beside theirs."""
from __future__ import annotations

from typing import Any

from .items import split_key
from .report_cameras import camera_section
from .report_failures import failure_section
from .report_headline import headline, protocol
from .report_time import PAPER_TIME_NOTE, is_offline, time_contents, time_section
from .sampling import selection_text
from .suites import THRESHOLD_OBJECTS

# The paper's baselines (real robot; Table II), shown beside our rows. The paper's figures
# for our own rows are in the experiment files (conf/experiment/*.yaml, ``variant.paper``).
PAPER: dict[str, Any] = {
    "table2_baselines": {
        "GraspGPT": {"part_selection": 0.37, "lift_success": 0.31, "time_s": 150},
        "GPT-4V": {"part_selection": 0.82, "lift_success": 0.73, "time_s": 20},
    },
    "main": {"part_identification": 0.84, "part_identification_target": 0.90, "part_selection": 0.92,
             "lift_success": 0.82, "time_s": 30},
}


def _f(x: Any, digits: int = 2) -> str:
    if x is None:
        return "n/a"
    if isinstance(x, float):
        return f"{x:.{digits}f}"
    return str(x)


def _m(metrics: dict[str, Any], name: str) -> dict[str, Any] | None:
    v = metrics.get("variants", {}).get(name)
    return v["metrics"] if v else None


def _rows(metrics: dict[str, Any], table: str) -> list[tuple[str, dict[str, Any]]]:
    """(name, variant entry) of every row of a table, run or not, in run order."""
    run = [(k, v) for k, v in metrics.get("variants", {}).items() if v.get("table") == table]
    missing = [(k, {**v, "metrics": None}) for k, v in (metrics.get("not_run") or {}).items()
               if v.get("table") == table]
    return run + missing


def _not_run(metrics: dict[str, Any], name: str, what: str | None) -> str:
    why = metrics.get("unavailable", {}).get(name)
    return f"not run: {why}" if why else f"not run{f' (needs {what})' if what else ''}"


def _run_main(metrics: dict[str, Any]) -> dict[str, Any]:
    """The main variant's entry of the last run's split and camera ({} when it has none)."""
    s = metrics.get("settings") or {}
    key = split_key(s.get("split", "paper"), s.get("camera", "top-down"))
    return (((metrics.get("splits") or {}).get(key) or {}).get("variants") or {}).get("main") or {}


def _main_backend(metrics: dict[str, Any]) -> str | None:
    return _run_main(metrics).get("backend")


def backend_of(metrics: dict[str, Any], name: str) -> str | None:
    v = metrics.get("variants", {}).get(name)
    return v.get("backend") if v else None


def _paper_cells(p: dict[str, Any]) -> str:
    if not p:
        return "-"
    return (f"{_f(p.get('part_identification'))} ({_f(p.get('part_identification_target'))}) / "
            f"{_f(p.get('part_selection'))} / {_f(p.get('lift_success'))} / {_f(p.get('time_s'))}")


def _table2(metrics: dict[str, Any]) -> list[str]:
    lines = ["| Model | Part ID (target) | Part Sel. | Lift Success | Time (s, median) | LLM: s per call / tokens/s (generating) / cut at budget | "
             "Paper: Part ID (target) / Sel. / Success / Time |",
             "|---|---|---|---|---|---|---|"]
    main = metrics.get("variants", {}).get("main")
    rows = ([("main", {**main, "title": f"ShapeGrasp, main run (`{main.get('backend') or 'n/a'}`)",
                       "paper": PAPER["main"]})] if main else []) + _rows(metrics, "table2")
    for name, v in rows:
        m = v.get("metrics")
        if m is None:
            lines.append(f"| {v.get('title', name)} | {_not_run(metrics, name, v.get('needs'))} | | | | | "
                         f"{_paper_cells(v.get('paper') or {})} |")
            continue
        lines.append(f"| {v.get('title', name)} | {_f(m['part_identification'])} ({_f(m['part_identification_target'])}) | "
                     f"{_f(m['part_selection'])} | {_lift(m)} | {_f(m['time_median_s'])} | "
                     f"{'no LLM (offline reasoner)' if is_offline(v) else _llm_cells(m.get('llm'))} | "
                     f"{_paper_cells(v.get('paper') or {})} |")
    if main:
        lines += ["", f"Time: {time_contents(main)}. The paper's column ({PAPER['main']['time_s']} s for ShapeGrasp): "
                  f"{PAPER_TIME_NOTE}."]
    base = "; ".join(f"{b}: Part Sel. {_f(p['part_selection'])}, Lift {_f(p['lift_success'])}, {p['time_s']} s"
                     for b, p in PAPER["table2_baselines"].items())
    lines += ["", f"The paper's own baselines, not reproduced here (no rows): {base}."]
    return lines


def _llm_cells(llm: dict[str, Any] | None) -> str:
    if not llm:
        return "no LLM calls"
    return (f"{_f(llm.get('latency_per_call_s'))} / {_f(llm.get('tokens_per_s'), 1)} "
            f"({_f(llm.get('generation_tokens_per_s'), 1)}) / {llm.get('truncated_replies', 0)} of {llm.get('calls', 0)}")


def _lift(m: dict[str, Any]) -> str:
    return _f(m["lift_success"]) if m.get("n_lifts") else "not run (no executor)"


def _selection_rows(metrics: dict[str, Any], table: str, what: str) -> list[str]:
    out = []
    for name, v in _rows(metrics, table):
        m = v.get("metrics")
        ours = _f(m["part_selection"]) if m else _not_run(metrics, name, v.get("needs") or what)
        out.append(f"| {v.get('title', name)} | {ours} | {_f((v.get('paper') or {}).get('part_selection'))} |")
    return out


def render_report(metrics: dict[str, Any]) -> str:
    """report.md from the metrics dict (see ``build_metrics`` in the CLI)."""
    s = metrics.get("settings", {})
    main = _m(metrics, "main")
    out = ["# ShapeGrasp benchmark (simulation)", "",
           f"- last run: split `{s.get('split', 'paper')}`, camera `{s.get('camera', 'top-down')}`, suite "
           f"`{s.get('suite')}`, {s.get('n_items')} runs ({s.get('phrasings', 'all')} phrasings), "
           f"seed {s.get('seed')}, segmenter `{s.get('segmenter')}`, executor "
           f"{'jaco_sim (lift attempted)' if s.get('executor') else 'off'}",
           f"- items: {selection_text(s)}",
           f"- pipeline overrides: `{' '.join(s.get('overrides') or []) or '(defaults)'}`",
           f"- main variant's reasoner backend: `{_main_backend(metrics) or 'n/a'}`", "",
           "Read these numbers as what they are: simulated objects built from labelled primitive "
           "parts, rendered by SAPIEN (top-down, or obliquely among neighbour objects with `--camera "
           "oblique`), scored against the simulator's exact part labels. "
           "The paper's numbers are from a real Kinova Jaco with an Oak-D SR camera and GPT-4; no "
           "parameter was tuned per item here.", ""]


    out += headline(metrics) + camera_section(metrics) + failure_section(metrics) + protocol(metrics)
    if not metrics.get("variants"):
        run_main = _run_main(metrics)
        if run_main.get("metrics"):
            out += time_section(run_main, PAPER["main"]["time_s"]) + [""]
        return "\n".join(out + _errors(metrics)) + "\n"
    out += ["## Table II analogue: main results (paper suite)", ""] + _table2(metrics) + [""]
    out += ["Part ID: the node's label names the ground-truth part covering most of its pixels "
            "(synonyms table), over all nodes (over nodes on target parts). Part Sel.: both planned "
            "finger contacts lie on an accepted part. Lift Success: strict (see the headline). Failed "
            "items count as failures.", ""]
    main_sel = _f(main["part_selection"]) if main else "not run"
    out += ["## Table I analogue: decomposition variants (Part Selection)", "",
            "| Variant | Ours | Paper (GPT-4) |", "|---|---|---|",
            *_selection_rows(metrics, "table1", "--suite variants"),
            f"| This configuration (main run) | {main_sel} | - |", ""]
    out += ["## Table III analogue: reasoning ablations (Part Selection)", "",
            "| Reasoning stages | Ours | Paper (GPT-4) |", "|---|---|---|",
            *_selection_rows(metrics, "table3", "--suite ablation"),
            f"| both (main run) | {main_sel} | {_f(PAPER['main']['part_selection'])} |"]
    for caveat in metrics.get("caveats") or []:
        out += ["", f"Note: {caveat}"]
    out += [""]
    out += _threshold_section(metrics)
    if main:
        out += time_section(metrics["variants"]["main"], PAPER["main"]["time_s"])
        out += ["", f"3D decomposition chosen for {_f(main['decomposition_3d_share'])} of items; "
                f"mean {_f(main['n_parts_mean'])} parts.", ""]
    out += _errors(metrics)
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


def _errors(metrics: dict[str, Any]) -> list[str]:
    out = []
    for name, v in metrics.get("variants", {}).items():
        for item, err in (v["metrics"].get("errors") or {}).items():
            out.append(f"- `{name}` / `{item}`: {err}")
    for name, why in (metrics.get("unavailable") or {}).items():
        out.append(f"- `{name}`: not run: {why}")
    return (["## Failed items", ""] + out + [""]) if out else []
