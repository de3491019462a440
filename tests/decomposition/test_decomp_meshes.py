"""The meshes handed to CoACD: the 2D slab and the 3D voxel solid."""
from __future__ import annotations

import cv2
import numpy as np
import pytest
import trimesh
from shapely.geometry import Polygon

import support.decomp_scenes as scenes
from shapegrasp.decomposition.point_decomposition import voxel_solid
from shapegrasp.decomposition.voxel_mesh import boundary_mesh, make_well_composed
from shapegrasp.decomposition.mask_polygon import mask_to_polygon
from shapegrasp.decomposition.slab_mesh import slab_mesh
from shapegrasp.errors import InputError


def _mesh(v, f) -> trimesh.Trimesh:
    return trimesh.Trimesh(v, f, process=False)


def test_slab_of_t_polygon_is_watertight_and_has_its_area():
    t = Polygon([(0, 0), (15, 0), (15, 70), (50, 70), (50, 100), (-35, 100), (-35, 70), (0, 70)])
    slab = slab_mesh(t, thickness=0.05)
    mesh = _mesh(slab.vertices, slab.faces)
    assert mesh.is_watertight and mesh.is_winding_consistent
    area_units = mesh.volume / 0.05
    assert area_units * slab.scale ** 2 == pytest.approx(t.area, rel=1e-6)
    assert len(slab.vertices) == 2 * 8  # one vertex per corner, top and bottom: no per-pixel mesh
    corners = slab.to_pixels(slab.vertices[:8])
    assert np.allclose(sorted(map(tuple, corners.round(6))), sorted(t.exterior.coords[:-1]))


def test_slab_keeps_a_real_hole_and_stays_watertight():
    m = np.zeros((240, 320), np.uint8)
    cv2.circle(m, (140, 120), 70, 1, -1)
    cv2.ellipse(m, (230, 120), (45, 35), 0, 0, 360, 1, 14)  # a mug handle: a loop
    shape = mask_to_polygon(m.astype(bool))
    assert sum(len(p.interiors) for p in shape.geoms) == 1
    slab = slab_mesh(shape)
    mesh = _mesh(slab.vertices, slab.faces)
    assert mesh.is_watertight and mesh.is_winding_consistent
    assert mesh.volume / slab.thickness * slab.scale ** 2 == pytest.approx(shape.area, rel=1e-6)
    assert abs(shape.area - m.sum()) / m.sum() < 0.05


def test_tiny_holes_are_filled():
    m = np.zeros((120, 160), bool)
    m[20:100, 20:140] = True
    m[50:52, 60:62] = False  # 4 px of segmentation noise
    shape = mask_to_polygon(m)
    assert sum(len(p.interiors) for p in shape.geoms) == 0


def test_empty_mask_is_an_input_error():
    with pytest.raises(InputError, match="empty"):
        mask_to_polygon(np.zeros((40, 40), bool))


def _solid(make_stage, obs, mask, op, plane="given", **params):
    p = make_stage("coacd_3d", **params).params
    points, pixels = op.valid()
    return voxel_solid(mask.mask, points, pixels, op.support_plane if plane == "given" else plane,
                       obs.intrinsics, p)


def _closed_manifold(v, f, volume):
    mesh = _mesh(v, f)
    _, counts = np.unique(np.sort(mesh.edges, axis=1), axis=0, return_counts=True)
    assert set(counts.tolist()) == {2}  # every edge shared by exactly two faces
    assert mesh.is_watertight and mesh.is_winding_consistent
    assert mesh.volume == pytest.approx(volume)
    return mesh


@pytest.mark.parametrize("hm", [scenes.t_shape(), scenes.step(), scenes.rectangle()], ids=["t", "step", "rect"])
def test_3d_solid_is_a_closed_manifold_standing_on_the_plane(make_stage, hm):
    obs, mask, op = scenes.frame(hm, noise_m=0.001)
    solid = _solid(make_stage, obs, mask, op)
    _closed_manifold(solid.vertices, solid.faces, solid.occ.sum())
    cam = solid.frame.to_camera(solid.vertices)
    assert cam[:, 2].max() == pytest.approx(scenes.TABLE_Z, abs=1e-6)  # bottom on the table
    assert scenes.TABLE_Z - cam[:, 2].min() == pytest.approx(hm.max(), abs=solid.frame.voxel)
    assert len(solid.faces) < 20000  # voxel columns, not a mesh per point


def test_well_composed_voxel_sets_give_closed_manifolds():
    rng = np.random.default_rng(0)
    for _ in range(10):  # random sets are full of edge- and vertex-only contacts
        raw = rng.random((7, 6, 5)) < 0.5
        occ = make_well_composed(raw)
        assert (occ >= raw).all()  # the set only grows
        v, f = boundary_mesh(occ)
        _closed_manifold(v, f, occ.sum())


def test_3d_solid_without_support_plane_uses_the_camera_axis(make_stage):
    obs, mask, op = scenes.frame(scenes.step(), noise_m=0.0)
    solid = _solid(make_stage, obs, mask, op, plane=None)
    assert any("camera axis" in n for n in solid.frame.notes)
    _closed_manifold(solid.vertices, solid.faces, solid.occ.sum())
    tops = solid.occ.any(axis=2) * (solid.occ.sum(axis=2))
    assert len(np.unique(tops[tops > 0])) >= 2  # both levels survive
