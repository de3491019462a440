"""The benchmark's append-only result log: one JSON line per finished item.

Every finished item (scored or failed) is appended and fsync'ed at once, so an
interrupted benchmark loses at most the item it was working on. On reopening, a last
line cut off by the interruption is dropped from the file (the item is simply run again).
"""
from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, Iterator

from shapegrasp.artifacts import to_jsonable


def record_key(record: dict[str, Any]) -> tuple[str, str]:
    """What identifies one item of one benchmark variant."""
    return (str(record.get("variant", "")), str(record.get("item_id", "")))


class ResultsLog:
    """``results.jsonl`` in a benchmark output folder."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self.repaired_bytes = 0  # bytes of a truncated last line removed on open
        self.records: dict[tuple[str, str], dict[str, Any]] = {}
        self._needs_newline = False
        self._load()

    def _load(self) -> None:
        if not self.path.exists():
            return
        data = self.path.read_bytes()
        good_end = 0
        pos = 0
        while pos < len(data):
            nl = data.find(b"\n", pos)
            line = data[pos:] if nl < 0 else data[pos:nl]
            try:
                rec = json.loads(line) if line.strip() else None
            except (json.JSONDecodeError, UnicodeDecodeError):
                rec = "bad"
            if rec == "bad" or nl < 0:
                if nl < 0 and rec not in (None, "bad"):
                    good_end = len(data)  # a whole record without its newline: keep it
                    self.records[record_key(rec)] = rec
                    self._needs_newline = True
                break
            if rec is not None:
                self.records[record_key(rec)] = rec
            good_end = nl + 1
            pos = nl + 1
        if good_end < len(data):
            self.repaired_bytes = len(data) - good_end
            with open(self.path, "r+b") as f:
                f.truncate(good_end)
                f.flush()
                os.fsync(f.fileno())
        if self._needs_newline:
            with open(self.path, "ab") as f:
                f.write(b"\n")
                f.flush()
                os.fsync(f.fileno())

    def __contains__(self, key: tuple[str, str]) -> bool:
        return key in self.records

    def __len__(self) -> int:
        return len(self.records)

    def get(self, key: tuple[str, str]) -> dict[str, Any] | None:
        return self.records.get(key)

    def append(self, record: dict[str, Any]) -> None:
        """Write one finished item durably (flush + fsync) before returning."""
        record = to_jsonable(record)
        line = json.dumps(record, separators=(",", ":"), allow_nan=False) + "\n"
        self.path.parent.mkdir(parents=True, exist_ok=True)
        with open(self.path, "a", encoding="utf-8") as f:
            f.write(line)
            f.flush()
            os.fsync(f.fileno())
        self.records[record_key(record)] = record

    def for_variant(self, variant: str) -> list[dict[str, Any]]:
        return [r for (v, _), r in self.records.items() if v == variant]

    def __iter__(self) -> Iterator[dict[str, Any]]:
        return iter(self.records.values())
