"""The coacd_2d and coacd_3d stages on small synthetic frames, with the real CoACD."""
from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import Polygon, box

import support.decomp_scenes as scenes
from support.decomp_scenes import iou, raster
from shapegrasp.artifacts import ObjectPoints
from shapegrasp.decomposition import coacd_runner
from shapegrasp.errors import InputError


def _poly(part) -> Polygon:
    return Polygon(part.polygon_px)


def _obs_mask(hm):
    obs, mask, _ = scenes.frame(hm)
    return obs, mask


def test_2d_t_shape_splits_into_head_and_handle(make_stage):
    hm = scenes.t_shape()
    obs, mask = _obs_mask(hm)
    out = make_stage("coacd_2d", cache=False).run(observation=obs, mask=mask)
    assert out.source == "2d" and out.available and out.n_parts == 2
    head = box(0.70 * 320, 0.25 * 240, 0.82 * 320, 0.77 * 240)
    handle = box(0.15 * 320, 0.46 * 240, 0.70 * 320, 0.56 * 240)
    polys = sorted((_poly(p) for p in out.parts), key=lambda p: p.centroid.x)
    assert polys[0].intersection(handle).area / polys[0].area > 0.95
    assert polys[1].intersection(head).area / head.area > 0.9
    # the cut runs along the head's edge, across the handle
    assert abs(polys[0].bounds[2] - head.bounds[0]) < 4


@pytest.mark.parametrize("source", ["coacd_2d", "coacd_3d"])
def test_a_tilted_t_is_cut_across_its_handle(make_stage, source):
    import cv2
    hm = scenes.t_shape(320, 240)
    rot = cv2.getRotationMatrix2D((160, 120), 25, 1.0)
    hm = cv2.warpAffine(hm.astype(np.float32), rot, (320, 240), flags=cv2.INTER_NEAREST).astype(float)
    obs, mask, op = scenes.frame(hm, noise_m=0.001)
    kw = {"object_points": op} if source == "coacd_3d" else {}
    out = make_stage(source, cache=False).run(observation=obs, mask=mask, **kw)
    assert out.n_parts == 2
    head = hm == hm.max()  # the head is the taller box
    for part in out.parts:  # one part is (nearly all) head, the other (nearly all) handle
        r = raster([part], hm.shape) & (hm > 0)
        frac = (r & head).sum() / r.sum()
        assert frac > 0.85 or frac < 0.15


def test_2d_l_shape_splits_into_its_two_bars(make_stage):
    hm = np.zeros((240, 320))
    hm[40:200, 60:110] = 0.02  # vertical bar
    hm[150:200, 60:280] = 0.02  # horizontal bar
    obs, mask = _obs_mask(hm)
    out = make_stage("coacd_2d", cache=False).run(observation=obs, mask=mask)
    assert out.n_parts == 2
    polys = [_poly(p) for p in out.parts]
    vertical, horizontal = box(60, 40, 110, 200), box(60, 150, 280, 200)
    tall = max(polys, key=lambda p: p.bounds[3] - p.bounds[1] - (p.bounds[2] - p.bounds[0]))
    wide = [p for p in polys if p is not tall][0]
    # each part lies in one bar (the corner square may go to either)
    assert tall.intersection(vertical).area / tall.area > 0.95
    assert wide.intersection(horizontal).area / wide.area > 0.95
    assert raster(out.parts, mask.mask.shape).sum() > 0.9 * mask.area_px


def test_2d_rectangle_is_one_part_at_the_start_gamma(make_stage):
    obs, mask = _obs_mask(scenes.rectangle())
    out = make_stage("coacd_2d", cache=False).run(observation=obs, mask=mask)
    assert out.trials[0].gamma == 0.15 and out.trials[0].n_parts == 1
    # a convex shape never gets two meaningful parts: the search runs to the floor and says so
    assert [t.gamma for t in out.trials] == [0.15, 0.125, 0.1, 0.075, 0.05, 0.025, 0.01]
    assert out.n_parts == 1 and out.gamma == 0.01
    assert "floor" in out.reason


@pytest.mark.parametrize("name", ["t", "mug", "l"])
def test_2d_parts_cover_the_mask(make_stage, name):
    import cv2
    if name == "t":
        m = scenes.t_shape() > 0
    elif name == "l":
        m = np.zeros((240, 320), bool)
        m[40:200, 60:110] = m[150:200, 60:280] = True
    else:
        img = np.zeros((240, 320), np.uint8)
        cv2.circle(img, (140, 120), 70, 1, -1)
        cv2.ellipse(img, (230, 120), (45, 35), 0, 0, 360, 1, 14)
        m = img.astype(bool)
    obs, mask = _obs_mask(m * 0.03)
    out = make_stage("coacd_2d", cache=False).run(observation=obs, mask=mask)
    assert out.n_parts >= 2
    assert iou(raster(out.parts, m.shape), m) >= 0.9
    grown = cv2.dilate(m.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool)
    for p in out.parts:  # parts stay inside the object (up to the outline's 2 px tolerance)
        assert not (raster([p], m.shape) & ~grown).any()


