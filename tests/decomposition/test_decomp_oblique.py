"""The 3D decomposer on oblique views: analytic frames of a hollow mug, a box, a flat knife
and a square frame (oblique_scenes.py), with the real CoACD."""
from __future__ import annotations

import numpy as np
import pytest
import trimesh

import oblique_scenes as sc
from support.decomp_scenes import raster
from shapegrasp.decomposition import coacd_runner
from shapegrasp.decomposition.column_parts import label_columns, regroup
from shapegrasp.decomposition.column_solid import fill_basins
from shapegrasp.decomposition.point_decomposition import voxel_solid


def _run(make_stage, frame, **params):
    stage = make_stage("coacd_3d", cache=False, **params)
    return stage.run(observation=frame.observation, mask=frame.mask, object_points=frame.points)


def _coverage(part, frame, name) -> float:
    """Share of the part ``name``'s pixels inside the part's polygon."""
    truth = frame.part_mask(name)
    return float((raster([part], truth.shape) & truth).sum() / truth.sum())


def _solid(make_stage, frame, **params):
    points, pixels = frame.points.valid()
    return voxel_solid(frame.mask.mask, points, pixels, frame.points.support_plane, frame.observation.intrinsics,
                       make_stage("coacd_3d", **params).params)


@pytest.mark.parametrize("azimuth", [30, -60])
def test_hollow_mug_at_45_degrees_is_body_and_handle(make_stage, azimuth):
    frame = sc.render(sc.mug(), elevation_deg=45, azimuth_deg=azimuth, noise_m=0.0005)
    out = _run(make_stage, frame)
    assert out.n_parts == 2
    body, handle = out.parts  # largest first
    assert _coverage(body, frame, "body") > 0.95 and _coverage(handle, frame, "handle") > 0.95
    assert _coverage(handle, frame, "body") < 0.05
    assert "basin-filled" in out.reason and "(0 basin-filled)" not in out.reason  # the cup's inside was filled


@pytest.mark.parametrize("azimuth", [20, 65])
def test_box_at_30_degrees_is_one_part_without_coacd(make_stage, azimuth):
    frame = sc.render(sc.box(), elevation_deg=30, azimuth_deg=azimuth, noise_m=0.0005)
    before = coacd_runner.calls
    out = _run(make_stage, frame)
    assert coacd_runner.calls == before
    assert out.n_parts == 1 and out.gamma is None
    assert [(t.gamma, t.n_parts) for t in out.trials] == [(None, 1)] and "convexity gate" in out.trials[0].note
    assert _coverage(out.parts[0], frame, "body") > 0.97


def test_oblique_mug_solid_is_a_closed_two_manifold(make_stage):
    solid = _solid(make_stage, sc.render(sc.mug(), elevation_deg=45, azimuth_deg=30, noise_m=0.0005))
    mesh = trimesh.Trimesh(solid.vertices, solid.faces, process=False)
    _, counts = np.unique(np.sort(mesh.edges, axis=1), axis=0, return_counts=True)
    assert set(counts.tolist()) == {2}
    assert mesh.is_watertight and mesh.is_winding_consistent
    assert mesh.volume == pytest.approx(solid.occ.sum())


def test_basin_fill_raises_an_enclosed_cell_but_not_a_notch():
    lv = np.zeros((9, 9), int)
    lv[1:8, 1:8] = 5
    lv[3:6, 3:6] = 1  # enclosed by the rim
    assert (fill_basins(lv)[3:6, 3:6] == 5).all()
    lv[3:6, 1:3] = 1  # opened to the border: a notch, not a basin
    lv[3:6, 0] = 0
    assert (fill_basins(lv)[3:6, 3:6] == 1).all()


def _inner_columns(solid, radius_m):
    """Lattice columns whose centre lies within radius_m of the optical axis's foot on the table."""
    f = solid.frame
    nx, ny, _ = f.shape
    i, j = np.meshgrid(np.arange(nx) + 0.5, np.arange(ny) + 0.5, indexing="ij")
    centres = f.to_camera(np.stack([i, j, np.zeros_like(i)], -1))
    foot = centres.reshape(-1, 3)[np.argmin(np.linalg.norm(centres.reshape(-1, 3)[:, :2], axis=1))]
    return np.linalg.norm(centres - foot, axis=-1) < radius_m


