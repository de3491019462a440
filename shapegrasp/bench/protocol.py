"""The dev/test protocol: which reasoner knowledge ran on the test split, and since when.

Nothing is tuned on the test split. To keep that checkable, the first time the test split
runs with a given reasoner fingerprint (the offline reasoner's knowledge-file SHA-256, or the
model string of an LLM backend), a given test split (its data files' SHA-256) and a given
camera (``top-down``, ``oblique``: entries without one are top-down), the date is appended to a log that lives with the repository (``docs/benchmark/test_split_log.json``,
``--test-log`` to choose another). The report prints the fingerprint and that date, and says
"test split seen before this knowledge version" when the test split had already run with an
earlier version: the knowledge may then have been edited after its test results were seen.
"""
from __future__ import annotations

import datetime as dt
import json
from pathlib import Path
from typing import Any

from shapegrasp.atomic_io import write_json_atomic


def default_log_path(out_dir: Path) -> Path:
    """The repository's docs/benchmark/test_split_log.json, or ``out_dir``'s when not in a checkout."""
    from shapegrasp.conf_dir import CONF_DIR

    docs = CONF_DIR.parent / "docs" / "benchmark"
    return docs / "test_split_log.json" if docs.is_dir() else Path(out_dir) / "test_split_log.json"


def fingerprint(record: dict[str, Any]) -> str | None:
    """The reasoner's fingerprint in a record: the knowledge hash, else the LLM's model string."""
    llm = (record.get("components") or {}).get("llm") or {}
    if llm.get("knowledge_sha256"):
        return f"knowledge:{llm['knowledge_sha256']}"
    return f"model:{llm['model']}" if llm.get("model") else None


def _read(path: Path) -> list[dict[str, Any]]:
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return []
    return [e for e in data if isinstance(e, dict)] if isinstance(data, list) else []


def record_test_run(path: Path, records: list[dict[str, Any]], today: str | None = None) -> None:
    """Append (fingerprint, test split hash, camera, date) for every triple of the test-split
    records not yet logged."""
    from shapegrasp.objects.taskset import test_split_sha256

    test = [r for r in records if r.get("split") == "test" and r.get("status") == "ok"]
    if not test:
        return
    split_hash = test_split_sha256()
    log = _read(path)
    have = {(e.get("fingerprint"), e.get("test_split_sha256"), e.get("camera", "top-down")) for e in log}
    day = today or dt.datetime.now().isoformat(timespec="seconds")
    runs = {(fingerprint(r), r.get("camera", "top-down")) for r in test if fingerprint(r) is not None}
    new = [{"fingerprint": f, "test_split_sha256": split_hash, "camera": cam, "first_run": day}
           for f, cam in sorted(runs) if (f, split_hash, cam) not in have]
    if new:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        write_json_atomic(Path(path), log + new)


def protocol_status(records: list[dict[str, Any]], log_path: str | Path | None) -> dict[str, Any]:
    """What the report says about the test split: the fingerprints, first-run dates, and whether
    the test split was seen before each version."""
    from shapegrasp.objects.taskset import test_split_sha256

    out: dict[str, Any] = {"test_split_sha256": test_split_sha256(), "log": str(log_path) if log_path else None,
                           "versions": []}
    test = [r for r in records if r.get("split") == "test"]
    if not test or not log_path:
        return out
    log = _read(Path(log_path))
    for fp in sorted({fingerprint(r) for r in test} - {None}):
        mine = [e for e in log if e.get("fingerprint") == fp]
        first = min((e["first_run"] for e in mine), default=None)
        earlier = sorted({e["fingerprint"] for e in log if first and e.get("first_run", "9999") < first
                          and e.get("fingerprint") != fp and str(e.get("fingerprint", "")).split(":")[0]
                          == fp.split(":")[0]})
        cameras: dict[str, str] = {}
        for e in sorted(mine, key=lambda e: e.get("first_run", "")):
            cameras.setdefault(str(e.get("camera", "top-down")), e.get("first_run"))
        out["versions"].append({"fingerprint": fp, "first_run_on_test": first, "first_run_per_camera": cameras,
                                "seen_before": bool(earlier), "earlier_versions": earlier})
    return out
