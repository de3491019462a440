"""The simulation's settings belong to the library: the `sim` scene and the `jaco_sim` executor
take them as their Params, the library functions are typed with them, the episode, the motion
planning and the stereo sensor are made from them, and no default is written twice."""
from __future__ import annotations

import dataclasses
import typing

import numpy as np
import pytest
from pydantic import ValidationError

from shapegrasp.registry import registry
from shapegrasp.sim import catalog_scene
from shapegrasp.sim.arm_plan import MotionConfig
from shapegrasp.sim.camera import StereoSensor
from shapegrasp.sim.catalog_scene import CatalogSceneSettings, render_catalog_scene, view_angles_for
from shapegrasp.sim.grasp_plan import EpisodeConfig, GraspLiftSettings


def _scene(**kw) -> CatalogSceneSettings:
    return CatalogSceneSettings(object="mug", task="pick up", **kw)


def test_the_plugins_take_the_library_settings_as_params():
    assert registry("scene").get("sim").Params is CatalogSceneSettings
    assert registry("executor").get("jaco_sim").Params is GraspLiftSettings
    for fn in (view_angles_for, render_catalog_scene, catalog_scene._clutter, catalog_scene._stereo):
        assert typing.get_type_hints(fn)["p"] is CatalogSceneSettings, fn.__name__
    for fn in (EpisodeConfig.from_params, MotionConfig.from_params):
        assert typing.get_type_hints(fn)["p"] is GraspLiftSettings, fn.__qualname__


def test_no_default_the_settings_hold_is_written_again_in_the_dataclasses():
    from_settings = {EpisodeConfig: ("pregrasp_m", "lift_m", "grasp_depth_m", "table_clearance_m",
                                     "approach_speed", "hold_s", "success_rise_m", "ik_random_seeds",
                                     "keep_thumb_side", "frames"),
                     MotionConfig: ("plan_time_s", "voxel_m", "margin_m", "hand_margin_m", "mask_margin_px")}
    for cls, names in from_settings.items():
        fields = {f.name: f for f in dataclasses.fields(cls)}
        for name in names:
            assert fields[name].default is dataclasses.MISSING, f"{cls.__name__}.{name}"
            assert fields[name].default_factory is dataclasses.MISSING, f"{cls.__name__}.{name}"


def test_the_episode_and_the_motion_are_the_settings_given():
    s = GraspLiftSettings(pregrasp_m=0.15, hold_s=0.5, ik_random_seeds=3, keep_thumb_side=False, gif_frames=5,
                          plan_time_s=2.5, collision_voxel_m=0.01, collision_margin_m=0.02, hand_margin_m=0.004,
                          mask_margin_px=7)
    ep = EpisodeConfig.from_params(s)
    assert (ep.pregrasp_m, ep.hold_s, ep.ik_random_seeds, ep.keep_thumb_side, ep.frames) == (0.15, 0.5, 3, False, 5)
    assert (ep.lift_m, ep.grasp_depth_m, ep.table_clearance_m) == (s.lift_m, s.grasp_depth_m, s.table_clearance_m)
    assert EpisodeConfig.from_params(s, frames=0, lift_m=0.2).frames == 0
    assert EpisodeConfig.from_params(GraspLiftSettings()).frames == GraspLiftSettings().gif_frames
    m = MotionConfig.from_params(s)
    assert (m.plan_time_s, m.voxel_m, m.margin_m, m.hand_margin_m, m.mask_margin_px) == (2.5, 0.01, 0.02, 0.004, 7)


def test_the_stereo_sensor_is_the_scenes_settings():
    s = _scene(dropout_glossy=0.2, dropout_metal=0.3, dropout_glass=0.9, glass_see_through=0.1,
               stereo_baseline_m=0.05, dropout_blob_px=0.0)
    assert s.stereo_sensor() == StereoSensor(dropout_glossy=0.2, dropout_metal=0.3, dropout_glass=0.9,
                                             glass_see_through=0.1, baseline_m=0.05, blob_px=0.0)
    default = _scene().stereo_sensor()
    assert (default.baseline_m, default.blob_px) == (_scene().stereo_baseline_m, _scene().dropout_blob_px)


def test_the_settings_are_validated_and_frozen():
    with pytest.raises(ValidationError, match="camera_placement=orbit"):
        _scene(camera_elevation_deg=45)
    with pytest.raises(ValidationError, match="0 < low <= high <= 90"):
        _scene(camera_placement="orbit", camera_elevation_range_deg=(70, 30))
    with pytest.raises(ValidationError, match="clutterr"):
        _scene(clutterr=2)
    with pytest.raises(ValidationError, match="frozen"):
        _scene().clutter = 2
    with pytest.raises(ValidationError, match="collision_voxel_m"):
        GraspLiftSettings(collision_voxel_m=0.001)
    with pytest.raises(ValidationError, match="pregrasp"):
        GraspLiftSettings(pregrasp=0.1)
    with pytest.raises(ValidationError, match="frozen"):
        GraspLiftSettings().retries = 2


@pytest.mark.sim
def test_the_library_renders_the_plugins_scene_from_its_settings_alone(ctx):
    from shapegrasp_plugins.scene.sim import catalog_object

    from support.plugins import build_plugin

    over = {"width": 96, "height": 72, "seed": 3}
    staged = build_plugin("scene", "sim", context=ctx, object="mug_01", task="pick up the mug", **over).run()
    spec, name, task = catalog_object("mug_01", "pick up the mug", 3)
    obs, handle, _ = render_catalog_scene(spec, name, task, CatalogSceneSettings(
        object="mug_01", task="pick up the mug", **over), 3)
    assert np.array_equal(obs.depth, staged["observation"].depth, equal_nan=True)
    assert np.array_equal(obs.given_mask, staged["observation"].given_mask) and obs.given_mask.any()
    assert handle.object_pose == staged["simulation"].object_pose
