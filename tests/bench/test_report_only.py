"""`--report-only` rewrites the report of the run already in --out: its header keeps that run's
split, camera and settings, not the command line's defaults."""
from __future__ import annotations

import json

from shapegrasp.bench.cli import main


def test_report_only_describes_the_last_run_not_the_defaults(tmp_path, capsys):
    out = tmp_path / "bench"
    assert main(["--split", "dev", "--first", "2", "--suite", "main", "--no-baselines", "--no-progress",
                 "--out", str(out)]) == 0
    header = (out / "report.md").read_text(encoding="utf-8").splitlines()[2]
    assert "split `dev`" in header, header
    capsys.readouterr()
    assert main(["--report-only", "--out", str(out)]) == 0
    assert (out / "report.md").read_text(encoding="utf-8").splitlines()[2] == header
    settings = json.loads((out / "metrics.json").read_text(encoding="utf-8"))["settings"]
    assert settings["split"] == "dev" and settings["first"] == 2
    assert capsys.readouterr().out.startswith("dev main: part selection")


def test_report_only_without_an_earlier_metrics_file_uses_the_command_line(tmp_path):
    from shapegrasp.bench.cli import last_run_settings

    assert last_run_settings(tmp_path) == {}
    (tmp_path / "metrics.json").write_text("{not json", encoding="utf-8")
    assert last_run_settings(tmp_path) == {}
