"""selector=evidence on real decomposition outputs (coacd_2d and coacd_3d on analytic
frames): the paper's rule first, then layout evidence against viewing artefacts."""
from __future__ import annotations

import numpy as np
import pytest

import oblique_scenes as sc
from shapegrasp.api import compose_config
from shapegrasp.decomposition.layout_evidence import EvidenceSettings, along_line_of_sight, aspect
from shapely.geometry import box as shapely_box


def _decompose(make_stage, frame, **params_3d):
    p2 = make_stage("coacd_2d").run(observation=frame.observation, mask=frame.mask)
    p3 = make_stage("coacd_3d", **params_3d).run(observation=frame.observation, mask=frame.mask,
                                                 object_points=frame.points)
    return p2, p3


@pytest.fixture(scope="module")
def mug45():
    return sc.render(sc.mug(), elevation_deg=45, azimuth_deg=30, noise_m=0.0005)


def test_evidence_keeps_2d_when_3d_slices_a_cup_the_mask_does_not_show(make_stage, mug45):
    # without the basin fill the cup's unseen inside is a well and 3D cuts its wall into strips:
    # the layout the paper's rule accepts (at most omega parts, confident depth) but a viewing artefact
    p2, p3 = _decompose(make_stage, mug45, fill_basins=False)
    assert p2.n_parts == 2 and 4 <= p3.n_parts <= 10
    paper = make_stage("heuristic", kind="selector").run(parts_2d=p2, parts_3d=p3, object_points=mug45.points)
    assert paper.source == "3d"
    out = make_stage("evidence", kind="selector").run(parts_2d=p2, parts_3d=p3, object_points=mug45.points)
    assert out.source == "2d" and out.parts == p2.parts
    assert out.reason.startswith("2D: the paper's rule allows 3D") and "suspect" in out.reason
    ev = out.candidates["3d"]["evidence"]
    assert ev["suspects_3d"] > ev["suspects_2d"] == 0 and ev["agreement"] < 0.5 and ev["line_of_sight_judged"]
    assert any(p["along_line_of_sight"] and p["suspect"] for p in ev["parts_3d"])


@pytest.mark.parametrize("scene", ["mug45", "knife", "box"])
def test_evidence_takes_3d_when_the_layouts_agree(make_stage, mug45, scene):
    frame = {"mug45": lambda: mug45,
             "knife": lambda: sc.render(sc.knife(), elevation_deg=45, azimuth_deg=100, noise_m=0.0003),
             "box": lambda: sc.render(sc.box(), elevation_deg=30, azimuth_deg=20, noise_m=0.0003)}[scene]()
    p2, p3 = _decompose(make_stage, frame)
    out = make_stage("evidence", kind="selector").run(parts_2d=p2, parts_3d=p3, object_points=frame.points)
    assert out.source == "3d" and out.parts == p3.parts  # a thin knife blade seen by both is no sliver
    assert out.reason.startswith("3D: ") and "no more suspect parts than 2D (0 <= 0)" in out.reason


def test_evidence_keeps_the_papers_rule_when_it_rejects_3d(make_stage, mug45):
    p2, p3 = _decompose(make_stage, mug45)
    shaky = mug45.points.model_copy(update={"depth_confidence": 0.4})
    out = make_stage("evidence", kind="selector").run(parts_2d=p2, parts_3d=p3, object_points=shaky)
    assert out.source == "2d" and out.reason == "2D: depth confidence 0.40 < alpha=0.85 (the paper's rule)"
    out = make_stage("evidence", kind="selector", omega=1).run(parts_2d=p2, parts_3d=p3, object_points=mug45.points)
    assert out.source == "2d" and out.reason == "2D: 3D had 2 parts > omega=1 (the paper's rule)"
    out = make_stage("evidence", kind="selector").run(parts_2d=None, parts_3d=p3, object_points=mug45.points)
    assert out.source == "3d" and out.reason.endswith("(the paper's rule); no 2D layout to compare with")


@pytest.mark.slow  # CoACD cuts the top-down well into 7 parts: ~6 s
def test_looking_straight_down_only_the_overcount_speaks(make_stage):
    frame = sc.render(sc.mug(), elevation_deg=90, noise_m=0.0005)
    p2, p3 = _decompose(make_stage, frame, fill_basins=False)  # a top-down well: wall slices
    out = make_stage("evidence", kind="selector").run(parts_2d=p2, parts_3d=p3, object_points=frame.points)
    ev = out.candidates["3d"]["evidence"]
    assert not ev["line_of_sight_judged"] and not any(p["along_line_of_sight"] for p in ev["parts_3d"])
    assert out.source == "2d" and "over-split" in out.reason


def test_line_of_sight_and_sliver_measures():
    s = EvidenceSettings(match_iou=0.5, sliver_aspect=0.25, los_elongation=2.5, los_angle_deg=20,
                         min_view_tilt_deg=15, count_gap=3, min_agreement=0.5)
    n = np.array([0.0, -np.sin(np.radians(45)), -np.cos(np.radians(45))])  # a table seen at 45 degrees
    e1 = np.array([1.0, 0.0, 0.0])
    e2 = np.cross(n, e1)  # on the plane, pointing away from the camera along the line of sight
    centre = np.array([0.0, 0.0, 0.5])

    def slab(long_axis, short_axis):
        return [centre + a * long_axis * 0.05 + b * short_axis * 0.01 + c * n * 0.02
                for a in (-1, 1) for b in (-1, 1) for c in (0, 1)]

    assert along_line_of_sight(slab(e2, e1), n, s) is True
    assert along_line_of_sight(slab(e1, e2), n, s) is False
    down = np.array([0.0, 0.0, -1.0])  # straight down: not judged
    assert along_line_of_sight([centre + np.array([a * 0.05, b * 0.01, c * 0.02])
                                for a in (-1, 1) for b in (-1, 1) for c in (0, 1)], down, s) is None
    assert aspect(shapely_box(0, 0, 100, 10)) == pytest.approx(0.1)
    assert aspect(shapely_box(0, 0, 10, 10)) == pytest.approx(1.0)


def test_both_selectors_are_selectable_and_evidence_is_the_default():
    assert compose_config([]).selector.plugin == "evidence"  # decomp=both
    assert compose_config(["decomp=heuristic"]).selector.plugin == "heuristic"  # the paper's rule
    cfg = compose_config(["selector=evidence", "selector.omega=5"])
    assert cfg.selector.plugin == "evidence" and cfg.selector.omega == 5 and cfg.selector.alpha == 0.85


def test_evidence_distrusts_a_3d_that_stayed_whole_because_its_search_found_no_split(make_stage, mug45):
    # CoACD at a coarse threshold only (gamma 0.5, no convexity gate): the mug stays one part although
    # its solid is not convex; 2D shows body and handle
    p2, p3 = _decompose(make_stage, mug45, gamma_start=0.5, gamma_floor=0.5, convexity_gate=False)
    assert p2.n_parts == 2 and p3.n_parts == 1 and p3.gamma == 0.5
    paper = make_stage("heuristic", kind="selector").run(parts_2d=p2, parts_3d=p3, object_points=mug45.points)
    assert paper.source == "3d"
    out = make_stage("evidence", kind="selector").run(parts_2d=p2, parts_3d=p3, object_points=mug45.points)
    assert out.source == "2d" and out.parts == p2.parts and "kept the object whole" in out.reason
    kept = make_stage("evidence", kind="selector", distrust_unsplit_3d=False).run(
        parts_2d=p2, parts_3d=p3, object_points=mug45.points)
    assert kept.source == "3d"
