"""Why strict lifts fail: one cause per executed item, from the episode's details.

The executor records what happened in the simulator (``ExecutionOutcome.details["cause"]``:
no plan, collision on approach, missed, slipped, rose too little, physics blow-up, lifted)
and how far each neighbour was pushed (``neighbours_moved_m``); the benchmark's strict
judgement adds what the pads pressed on. The first matching cause, in :data:`CAUSES` order:

- ``no plan``: nothing was tried: no collision-free path or no IK solution for any candidate;
- ``collision on approach``: an arm or hand link hit the object, a neighbour or the table
  on the way from home to the pre-grasp;
- ``neighbour moved``: the hand pushed a neighbour by ``MOVED_M`` or more and the lift failed;
- ``missed``: the fingers never touched the object;
- ``slipped``: the fingers touched it but it did not end up held (slipped out, rose too
  little, or was held without the thumb opposing a finger);
- ``pinched the wrong part``: lifted and pinched, but a pad pressed on an avoided part or
  not both sides on an accepted one;
- ``simulator``: physics blow-up or simulator error.
"""
from __future__ import annotations

from typing import Any

CAUSES = ("no plan", "collision on approach", "neighbour moved", "missed", "slipped",
          "pinched the wrong part", "simulator")
MOVED_M = 0.01  # a neighbour pushed this far (m) counts as moved


def failure_cause(lift: dict[str, Any], strict_ok: bool) -> str | None:
    """The cause of a failed strict lift (a record's ``lift`` entry); None when it succeeded."""
    if strict_ok:
        return None
    cause = lift.get("cause")
    if not lift.get("attempted") or cause == "no plan":
        return "no plan"
    if cause == "collision on approach":
        return "collision on approach"
    if cause in ("physics blow-up", "simulator error"):
        return "simulator"
    moved = lift.get("neighbours_moved_m") or {}
    if moved and max(moved.values()) >= MOVED_M:
        return "neighbour moved"
    if cause == "missed" or not lift.get("touched_parts"):
        return "missed"
    why = str(lift.get("strict_failure") or "")
    if lift.get("pinched") and (why.startswith("the pads press on")):
        return "pinched the wrong part"
    return "slipped"


def failure_counts(records: list[dict[str, Any]]) -> dict[str, int]:
    """How many executed records failed their strict lift for each cause (causes with none left out);
    an item that failed before the executor ran counts as ``not run``."""
    out: dict[str, int] = {}
    for r in records:
        lift = r.get("lift")
        cause = "not run" if lift is None else failure_cause(lift, bool(r.get("lift_success")))
        if cause is not None:
            out[cause] = out.get(cause, 0) + 1
    order = {c: i for i, c in enumerate((*CAUSES, "not run"))}
    return dict(sorted(out.items(), key=lambda kv: order.get(kv[0], len(order))))