def test_2d_picture_written(make_stage, context):
    obs, mask = _obs_mask(scenes.t_shape())
    make_stage("coacd_2d").run(observation=obs, mask=mask)
    assert (context.run_dir / "parts_2d.png").stat().st_size > 0


def test_2d_mask_size_mismatch_is_an_input_error(make_stage):
    obs, _ = _obs_mask(scenes.t_shape())
    _, small = _obs_mask(scenes.t_shape(160, 120))
    with pytest.raises(InputError, match="mask is 160x120"):
        make_stage("coacd_2d").run(observation=obs, mask=small)


def test_3d_step_separates_the_two_levels(make_stage, context):
    hm = scenes.step()
    obs, mask, op = scenes.frame(hm, noise_m=0.001)
    out = make_stage("coacd_3d", cache=False).run(observation=obs, mask=mask, object_points=op)
    assert out.source == "3d" and out.available and out.n_parts == 2
    low, high = hm == 0.02, hm == 0.06
    for part in out.parts:
        r = raster([part], hm.shape)
        on_low, on_high = (r & low).sum(), (r & high).sum()
        assert max(on_low, on_high) > 0.9 * r.sum()  # each part sits on one level
    covered = raster(out.parts, hm.shape)
    assert (covered & low).sum() > 0.9 * low.sum() and (covered & high).sum() > 0.9 * high.sum()
    assert all(p.vertices_m is not None and len(p.vertices_m) >= 4 for p in out.parts)
    assert (context.run_dir / "parts_3d.png").exists()


@pytest.mark.parametrize("outline", ["visible", "projected"])
def test_3d_t_shape_covers_the_mask_and_keeps_hulls_in_metres(make_stage, outline):
    hm = scenes.t_shape()
    obs, mask, op = scenes.frame(hm, noise_m=0.001)
    out = make_stage("coacd_3d", cache=False, part_outline=outline).run(observation=obs, mask=mask,
                                                                         object_points=op)
    assert out.n_parts == 2 and out.gamma == 0.2
    assert iou(raster(out.parts, hm.shape), hm > 0) >= 0.9
    for part in out.parts:
        z = np.asarray(part.vertices_m)[:, 2]
        assert z.max() == pytest.approx(scenes.TABLE_Z, abs=2e-3)  # hulls stand on the table
        assert z.min() < scenes.TABLE_Z - 0.02


def test_3d_rectangle_passes_the_convexity_gate_without_coacd(make_stage):
    obs, mask, op = scenes.frame(scenes.rectangle(), noise_m=0.001)
    before = coacd_runner.calls
    out = make_stage("coacd_3d", cache=False).run(observation=obs, mask=mask, object_points=op)
    assert coacd_runner.calls == before
    assert out.n_parts == 1 and out.gamma is None
    assert [(t.gamma, t.n_parts, t.n_meaningful) for t in out.trials] == [(None, 1, 1)]
    assert out.trials[0].note.startswith("convexity gate: the solid fills")
    assert out.reason.startswith("convexity gate") and "no CoACD run" in out.reason


def test_3d_rectangle_without_the_gate_runs_the_coarse_schedule_to_its_floor(make_stage):
    obs, mask, op = scenes.frame(scenes.rectangle(), noise_m=0.001)
    out = make_stage("coacd_3d", cache=False, convexity_gate=False).run(observation=obs, mask=mask, object_points=op)
    assert [(t.gamma, t.n_meaningful) for t in out.trials] == [(0.2, 1), (0.15, 1), (0.1, 1), (0.05, 1)]
    assert out.n_parts == 1 and out.gamma == 0.05 and "floor 0.05" in out.reason


@pytest.mark.parametrize("n_points", [0, 10])
def test_3d_unavailable_without_enough_points(make_stage, n_points):
    obs, mask, op = scenes.frame(scenes.t_shape())
    few = ObjectPoints(points=op.points[:n_points], pixels=op.pixels[:n_points], depth_confidence=0.0,
                       n_mask_pixels=op.n_mask_pixels, n_invalid=op.n_mask_pixels - n_points, n_outliers=0)
    before = coacd_runner.calls
    out = make_stage("coacd_3d").run(observation=obs, mask=mask, object_points=few)
    assert not out.available and out.parts == []
    assert ("no valid depth" if n_points == 0 else "only 10 valid 3D points") in out.reason
    assert coacd_runner.calls == before


def test_3d_ignores_non_finite_points(make_stage):
    obs, mask, op = scenes.frame(scenes.t_shape())
    pts = op.points.copy()
    pts[::2] = np.nan
    noisy = op.model_copy(update={"points": pts})
    out = make_stage("coacd_3d", cache=False).run(observation=obs, mask=mask, object_points=noisy)
    assert out.available and out.n_parts == 2
