"""heuristic and fixed selectors: which decomposition, and the reason in words."""
from __future__ import annotations

import numpy as np
import pytest

from shapegrasp.artifacts import ConvexPart, Decomposition, ObjectPoints
from shapegrasp.errors import StageError


def _dec(source, n, **kw):
    parts = [ConvexPart(polygon_px=[(i, 0), (i + 1, 0), (i + 1, 1)], area_px=0.5) for i in range(n)]
    return Decomposition(source=source, parts=parts, gamma=0.1, **kw)


def _points(conf):
    return ObjectPoints(points=np.zeros((0, 3)), pixels=np.zeros((0, 2), np.int32), depth_confidence=conf,
                        n_mask_pixels=100, n_invalid=int(100 * (1 - conf)), n_outliers=0)


@pytest.fixture
def heuristic(make_stage):
    return make_stage("heuristic", kind="selector")


def test_heuristic_picks_3d_when_few_parts_and_confident(heuristic):
    out = heuristic.run(parts_2d=_dec("2d", 2), parts_3d=_dec("3d", 4), object_points=_points(0.93))
    assert out.source == "3d" and out.n_parts == 4
    assert out.reason == "3D: 4 parts <= omega=10 and depth confidence 0.93 >= alpha=0.85"
    assert set(out.candidates) == {"2d", "3d"} and out.candidates["3d"]["n_parts"] == 4


def test_heuristic_picks_2d_when_3d_has_too_many_parts(heuristic):
    out = heuristic.run(parts_2d=_dec("2d", 3), parts_3d=_dec("3d", 14), object_points=_points(0.95))
    assert out.source == "2d" and out.n_parts == 3
    assert out.reason == "2D: 3D had 14 parts > omega=10"


def test_heuristic_picks_2d_when_depth_confidence_is_low(heuristic):
    out = heuristic.run(parts_2d=_dec("2d", 3), parts_3d=_dec("3d", 2), object_points=_points(0.42))
    assert out.source == "2d" and out.reason == "2D: depth confidence 0.42 < alpha=0.85"


def test_heuristic_picks_2d_when_3d_unavailable(heuristic):
    d3 = Decomposition(source="3d", available=False, reason="no valid depth on the object")
    out = heuristic.run(parts_2d=_dec("2d", 2), parts_3d=d3, object_points=_points(0.0))
    assert out.source == "2d"
    assert out.reason == "2D: 3D unavailable: no valid depth on the object"
    assert out.candidates["3d"]["available"] is False


def test_heuristic_omega_and_alpha_are_parameters(make_stage):
    sel = make_stage("heuristic", kind="selector", omega=3, alpha=0.5)
    out = sel.run(parts_2d=_dec("2d", 2), parts_3d=_dec("3d", 4), object_points=_points(0.6))
    assert out.source == "2d" and out.reason == "2D: 3D had 4 parts > omega=3"
    out = sel.run(parts_2d=_dec("2d", 2), parts_3d=_dec("3d", 3), object_points=_points(0.6))
    assert out.source == "3d"


def test_heuristic_without_2d_fails_clearly_when_it_would_need_it(heuristic):
    with pytest.raises(StageError, match="no 2D decomposer ran"):
        heuristic.run(parts_2d=None, parts_3d=_dec("3d", 12), object_points=_points(0.9))


def test_fixed_forces_the_branch(make_stage):
    sel = make_stage("fixed", kind="selector", source="3d")
    out = sel.run(parts_2d=_dec("2d", 2), parts_3d=_dec("3d", 30), object_points=_points(0.1))
    assert out.source == "3d" and out.n_parts == 30 and "forced" in out.reason
    out = make_stage("fixed", kind="selector", source="2d").run(parts_2d=_dec("2d", 2), parts_3d=None,
                                                                object_points=_points(0.1))
    assert out.source == "2d" and out.n_parts == 2


def test_fixed_3d_on_unavailable_depth_is_a_stage_error(make_stage):
    sel = make_stage("fixed", kind="selector", source="3d")
    d3 = Decomposition(source="3d", available=False, reason="no valid depth on the object")
    with pytest.raises(StageError, match="decomp=3d was forced but the 3D decomposition is unavailable: "
                                         "no valid depth on the object"):
        sel.run(parts_2d=None, parts_3d=d3, object_points=_points(0.0))


def test_fixed_on_a_branch_that_did_not_run_is_a_stage_error(make_stage):
    with pytest.raises(StageError, match="no 3D decomposer ran"):
        make_stage("fixed", kind="selector", source="3d").run(parts_2d=_dec("2d", 2), parts_3d=None,
                                                             object_points=_points(1.0))
