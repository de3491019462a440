"""A table of every job of a sweep (a Hydra multirun), written when the sweep ends.

``conf/config.yaml`` registers :class:`SweepSummary` as a Hydra callback. At the end of
``python -m shapegrasp -m ...`` it reads each job folder of the sweep (``.hydra/overrides.yaml``
and ``result.json``, or ``error.json`` for a job that failed) and writes ``summary.csv`` and
``summary.md`` into the sweep folder: the job, the overrides that differ between jobs, the
decomposition chosen (source, gamma, parts), the grasped part (id, label, score), the
reasoner's choice, the lift when an executor ran, and the run's time. Jobs run in other
processes (joblib, Slurm) write only their own folders; the table is made from the folders,
so every launcher gets one. Nothing heavy is imported: single runs pay nothing for it.
"""
from __future__ import annotations

import csv
import io
import json
import logging
from pathlib import Path
from typing import Any

from hydra.experimental.callback import Callback

log = logging.getLogger("shapegrasp")

COLUMNS = ("job", "overrides", "status", "decomposition", "gamma", "parts", "grasped", "label", "score",
           "reasoner_choice", "lift", "time_s", "error")


def _read_json(path: Path) -> dict[str, Any] | None:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def _overrides(job_dir: Path) -> list[str]:
    import yaml

    try:
        return [str(o) for o in yaml.safe_load((job_dir / ".hydra" / "overrides.yaml").read_text()) or []]
    except (OSError, yaml.YAMLError):
        return []


def job_row(job_dir: Path, varying: set[str]) -> dict[str, Any]:
    """One job's row: what it chose (or why it failed)."""
    shown = [o.replace("\\ ", " ") for o in _overrides(job_dir) if o.split("=", 1)[0] in varying]
    row: dict[str, Any] = {"job": job_dir.name, "overrides": " ".join(shown)}
    result, error = _read_json(job_dir / "result.json"), _read_json(job_dir / "error.json")
    if result is None:
        row.update(status="error" if error else "no result",
                   error=(error or {}).get("error", "") if error else "")
        return row
    dec, grasped = result.get("decomposition") or {}, result.get("selected") or {}
    choice, ex = result.get("reasoner_choice") or {}, result.get("execution") or {}
    row.update(status="ok", decomposition=dec.get("source"), gamma=dec.get("gamma"), parts=dec.get("n_parts"),
               grasped=grasped.get("id"), label=grasped.get("label"), score=grasped.get("score"),
               reasoner_choice=choice.get("id"), lift=("lifted" if ex.get("success") else "failed") if ex else "",
               time_s=(result.get("timings_s") or {}).get("total"))
    return row


def job_dirs(sweep_dir: Path) -> list[Path]:
    """The job folders of a sweep (those with Hydra's record of their overrides), in job order."""
    found = [p.parent.parent for p in Path(sweep_dir).glob("**/.hydra/overrides.yaml")]
    return sorted(found, key=lambda p: (len(p.parts), int(p.name) if p.name.isdigit() else 0, str(p)))


def summarise(sweep_dir: Path) -> list[dict[str, Any]]:
    """The rows of every job, with only the overrides whose values differ between jobs shown."""
    dirs = job_dirs(sweep_dir)
    values: dict[str, set[str]] = {}
    for d in dirs:
        for o in _overrides(d):
            key, _, value = o.partition("=")
            values.setdefault(key, set()).add(value)
    counts = {k: sum(1 for d in dirs if any(o.split("=", 1)[0] == k for o in _overrides(d))) for k in values}
    varying = {k for k, v in values.items() if len(v) > 1 or counts[k] < len(dirs)}
    return [job_row(d, varying) for d in dirs]


def to_csv(rows: list[dict[str, Any]]) -> str:
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=COLUMNS, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: ("" if row.get(k) is None else row.get(k)) for k in COLUMNS})
    return buf.getvalue()


def to_markdown(rows: list[dict[str, Any]]) -> str:
    cols = [c for c in COLUMNS if any(row.get(c) not in (None, "") for row in rows)]

    def cell(v: Any) -> str:
        return "" if v is None else str(v).replace("|", "\\|").replace("\n", " ")

    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    lines += ["| " + " | ".join(cell(row.get(c)) for c in cols) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def write_summary(sweep_dir: Path) -> tuple[Path, Path] | None:
    """Write summary.csv and summary.md into ``sweep_dir``; None when it holds no job."""
    from .atomic_io import write_atomic

    rows = summarise(Path(sweep_dir))
    if not rows:
        return None
    csv_path, md_path = Path(sweep_dir) / "summary.csv", Path(sweep_dir) / "summary.md"
    table, md = to_csv(rows), f"# Sweep {Path(sweep_dir).name}: {len(rows)} jobs\n\n" + to_markdown(rows)
    write_atomic(csv_path, lambda fh: fh.write(table))
    write_atomic(md_path, lambda fh: fh.write(md))
    return csv_path, md_path


class SweepSummary(Callback):
    """Hydra callback: the sweep's table when a multirun ends (see the module docstring)."""

    def on_multirun_end(self, config: Any, **kwargs: Any) -> None:
        sweep_dir = Path(str(config.hydra.sweep.dir))
        try:
            written = write_summary(sweep_dir)
        except OSError as exc:  # a summary must not turn a finished sweep into a failure
            log.warning("sweep summary not written: %s", exc)
            return
        if written:
            rows = summarise(sweep_dir)
            log.info("\n%s", to_markdown(rows))
            log.info("sweep summary: %s and %s", written[0], written[1])
