"""A two-item benchmark end to end: simulator scene, pipeline, scoring, report, resume."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _bench(*args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "shapegrasp.bench", "--no-progress", *args], cwd=REPO,
                          capture_output=True, text=True, timeout=timeout)


@pytest.mark.slow
@pytest.mark.sim
def test_two_items_end_to_end_and_resume(tmp_path):
    out = tmp_path / "bench"
    proc = _bench("--out", str(out), "--tasks", "06_hammer_01_hammer_a_nail,20_sunglasses_01_put_on")
    assert proc.returncode == 0, proc.stderr[-3000:]
    lines = (out / "results.jsonl").read_text().splitlines()
    recs = [json.loads(line) for line in lines]
    assert [r["item_id"] for r in recs] == ["06_hammer_01_hammer_a_nail", "20_sunglasses_01_put_on"]
    for r in recs:
        assert r["status"] == "ok", r.get("error")
        assert r["nodes"] and all(n["gt_part"] is not None for n in r["nodes"] if n["gt_share"] > 0)
        assert {n["gt_part"] for n in r["nodes"]} - {None} <= {"handle", "head", "arm", "ear hook", "lens",
                                                             "bridge"}
        assert r["decomposition"]["n_parts"] >= 1 and r["timings_s"]["total"] > 0
        assert isinstance(r["part_selection"], bool)
    metrics = json.loads((out / "metrics.json").read_text())
    m = metrics["variants"]["main"]["metrics"]
    assert m["n_items"] == 2 and m["n_errors"] == 0
    assert m["part_selection"] == sum(r["part_selection"] for r in recs) / 2
    report = (out / "report.md").read_text()
    assert "Table II analogue" in report and "offline" in report
    # interrupted while writing the second record: a rerun runs only that item again
    (out / "results.jsonl").write_text(lines[0] + "\n" + lines[1][: len(lines[1]) // 2])
    proc = _bench("--out", str(out), "--tasks", "06_hammer_01_hammer_a_nail,20_sunglasses_01_put_on")
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "truncated last line" in proc.stderr
    again = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert [r["item_id"] for r in again] == ["06_hammer_01_hammer_a_nail", "20_sunglasses_01_put_on"]
    assert again[0] == recs[0]  # the finished item was not run again


def test_bench_rejects_a_bad_selection_with_one_line(tmp_path):
    proc = _bench("--out", str(tmp_path / "b"), "--tasks", "toaster_01")
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == [
        "error: --tasks: no item 'toaster_01' (give 'all', item indices 0-48, item ids or object ids)"]
