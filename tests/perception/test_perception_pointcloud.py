"""pointcloud=masked_depth: invalid depth and outliers are excluded and counted; confidence
maps; the support plane; no valid depth is not an error."""
from __future__ import annotations

import numpy as np
import pytest

from shapegrasp.artifacts import CameraIntrinsics, ObjectMask
from shapegrasp.io import make_observation
from shapegrasp_plugins.pointcloud.masked_depth import MaskedDepthPointCloud

K = CameraIntrinsics(fx=200.0, fy=200.0, cx=79.5, cy=59.5)
H, W = 120, 160


def flat_scene(object_depth: float = 0.55, table_depth: float = 0.6):
    """A fronto-parallel table with a 40x30 px box on it; exact depth."""
    depth = np.full((H, W), table_depth, np.float32)
    mask = np.zeros((H, W), bool)
    mask[45:75, 60:100] = True
    depth[mask] = object_depth
    rgb = np.full((H, W, 3), 128, np.uint8)
    return rgb, depth, mask


def build(ctx, depth, mask, rgb=None, **obs_kw):
    rgb = np.full((H, W, 3), 128, np.uint8) if rgb is None else rgb
    obs = make_observation(rgb=rgb, depth=depth, intrinsics=K, in_points=[(80, 60)], object_name="box",
                           task="pick up", **obs_kw)
    stage = MaskedDepthPointCloud(MaskedDepthPointCloud.Params(), ctx)
    return stage.run(observation=obs, mask=ObjectMask(mask=mask, method="given"))


def test_clean_depth_all_points(ctx):
    rgb, depth, mask = flat_scene()
    pc = build(ctx, depth, mask)
    assert pc.n_points == pc.n_mask_pixels == mask.sum() == 1200
    assert (pc.n_invalid, pc.n_outliers) == (0, 0) and pc.depth_confidence == 1.0
    u, v = pc.pixels[0]
    assert np.allclose(pc.points[0], K.deproject(u, v, 0.55))
    assert mask[pc.pixels[:, 1], pc.pixels[:, 0]].all()
    a, b, c, d = pc.support_plane
    assert abs(abs(c) - 1) < 1e-6 and abs(abs(d) - 0.6) < 1e-6  # z = 0.6 plane
    assert d > 0  # normal towards the camera


def test_nan_zero_and_outliers_are_excluded_and_counted(ctx):
    rgb, depth, mask = flat_scene()
    ys, xs = np.nonzero(mask)
    depth[ys[:30], xs[:30]] = np.nan
    depth[ys[30:50], xs[30:50]] = 0.0  # NaN already after a reader; Observation keeps float, so mark it NaN too
    depth[depth == 0] = np.nan
    depth[ys[100:110], xs[100:110]] = 3.0  # far behind: a reflection
    depth[ys[200:205], xs[200:205]] = 0.1  # in front: dust
    depth[ys[300:306], xs[300:306]] = 0.64  # 4 cm below the table top: through-the-table
    pc = build(ctx, depth, mask)
    assert pc.n_invalid == 50
    assert pc.n_outliers == 21
    assert pc.n_points == 1200 - 50 - 21
    assert pc.depth_confidence == pytest.approx((1200 - 71) / 1200)
    assert np.all(np.abs(pc.points[:, 2] - 0.55) < 1e-6)


def test_flying_pixels_at_the_edge_are_outliers(ctx):
    rgb, depth, mask = flat_scene()
    depth[45, 60:100:2] = 0.563  # the top row reads mixtures of box (0.55) and table (0.6)
    depth[45, 61:100:2] = 0.588
    pc = build(ctx, depth, mask)
    assert pc.n_outliers >= 35
    assert np.all(np.abs(pc.points[:, 2] - 0.55) < 1e-6)


def test_tall_object_parts_are_not_outliers(ctx):
    rgb, depth, mask = flat_scene()
    depth[45:75, 90:100] = 0.49  # a head 6 cm taller than the handle, 25% of the mask
    pc = build(ctx, depth, mask)
    assert pc.n_outliers == 0 and pc.depth_confidence == 1.0


def test_confidence_map_below_threshold_is_invalid(ctx):
    rgb, depth, mask = flat_scene()
    conf = np.ones((H, W), np.float32)
    conf[45:55, 60:100] = 0.2  # 400 mask px untrusted
    pc = build(ctx, depth, mask, confidence=conf, confidence_threshold=0.5)
    assert pc.n_invalid == 400 and pc.n_points == 800
    assert pc.depth_confidence == pytest.approx(800 / 1200)
    pc = build(ctx, depth, mask, confidence=conf, confidence_threshold=0.1)
    assert pc.n_invalid == 0
    pc = build(ctx, depth, mask, confidence=conf)  # the stage's default threshold, 0.5
    assert pc.n_invalid == 400


def test_no_valid_depth_is_not_an_error(ctx):
    rgb, depth, mask = flat_scene()
    depth[:] = np.nan
    pc = build(ctx, depth, mask)
    assert pc.n_points == 0 and pc.depth_confidence == 0.0 and pc.n_invalid == 1200
    assert pc.support_plane is None
    assert any("no valid depth" in n for n in pc.notes)
    assert any("no support plane" in n for n in pc.notes)


def test_support_plane_of_the_tilted_sample(ctx, hammer):
    frame, _ = hammer
    obs = make_observation(rgb=frame.rgb, depth=frame.depth, intrinsics=frame.intrinsics, in_points=[(150, 118)],
                           object_name="hammer", task="hand over")
    stage = MaskedDepthPointCloud(MaskedDepthPointCloud.Params(), ctx)
    pc = stage.run(observation=obs, mask=ObjectMask(mask=frame.mask(1), method="given"))
    normal = np.array(pc.support_plane[:3])
    assert np.degrees(np.arccos(abs(normal @ frame.table_plane_camera[:3]))) < 1.0
    assert pc.support_plane[3] == pytest.approx(frame.table_plane_camera[3], abs=0.003)
    assert pc.depth_confidence > 0.9 and pc.n_invalid > 0  # the sample has holes on the object
    heights = pc.points @ normal + pc.support_plane[3]
    assert np.percentile(heights, 95) < 0.045 and np.percentile(heights, 5) > 0.0
