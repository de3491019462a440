"""Why strict lifts failed: one cause per executed record, counted per variant and shown in report.md."""
from __future__ import annotations

from shapegrasp.bench.aggregate import aggregate
from shapegrasp.bench.lift_failures import failure_cause
from shapegrasp.bench.report_failures import failure_section


def _lift(**kw):
    base = {"attempted": True, "success": False, "touched_parts": ["handle"], "reason": "", "lift_height_m": 0.0,
            "pad_parts": {}, "pinched": False, "strict_failure": "rose 0.0 cm (< 5 cm)", "cause": "slipped",
            "neighbours_moved_m": {"clutter_0": 0.0}}
    return {**base, **kw}


def _record(lift, ok=False):
    return {"status": "ok", "item_id": str(id(lift)), "lift": lift, "lift_success": ok, "executor_enabled": True}


def test_each_failure_gets_its_first_cause():
    assert failure_cause(_lift(), True) is None
    assert failure_cause(_lift(attempted=False, cause="no plan"), False) == "no plan"
    assert failure_cause(_lift(cause="collision on approach", neighbours_moved_m={"clutter_0": 0.2}),
                         False) == "collision on approach"
    assert failure_cause(_lift(neighbours_moved_m={"clutter_0": 0.03, "clutter_1": 0.0}), False) == "neighbour moved"
    assert failure_cause(_lift(neighbours_moved_m={"clutter_0": 0.004}), False) == "slipped"
    assert failure_cause(_lift(cause="missed", touched_parts=[]), False) == "missed"
    wrong = _lift(cause="lifted", pinched=True, lift_height_m=0.09,
                  strict_failure="the pads press on an avoided part (blade)")
    assert failure_cause(wrong, False) == "pinched the wrong part"
    held_by_one_side = _lift(cause="lifted", lift_height_m=0.09,
                             strict_failure="not pinched between the thumb and a finger at the end of the hold")
    assert failure_cause(held_by_one_side, False) == "slipped"
    assert failure_cause(_lift(cause="physics blow-up"), False) == "simulator"


def test_counts_in_the_aggregate_and_the_report_table():
    recs = [_record(_lift(cause="lifted", pinched=True, lift_height_m=0.1, strict_failure=""), ok=True),
            _record(_lift(attempted=False, cause="no plan")),
            _record(_lift(attempted=False, cause="no plan")),
            _record(_lift(cause="collision on approach")),
            {"status": "error", "item_id": "broken", "error": "x", "executor_enabled": True}]
    m = aggregate(recs)
    assert m["lift_failures"] == {"no plan": 2, "collision on approach": 1, "not run": 1}
    assert m["n_lifts"] == 5 and m["lift_success"] == 0.2
    lines = failure_section({"splits": {"dev@oblique": {"variants": {"main": {"metrics": m}}}}})
    assert lines[0] == "## Why strict lifts failed"
    header = next(line for line in lines if line.startswith("| Split"))
    assert header.split(" | ")[4:] == ["no plan", "collision on approach", "not run |"]
    assert "| dev@oblique | main | 5 | 1 | 2 | 1 | 1 |" in lines
    assert failure_section({"splits": {"dev": {"variants": {"main": {"metrics": aggregate([])}}}}}) == []
