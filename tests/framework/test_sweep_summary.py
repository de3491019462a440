"""A multirun ends with summary.csv and summary.md: one row per job, what it chose or why it failed."""
from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import yaml

from shapegrasp.sweep_summary import summarise, to_csv, to_markdown, write_summary

REPO = Path(__file__).resolve().parents[2]


def _job(sweep: Path, num: int, overrides: list[str], result: dict | None = None, error: dict | None = None) -> Path:
    job = sweep / str(num)
    (job / ".hydra").mkdir(parents=True)
    (job / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump(overrides))
    if result is not None:
        (job / "result.json").write_text(json.dumps(result))
    if error is not None:
        (job / "error.json").write_text(json.dumps(error))
    return job


def _result(source: str, gamma: float, n_parts: int, part: str, label: str, score: float) -> dict:
    return {"decomposition": {"source": source, "gamma": gamma, "n_parts": n_parts},
            "selected": {"id": part, "label": label, "score": score}, "reasoner_choice": {"id": part},
            "timings_s": {"total": 0.5}}


def test_rows_show_only_the_overrides_that_differ_and_say_why_a_job_failed(tmp_path):
    for num in (10, 2, 1):  # job order is numeric, not the folders' text order
        _job(tmp_path, num, ["pictures=false", f"selector.omega={num}"],
             result=_result("2d" if num < 5 else "3d", 0.15, num + 1, "rect0", "handle", 9.0))
    _job(tmp_path, 11, ["pictures=false", "selector.omega=11", "task=hand\\ over"],
         error={"error": "no part fits the gripper"})
    rows = summarise(tmp_path)
    assert [r["job"] for r in rows] == ["1", "2", "10", "11"]
    assert rows[0]["overrides"] == "selector.omega=1"        # pictures=false is the same everywhere
    assert rows[3]["overrides"] == "selector.omega=11 task=hand over"
    assert (rows[2]["decomposition"], rows[2]["parts"], rows[2]["label"]) == ("3d", 11, "handle")
    assert rows[3]["status"] == "error" and rows[3]["error"] == "no part fits the gripper"
    table = list(csv.DictReader(to_csv(rows).splitlines()))
    assert table[1]["decomposition"] == "2d" and table[3]["grasped"] == "" and table[3]["status"] == "error"
    md = to_markdown(rows)
    assert md.splitlines()[0].startswith("| job | overrides | status | decomposition")
    assert "lift" not in md.splitlines()[0]                  # a column no job filled is left out


def test_an_empty_folder_writes_nothing(tmp_path):
    assert write_summary(tmp_path) is None
    assert not (tmp_path / "summary.csv").exists()


def test_a_real_multirun_writes_its_table(tmp_path):
    sweep = tmp_path / "sweep"
    proc = subprocess.run([sys.executable, "-m", "shapegrasp", "-m", f"hydra.sweep.dir={sweep}",
                           f"cache_dir={tmp_path / 'cache'}", "pictures=false", "decomp=heuristic",
                           "selector.omega=1,10"],
                          cwd=REPO, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    rows = list(csv.DictReader((sweep / "summary.csv").read_text().splitlines()))
    assert [r["overrides"] for r in rows] == ["selector.omega=1", "selector.omega=10"]
    # the bundled hammer decomposes into 2 parts in 3D; omega=1 refuses that and falls back to 2D
    assert [r["decomposition"] for r in rows] == ["2d", "3d"]
    assert all(r["status"] == "ok" and r["grasped"] and float(r["time_s"]) > 0 for r in rows)
    assert "| selector.omega=10 | ok | 3d |" in (sweep / "summary.md").read_text()
