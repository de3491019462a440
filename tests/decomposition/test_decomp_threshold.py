"""The gamma schedule and the search's stopping rule, small-part folding and reasons."""
from __future__ import annotations

import pytest
from shapely.geometry import box

from shapegrasp.decomposition.part_polygons import Candidate
from shapegrasp.decomposition.threshold_search import gamma_schedule, search_threshold
from shapegrasp.errors import ConfigError

OBJECT = box(0, 0, 100, 10)  # 1000 px^2


def test_schedules_end_exactly_at_the_floor():
    assert gamma_schedule(0.15, 0.025, 0.01) == [0.15, 0.125, 0.1, 0.075, 0.05, 0.025, 0.01]
    assert gamma_schedule(0.2, 0.025, 0.01)[:3] == [0.2, 0.175, 0.15]
    assert gamma_schedule(0.2, 0.025, 0.01)[-2:] == [0.025, 0.01]
    assert gamma_schedule(0.1, 0.05, 0.1) == [0.1]
    with pytest.raises(ConfigError, match="floor"):
        gamma_schedule(0.1, 0.025, 0.2)


def _scripted(splits: dict[float, list]):
    """A decompose(gamma) that answers a fixed part list per gamma (the search's own logic only)."""
    calls = []

    def decompose(gamma):
        calls.append(gamma)
        parts = splits.get(gamma, [box(0, 0, 100, 10)])
        return [Candidate(p) for p in parts], len(parts), False

    return decompose, calls


def _search(decompose, **kw):
    args = dict(object_area=OBJECT.area, shape=OBJECT, gamma_start=0.15, step=0.025, floor=0.01,
                min_parts=2, min_part_fraction=0.02)
    args.update(kw)
    return search_threshold(decompose, **args)


def test_stops_at_the_first_gamma_with_two_meaningful_parts():
    decompose, calls = _scripted({0.1: [box(0, 0, 60, 10), box(60, 0, 100, 10)],
                                  0.075: [box(0, 0, 30, 10), box(30, 0, 60, 10), box(60, 0, 100, 10)]})
    out = _search(decompose)
    assert calls == [0.15, 0.125, 0.1]
    assert [(t.gamma, t.n_parts, t.n_meaningful) for t in out.trials] == [(0.15, 1, 1), (0.125, 1, 1), (0.1, 2, 2)]
    assert out.gamma == 0.1 and len(out.parts) == 2
    assert out.reason.startswith("gamma 0.1 gave 2 parts")


def test_slivers_do_not_count_and_are_merged_into_their_neighbour():
    sliver = box(99, 0, 100, 10)  # 10 px^2 = 1% of the object: not meaningful
    decompose, calls = _scripted({0.125: [box(0, 0, 99, 10), sliver],
                                  0.1: [box(0, 0, 50, 10), box(50, 0, 99, 10), sliver]})
    out = _search(decompose)
    assert out.trials[1].n_parts == 2 and out.trials[1].n_meaningful == 1  # did not stop at 0.125
    assert out.gamma == 0.1 and len(out.parts) == 2
    assert sum(p.area_px for p in out.parts) == pytest.approx(1000)  # the sliver went into its neighbour
    assert "1 smaller part merged" in out.reason


def test_isolated_fragments_are_dropped():
    far = box(0, 30, 2, 32)  # touches nothing
    decompose, _ = _scripted({0.15: [box(0, 0, 50, 10), box(50, 0, 100, 10), far]})
    out = _search(decompose)
    assert len(out.parts) == 2 and "1 isolated fragment dropped" in out.reason


def test_floor_with_one_part_returns_it_with_the_reason():
    decompose, calls = _scripted({})
    out = _search(decompose)
    assert calls == [0.15, 0.125, 0.1, 0.075, 0.05, 0.025, 0.01]
    assert len(out.trials) == 7 and out.gamma == 0.01 and len(out.parts) == 1
    assert "no gamma from 0.15 down to the floor 0.01 gave 2 parts" in out.reason


def test_cached_only_when_every_trial_was_a_hit():
    hits = iter([True, False])

    def decompose(gamma):
        return [Candidate(box(0, 0, 100, 10))], 1, next(hits, True)

    assert not _search(decompose, floor=0.125).cached
