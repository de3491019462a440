"""Compare two benchmark runs item for item: every field of each record except timings.

For a change that must not change results (a refactoring), run the same split with the same
seed before and after into two ``--out`` folders and compare their ``results.jsonl``:

    .venv/bin/python -m shapegrasp.bench --split dev --suite main --out /tmp/before_dev
    ...change...
    .venv/bin/python -m shapegrasp.bench --split dev --suite main --out /tmp/after_dev
    .venv/bin/python benchmarks/compare_outcomes.py /tmp/before_dev /tmp/after_dev

Prints the number of items compared, the items only one side has and each item whose outcome
differs (the first differing fields); exits 1 when anything differs.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

IGNORED = frozenset({"timings_s", "wall_s", "llm_stats"})  # wall times, latencies: not outcomes


def records(folder: Path) -> dict[tuple[str, str], dict[str, Any]]:
    out = {}
    for line in (folder / "results.jsonl").read_text(encoding="utf-8").splitlines():
        if line.strip():
            rec = json.loads(line)
            out[(rec["variant"], rec["item_id"])] = {k: v for k, v in rec.items() if k not in IGNORED}
    return out


def differences(a: Any, b: Any, path: str = "") -> list[str]:
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        for key in sorted(set(a) | set(b)):
            out += differences(a.get(key), b.get(key), f"{path}.{key}" if path else str(key))
        return out
    return [] if a == b else [f"{path}: {a!r} -> {b!r}"]


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__)
        return 2
    before, after = records(Path(argv[0])), records(Path(argv[1]))
    common = sorted(set(before) & set(after))
    changed = {key: differences(before[key], after[key]) for key in common}
    changed = {k: v for k, v in changed.items() if v}
    only = sorted(set(before) ^ set(after))
    print(f"{len(common)} items in both; {len(changed)} differ; {len(only)} only on one side")
    for key in only:
        print(f"  only in {'before' if key in before else 'after'}: {key[0]} {key[1]}")
    for key, diffs in changed.items():
        print(f"  {key[0]} {key[1]}: {'; '.join(diffs[:4])}{' ...' if len(diffs) > 4 else ''}")
    return 1 if changed or only else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
