"""What the report's times contain: the stages the records timed, and whether an LLM was called.

A record's ``timings_s`` holds one entry per pipeline stage that ran (scene render, segmenter,
..., planner, executor when the lift was tried) and their sum (``total``); the report's times
are over those, so they say which stages they sum and whether the reasoner called a language
model (the offline reasoner calls none). The paper's times are theirs: a real robot and a GPT-4
call per reasoning step.
"""
from __future__ import annotations

from typing import Any

STAGE_NAMES = {"scene": "scene render", "segmenter": "segmentation", "pointcloud": "point cloud",
               "decomposer_2d": "2D decomposition", "decomposer_3d": "3D decomposition (CoACD)",
               "selector": "2D/3D choice", "graph": "shape graph", "reasoner": "part reasoning",
               "planner": "grasp planning", "executor": "lift (simulated Jaco)"}
PAPER_TIME_NOTE = ("the paper's times are theirs: a real Kinova Jaco and a GPT-4 call per reasoning step "
                   "(GraspGPT and GPT-4V likewise with their models), not comparable to a run without "
                   "those calls")


def is_offline(entry: dict[str, Any]) -> bool:
    """Whether a variant's reasoner called no language model (the offline rule-based reasoner)."""
    backend = str(entry.get("backend") or "")
    return backend == "offline" or "no LLM" in str(entry.get("backend_title") or "")


def llm_part(entry: dict[str, Any]) -> str:
    m = entry.get("metrics") or {}
    llm = m.get("llm") or {}
    if is_offline(entry):
        return "no LLM call (offline rule-based reasoner)"
    if not llm:
        return "no LLM call recorded"
    per_item = llm["calls"] / max(1, llm.get("items") or 1)
    return (f"with {per_item:.1f} LLM calls per item (`{entry.get('backend') or 'n/a'}`, median "
            f"{llm.get('latency_per_call_s')} s per call)")


def time_contents(entry: dict[str, Any]) -> str:
    """'per item: render + ... + grasp planning, no LLM call (offline rule-based reasoner)' for a
    variant entry of metrics.json, from the stages its records timed."""
    stages = list((entry.get("metrics") or {}).get("stage_median_s") or {})
    if not stages:
        return "no item finished"
    names = " + ".join(STAGE_NAMES.get(k, k) for k in stages)
    return f"per item: {names} (sum of stage times), {llm_part(entry)}"


def time_section(entry: dict[str, Any], paper_time_s: Any) -> list[str]:
    """report.md's time section for the main variant (``paper_time_s``: the paper's per item)."""
    main = entry["metrics"]
    out = ["## Time (main variant)", "",
           f"What each time contains: {time_contents(entry)}; wall clock per item in `results.jsonl` "
           f"(`wall_s`, adds config and pictures).", "",
           f"Median per item {_f(main['time_median_s'], 3)} s; all items {_f(main['time_total_s'], 1)} s "
           f"(the paper: {paper_time_s} s per item; {PAPER_TIME_NOTE}).", "",
           "| Stage | What | Median (s) | Total (s) |", "|---|---|---|---|"]
    for k, v in main["stage_median_s"].items():
        out.append(f"| {k} | {STAGE_NAMES.get(k, k)} | {v:.4f} | {main['stage_total_s'][k]:.2f} |")
    return out



def _f(x: Any, digits: int = 2) -> str:
    if x is None:
        return "n/a"
    return f"{x:.{digits}f}" if isinstance(x, float) else str(x)
