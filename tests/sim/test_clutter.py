"""Clutter: neighbours touch the object (a few mm at most) without overlapping it, stand clear
of the camera's side, are rendered and physical but are no part of the target's labels or
mask; with the defaults the scene has none and keeps its overhead camera."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from support.plugins import build_plugin, make_context

from shapegrasp.sim.clutter import (
    footprint,
    footprint_gap,
    hull_2d,
    place_neighbours,
    polygon_gap,
    simple_shape,
)
from shapegrasp.sim.object_spec import ObjectSpec, PartSpec

SQUARE = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])


def drill_spec() -> ObjectSpec:
    """A power-drill-like object of our own: body along x, a pistol grip below its back end
    (standing on the battery), the battery block on the table."""
    def box(name, centre, half, colour):
        return PartSpec(name=name, shape="box", size=half, position=centre, color=colour)

    return ObjectSpec(object_id="drill_t1", category="power drill", parts=[
        box("battery", (0.0, 0.0, 0.02), (0.045, 0.035, 0.02), (0.9, 0.45, 0.1)),
        box("grip", (0.0, 0.0, 0.075), (0.018, 0.016, 0.035), (0.1, 0.1, 0.1)),
        box("body", (0.04, 0.0, 0.13), (0.09, 0.025, 0.025), (0.9, 0.45, 0.1)),
        PartSpec(name="chuck", shape="cylinder", size=(0.015, 0.02), position=(0.15, 0.0, 0.13),
                 color=(0.3, 0.3, 0.3), material="metal")])


def test_polygon_gap_is_the_distance_or_minus_the_overlap():
    assert polygon_gap(SQUARE, SQUARE + [1.5, 0.0]) == pytest.approx(0.5)
    assert polygon_gap(SQUARE, SQUARE + [1.0, 1.0]) == pytest.approx(0.0, abs=1e-12)  # corners touch
    assert polygon_gap(SQUARE, SQUARE + [1.3, 1.4]) == pytest.approx(0.5)  # corner to corner
    assert polygon_gap(SQUARE, SQUARE + [0.75, 0.2]) == pytest.approx(-0.25)
    assert np.allclose(hull_2d(np.vstack([SQUARE, [[0.5, 0.5], [0.2, 0.9]]])), SQUARE)


def test_a_footprint_is_the_parts_outline_seen_from_above():
    fp = footprint(drill_spec(), (0.1, 0.2, 0.0), (np.cos(0.25), 0.0, 0.0, np.sin(0.25)))  # yaw 0.5 rad
    assert len(fp.hulls) == 4 and fp.top == pytest.approx(0.155)
    body = fp.hulls[2] - (0.1, 0.2)
    along = body @ np.array([np.cos(0.5), np.sin(0.5)])
    assert along.min() == pytest.approx(-0.05) and along.max() == pytest.approx(0.13)


def test_neighbours_touch_the_target_without_overlap_and_leave_the_camera_side_free():
    rng = np.random.default_rng(5)
    target = footprint(drill_spec(), (0.0, 0.0, 0.0), (1.0, 0.0, 0.0, 0.0))
    for trial in range(4):
        specs = [simple_shape(rng, k) for k in range(3)]
        placed = place_neighbours(rng, target, specs, gap_max_m=0.003, camera_azimuth_deg=90.0 * trial,
                                  clear_half_angle_deg=40.0, table_top_z=0.0)
        assert len(placed) >= 2
        fps = [footprint(s, pose[:3], pose[3:]) for s, pose, _ in placed]
        for (spec, pose, gap), fp in zip(placed, fps):
            assert 0.0 <= footprint_gap(target, fp) <= 0.003 + 1e-6
            assert gap == pytest.approx(footprint_gap(target, fp))
            d = fp.centre() - target.centre()
            side = (np.degrees(np.arctan2(d[1], d[0])) - 90.0 * trial + 180) % 360 - 180
            assert abs(side) > 20  # nothing right between the camera and the object
            assert pose[2] == pytest.approx(0.0005)
        for i in range(len(fps)):
            for j in range(i):
                assert footprint_gap(fps[i], fps[j]) > 0


def _scene(tmp_path: Path, **kw):
    ctx = make_context(tmp_path, seed=2)
    return build_plugin("scene", "sim", context=ctx, root={"object": "mug_02", "task": "pick up"},
                        **{"width": 200, "height": 150, **kw}).run()


@pytest.fixture(scope="module")
def cluttered(tmp_path_factory):
    return _scene(tmp_path_factory.mktemp("clutter"), camera_placement="orbit", camera_elevation_deg=50.0,
                  camera_azimuth_deg=30.0, clutter=2, clutter_from="mixed")


@pytest.mark.sim
@pytest.mark.slow
def test_settled_neighbours_touch_but_do_not_overlap_and_stay_out_of_the_labels(cluttered, tmp_path):
    obs, handle = cluttered["observation"], cluttered["simulation"]
    assert len(handle.clutter) == 2 and len(obs.source["clutter"]) == 2
    target = footprint(handle.object_spec, handle.object_pose[:3], handle.object_pose[3:])
    for c in handle.clutter:
        gap = footprint_gap(target, footprint(c.spec, c.pose[:3], c.pose[3:]))
        assert -0.0005 <= gap <= 0.005, c.spec.object_id  # touching or a few mm apart, after settling
    # the labels and the given mask are the target's parts only; the in-points are on it
    assert set(np.unique(obs.ground_truth.part_ids)) <= set(range(len(handle.object_spec.parts) + 1))
    assert np.array_equal(obs.given_mask, obs.ground_truth.part_ids > 0)
    assert all(obs.given_mask[v, u] for u, v in obs.in_points)
    # the neighbours are in the picture: the same view without them differs off the object
    bare = _scene(tmp_path, camera_placement="orbit", camera_elevation_deg=50.0, camera_azimuth_deg=30.0)
    assert bare["simulation"].clutter == [] and "clutter" not in bare["observation"].source
    off = ~obs.given_mask & ~bare["observation"].given_mask
    changed = np.abs(np.nan_to_num(obs.depth) - np.nan_to_num(bare["observation"].depth)) > 0.01
    assert (changed & off).sum() > 100
    assert np.any(np.abs(obs.rgb.astype(int) - bare["observation"].rgb.astype(int)).sum(-1)[off] > 30)


@pytest.mark.sim
@pytest.mark.slow
def test_the_executors_world_has_the_neighbours_and_the_hand_collides_with_them(cluttered):
    from shapegrasp.sim.scene_builder import GROUPS, HAND, build_world, pose_from_tuple

    handle = cluttered["simulation"]
    world = build_world(handle.object_spec, pose_from_tuple(handle.object_pose), timestep=handle.timestep,
                        render=False, clutter=[(c.spec, pose_from_tuple(c.pose)) for c in handle.clutter])
    assert [b.entity.name for b in world.clutter] == ["clutter_0", "clutter_1"]
    for body in world.clutter:
        for shape in body.get_collision_shapes():
            groups = shape.get_collision_groups()
            assert groups[1] & HAND and groups[0] == GROUPS["object"][0] and groups[3] == 0  # no target part
    for body, c in zip(world.clutter, handle.clutter):
        assert np.allclose(body.entity_pose.p, c.pose[:3], atol=1e-6)


@pytest.mark.sim
@pytest.mark.slow
def test_the_defaults_keep_the_overhead_camera_and_no_clutter(tmp_path):
    from shapegrasp.sim.camera import overhead_pose

    out = _scene(tmp_path)
    obs, handle = out["observation"], out["simulation"]
    assert np.array_equal(obs.camera_to_world, overhead_pose(handle.table_center_xy, handle.table_top_z, 0.6, 10.0))
    assert handle.clutter == [] and not {"camera", "clutter"} & set(obs.source)
    assert "clutter" not in handle.result_fields()["simulation"]