def test_basin_fill_fills_a_cup_but_not_a_through_hole(make_stage):
    cup = sc.render([sc.Cup("body", 0.0, 0.0, 0.04, 0.08, wall=0.005, floor=0.008)], elevation_deg=90,
                    target=(0.0, 0.0, 0.0), noise_m=0.0003)
    filled = _solid(make_stage, cup)
    open_ = _solid(make_stage, cup, fill_basins=False)
    inside = _inner_columns(filled, 0.025)
    height = filled.occ.sum(axis=2)
    rim = np.percentile(height[filled.occ.any(axis=2)], 90)
    assert (height[inside] >= rim - 1).all()  # the cup's inside is solid up to the rim
    assert (open_.occ.sum(axis=2)[inside] <= 3).all()  # without the fill it is a well down to the floor
    ring = sc.render(sc.square_frame(), elevation_deg=90, target=(0.0, 0.0, 0.0), noise_m=0.0003)
    solid = _solid(make_stage, ring)
    hole = _inner_columns(solid, 0.02)  # the table is seen through the 6 cm square hole
    assert hole.sum() > 20 and not solid.occ[hole].any()


@pytest.mark.parametrize("completion", ["far", "none"])
def test_a_dropout_blob_on_a_flat_top_leaves_no_pit(make_stage, completion):
    frame = sc.render(sc.box(0.12, 0.07, 0.04), elevation_deg=90, target=(0.0, 0.0, 0.0), noise_m=0.0005)
    v, u = frame.points.pixels[:, 1], frame.points.pixels[:, 0]
    cv, cu = np.median(v), np.median(u)
    keep = (np.abs(v - cv) > 6) | (np.abs(u - cu) > 6)  # a 13 x 13 px hole in the depth (glossy dropout)
    frame.points = frame.points.model_copy(update={"points": frame.points.points[keep],
                                                   "pixels": frame.points.pixels[keep]})
    solid = _solid(make_stage, frame, depth_completion=completion)
    height = solid.occ.sum(axis=2)
    assert height[solid.occ.any(axis=2)].min() >= height.max() - 1  # no column sunk into the top
    out = _run(make_stage, frame, depth_completion=completion)
    assert out.n_parts == 1 and out.gamma is None


def test_layered_coacd_hulls_become_what_stands_on_each_part_of_the_table():
    # a flat knife: a 1-voxel blade slab under everything and a 5-voxel handle on its right;
    # CoACD answers in layers: the base slab, and the handle's upper part
    occ = np.zeros((10, 4, 6), bool)
    occ[:, :, 0] = True
    occ[6:, :, :5] = True
    base = np.array([[x, y, z] for x in (0, 10) for y in (0, 4) for z in (0, 1)], float)
    top = np.array([[x, y, z] for x in (6, 10) for y in (0, 4) for z in (1, 5)], float)
    groups = regroup(label_columns(occ, [base, top]), 2)
    assert len(np.unique(groups)) == 2
    assert (groups[:6] == groups[0, 0]).all() and (groups[6:] == groups[9, 0]).all()  # blade | handle


@pytest.mark.parametrize("elevation,azimuth", [(45, 100), (30, 60)])
def test_flat_knife_seen_obliquely_is_blade_and_handle(make_stage, elevation, azimuth):
    frame = sc.render(sc.knife(), elevation_deg=elevation, azimuth_deg=azimuth, noise_m=0.0003)
    out = _run(make_stage, frame)
    assert out.n_parts == 2
    by_handle = sorted(out.parts, key=lambda p: -_coverage(p, frame, "handle"))
    handle, blade = by_handle
    assert _coverage(handle, frame, "handle") > 0.9 and _coverage(handle, frame, "blade") < 0.1
    assert _coverage(blade, frame, "blade") > 0.85 and _coverage(blade, frame, "handle") < 0.1


def test_a_solid_parameter_misses_the_cache_and_a_merge_parameter_reuses_it(make_stage):
    frame = sc.render(sc.mug(), elevation_deg=45, azimuth_deg=30, noise_m=0.0005)
    kw = {"observation": frame.observation, "mask": frame.mask, "object_points": frame.points}
    first = make_stage("coacd_3d").run(**kw)
    before = coacd_runner.calls
    again = make_stage("coacd_3d", convex_fill=0.9, min_group_fraction=0.03).run(**kw)  # after CoACD only
    assert again.cached and coacd_runner.calls == before and again.trials[0].gamma == first.trials[0].gamma
    other = make_stage("coacd_3d", top_quantile=0.9).run(**kw)  # changes the solid, hence CoACD's input
    assert not other.cached and coacd_runner.calls > before
