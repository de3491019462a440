"""The orbit camera: elevation and azimuth give the optical axis' angle with the table and the
side it looks from, world up is image up, SAPIEN renders what the pose says; the scene's
parameters draw the view per (seed, object) and refuse inconsistent settings in one line;
the default scene keeps its overhead camera."""
from __future__ import annotations

import numpy as np
import pytest

from shapegrasp.sim.camera import intrinsics_for, orbit_pose, overhead_pose, view_angles

TARGET = np.array([0.02, -0.03, 0.04])


def _project(c2w, intr, p_world):
    p = (np.linalg.inv(c2w) @ np.append(p_world, 1.0))[:3]
    return intr.project(p[None])[0], p[2]


@pytest.mark.parametrize("elevation,azimuth", [(30, 0), (45, 30), (60, 135), (75, 250), (89.5, 300), (90, 10)])
def test_elevation_is_the_optical_axis_angle_with_the_table_and_world_up_is_image_up(elevation, azimuth):
    c2w = orbit_pose(TARGET, elevation, azimuth, 0.6)
    R = c2w[:3, :3]
    assert np.allclose(R.T @ R, np.eye(3), atol=1e-12) and np.linalg.det(R) == pytest.approx(1.0)
    z = R[:, 2]
    table_angle = np.degrees(np.arcsin(-z[2]))  # the optical axis against the plane z = const
    assert table_angle == pytest.approx(elevation, abs=1e-9)
    assert np.linalg.norm(c2w[:3, 3] - TARGET) == pytest.approx(0.6)
    e, a = view_angles(c2w)
    assert e == pytest.approx(elevation, abs=1e-9)
    if elevation < 90:
        assert (a - azimuth + 180) % 360 - 180 == pytest.approx(0.0, abs=1e-9)
        # the camera stands on the azimuth's side of the target
        foot = c2w[:3, 3] - TARGET
        assert np.degrees(np.arctan2(foot[1], foot[0])) % 360 == pytest.approx(azimuth % 360, abs=1e-9)
    intr = intrinsics_for(320, 240, 45.0)
    (u0, v0), depth = _project(c2w, intr, TARGET)
    assert (u0, v0) == pytest.approx((intr.cx, intr.cy), abs=1e-9) and depth == pytest.approx(0.6)
    (u1, v1), _ = _project(c2w, intr, TARGET + [0.0, 0.0, 0.05])  # 5 cm straight up
    assert u1 == pytest.approx(u0, abs=1e-6)  # a vertical line stays vertical in the image
    if elevation < 90:
        assert v1 < v0  # ... and points up
    assert R[2, 1] <= 1e-12  # the image's down axis (y) has no upward world component


def test_straight_down_the_image_down_axis_points_along_the_azimuth():
    c2w = orbit_pose(TARGET, 90.0, 90.0, 0.5)
    assert np.allclose(c2w[:3, 2], [0, 0, -1]) and np.allclose(c2w[:3, 1], [0, 1, 0], atol=1e-12)


def test_the_overhead_default_is_the_old_tilted_pose():
    c2w = overhead_pose((0.0, 0.0), 0.0, 0.6, 10.0)
    assert view_angles(c2w) == pytest.approx((80.0, 0.0))
    # image down points towards the robot (-x) there, kept as it was for the existing numbers
    assert c2w[2, 3] == pytest.approx(0.6) and np.allclose(c2w[:3, 1], [-np.cos(np.radians(10)), 0, np.sin(np.radians(10))])


def _sim_scene():
    """The `sim` scene plugin's class, as the registry loads it."""
    from shapegrasp.registry import registry

    return registry("scene").get("sim")


def _params(**kw):
    return _sim_scene().Params(object="mug", task="pick up", **kw)


def test_view_angles_are_drawn_per_seed_and_object_in_the_range_unless_given():
    from shapegrasp.sim.catalog_scene import view_angles_for

    p = _params(camera_placement="orbit")
    draws = {oid: view_angles_for(p, 0, oid) for oid in ("mug_01", "mug_02", "hammer_01", "pitcher_01", "pan_01")}
    assert all(30 <= e <= 75 and 0 <= a < 360 for e, a in draws.values())
    assert len({round(e, 6) for e, _ in draws.values()}) == len(draws)  # objects differ
    assert view_angles_for(p, 0, "mug_01") == draws["mug_01"]  # the same scene again
    assert view_angles_for(p, 1, "mug_01") != draws["mug_01"]  # another seed, another view
    fixed = _params(camera_placement="orbit", camera_elevation_deg=50, camera_azimuth_deg=370)
    assert view_angles_for(fixed, 0, "mug_01") == pytest.approx((50.0, 10.0))
    narrow = _params(camera_placement="orbit", camera_elevation_range_deg=(40, 40))
    assert view_angles_for(narrow, 3, "mug_01")[0] == pytest.approx(40.0)


def test_inconsistent_camera_settings_fail_in_one_line():
    from shapegrasp.errors import ConfigError

    SimScene = _sim_scene()

    raw = {"object": "mug", "task": "pick up"}
    with pytest.raises(ConfigError, match="camera_placement=orbit") as exc:
        SimScene.parse_params({**raw, "camera_elevation_deg": 45}, "scene")
    assert "\n" not in str(exc.value)
    with pytest.raises(ConfigError, match="0 < low <= high <= 90"):
        SimScene.parse_params({**raw, "camera_placement": "orbit", "camera_elevation_range_deg": [70, 30]}, "scene")
    with pytest.raises(ConfigError, match="camera_elevation_deg"):
        SimScene.parse_params({**raw, "camera_placement": "orbit", "camera_elevation_deg": 120}, "scene")


@pytest.mark.sim
def test_sapien_renders_the_orbit_view_the_pose_describes():
    """A 10 cm pole on the table seen at 40 degrees: its top's and its foot's projections lie on
    its pixels, top above foot, and the table's depth is the plane's."""
    import sapien

    from shapegrasp.sim.camera import Camera, plane_depth
    from shapegrasp.sim.object_spec import ObjectSpec, PartSpec
    from shapegrasp.sim.scene_builder import build_world

    pole = ObjectSpec(object_id="pole_01", category="pole", parts=[
        PartSpec(name="pole", shape="box", size=(0.01, 0.01, 0.05), position=(0.0, 0.0, 0.05))])
    world = build_world(pole, sapien.Pose([0.0, 0.0, 0.0]), timestep=1 / 250)
    c2w = orbit_pose((0.0, 0.0, 0.05), 40.0, 120.0, 0.5)
    cam = Camera(world.scene, c2w, 160, 120, 45.0)
    frame = cam.render()
    ids = np.isin(frame.shape_ids, list(world.render_ids))
    (ut, vt), _ = _project(c2w, cam.intrinsics, np.array([0.0, 0.0, 0.095]))
    (uf, vf), _ = _project(c2w, cam.intrinsics, np.array([0.0, 0.0, 0.005]))
    assert ids[int(round(vt)), int(round(ut))] and ids[int(round(vf)), int(round(uf))]
    assert vt < vf - 10 and abs(ut - uf) < 1.0
    rows = np.nonzero(ids.any(axis=1))[0]
    assert rows.min() < vt < vf < rows.max() + 1
    table = ~ids & np.isfinite(frame.depth)
    plane = plane_depth(cam.intrinsics, c2w, frame.depth.shape, 0.0)
    assert np.nanmax(np.abs(frame.depth[table] - plane[table])) < 2e-3
