"""report.md's table of why strict lifts failed, per split and camera (causes: :mod:`.lift_failures`)."""
from __future__ import annotations

from typing import Any

from .lift_failures import CAUSES, MOVED_M


def failure_section(metrics: dict[str, Any]) -> list[str]:
    """One row per split/camera and variant that ran the executor: items executed, strict lifts,
    and the failed ones by cause."""
    rows = []
    for key, entry in (metrics.get("splits") or {}).items():
        for name, v in (entry.get("variants") or {}).items():
            m = v.get("metrics") or {}
            if not m.get("n_lifts") or m.get("lift_failures") is None:
                continue
            rows.append((key, name, m))
    if not rows:
        return []
    causes = [c for c in (*CAUSES, "not run") if any(c in m["lift_failures"] for _, _, m in rows)]
    out = ["## Why strict lifts failed", "",
           "Each executed item whose strict lift failed, counted once by its first cause in this order: "
           "no plan (no collision-free path or IK solution for any candidate), collision on the approach "
           f"from home, a neighbour pushed {MOVED_M * 100:.0f} cm or more, missed (the fingers never touched "
           "it), slipped (touched, not held between the thumb and a finger), pinched the wrong part (an "
           "avoided part, or not an accepted part on both sides), simulator (physics blow-up); not run: "
           "the item failed before the executor. From the first attempt's episode details.", ""]
    head = "| Split / camera | Variant | Executed | Strict lifts | " + " | ".join(causes) + " |"
    out += [head, "|" + "---|" * (head.count("|") - 1)]
    for key, name, m in rows:
        n = m["n_lifts"]
        ok = round((m.get("lift_success") or 0.0) * n)
        cells = [key, name, str(n), str(ok)] + [str(m["lift_failures"].get(c, 0)) for c in causes]
        out.append("| " + " | ".join(cells) + " |")
    return out + [""]
