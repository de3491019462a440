"""The passive-stereo depth model: material dropout, see-through glass, occlusion at edges, seeding."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from shapegrasp.artifacts.observation import CameraIntrinsics
from support.sim_objects import stereo_sensor
from shapegrasp.sim.camera import StereoSensor, intrinsics_for, look_at, occlusion_band, plane_depth, stereo_depth
from shapegrasp.sim.object_spec import MATERIALS

W, H = 160, 120
MATTE, GLOSSY, METAL, GLASS = (MATERIALS.index(m) for m in ("matte", "glossy", "metal", "glass"))


def _straight_down(height: float = 0.6) -> np.ndarray:
    return look_at([0.0, 0.0, height], [0.0, 0.0, 0.0])


def _frame():
    """A table 0.6 m below a straight-down camera with a 3 cm high object: left half matte,
    right half split into metal and glass."""
    K = intrinsics_for(W, H, 45.0)
    depth = np.full((H, W), 0.6, np.float32)
    materials = np.full((H, W), MATTE, np.int64)
    depth[30:90, 30:130] = 0.57
    materials[30:90, 80:105] = METAL
    materials[30:90, 105:130] = GLASS
    return K, depth, materials


def _run(sensor: StereoSensor, seed: int = 0):
    K, depth, materials = _frame()
    out, counts = stereo_depth(depth, materials, sensor, intrinsics=K, camera_to_world=_straight_down(),
                               table_top_z=0.0, rng=np.random.default_rng(seed))
    return depth, materials, out, counts


def test_dropout_follows_the_material():
    depth, materials, out, counts = _run(stereo_sensor(baseline_m=0.0))
    nan = np.isnan(out)
    obj = depth < 0.59
    assert not nan[obj & (materials == MATTE)].any()  # matte: all valid
    assert not nan[~obj].any()  # the matte table too
    assert 0.25 < nan[materials == METAL].mean() < 0.55  # metal: 0.4 of it missing
    assert nan[materials == GLASS].mean() > 0.65  # glass: mostly missing (0.8)
    assert counts["material_dropout_px"] == int(nan.sum())


def test_valid_glass_pixels_may_read_the_table_behind():
    depth, materials, out, counts = _run(stereo_sensor(baseline_m=0.0, dropout_metal=0.0, dropout_glass=0.0,
                                                      glass_see_through=0.5))
    glass = materials == GLASS
    through = glass & (np.abs(out - 0.6) < 1e-5)
    assert 0.3 < through.sum() / glass.sum() < 0.7
    assert np.allclose(out[glass & ~through], 0.57)  # the rest reads the glass surface
    assert counts["see_through_px"] == int(through.sum())
    assert np.array_equal(out[~glass], depth[~glass])


def test_blobs_are_spatially_correlated():
    """Matching works on windows: a missing pixel's neighbour is missing more often than the base rate."""
    for blob_px, correlated in ((2.0, True), (0.0, False)):
        _, materials, out, _ = _run(stereo_sensor(baseline_m=0.0, dropout_metal=0.4, blob_px=blob_px))
        nan = np.isnan(out)[30:90, 80:105]
        both = (nan[:, 1:] & nan[:, :-1]).sum() / max(nan[:, :-1].sum(), 1)
        assert (both > 0.7) == correlated, both


def test_occlusion_band_left_of_near_edges():
    K, depth, _ = _frame()
    band = occlusion_band(depth, K.fx, 0.02)
    expected = K.fx * 0.02 * (1 / 0.57 - 1 / 0.6)  # disparity step, pixels (~0.5)
    assert band[60, 29] == pytest.approx(expected, rel=1e-6)  # background just left of the object
    assert band[60, 130] == 0.0  # right of it the background is seen by both cameras
    assert band[60, 31:129].max() < 1e-9 and band[10, :].max() < 1e-9  # open surfaces
    far = depth.copy()
    far[30:90, 30:130] = 0.40  # a taller object hides a wider band: over 2 pixels
    wide = occlusion_band(far, K.fx, 0.02)[60, :30]
    step = K.fx * 0.02 * (1 / 0.40 - 1 / 0.6)
    assert step > 2 and wide.sum() == pytest.approx(step, rel=1e-6)
    assert (wide == 1.0).sum() == int(step) and wide[-1] == 1.0


def test_seeded_and_deterministic():
    sensor = stereo_sensor()
    a, b, c = _run(sensor, 5)[2], _run(sensor, 5)[2], _run(sensor, 6)[2]
    assert np.array_equal(a, b, equal_nan=True)
    assert not np.array_equal(a, c, equal_nan=True)


def test_a_perfect_sensor_changes_nothing():
    depth, _, out, counts = _run(stereo_sensor(dropout_glossy=0, dropout_metal=0, dropout_glass=0,
                                              glass_see_through=0, baseline_m=0))
    assert np.array_equal(out, depth) and out is not depth
    assert counts == {"material_dropout_px": 0, "see_through_px": 0, "occluded_px": 0}


def test_plane_depth_of_a_tilted_camera():
    K = CameraIntrinsics(fx=100.0, fy=100.0, cx=79.5, cy=59.5)
    c2w = look_at([0.1, 0.0, 0.6], [0.0, 0.0, 0.0])
    z = plane_depth(K, c2w, (H, W), 0.0)
    v, u = 60, 80
    ray = np.array([(u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0]) * z[v, u]
    assert (c2w[:3, :3] @ ray + c2w[:3, 3])[2] == pytest.approx(0.0, abs=1e-6)
    up = look_at([0.0, 0.0, 0.6], [0.0, 0.0, 1.0], image_down_hint=(1.0, 0.0, 0.0))
    assert np.isnan(plane_depth(K, up, (H, W), 0.0)).all()  # looking away from the plane


# --- the `sim` scene plugin ---------------------------------------------------------------

def _scene(tmp_path: Path, obj: str, **kw):
    from support.plugins import build_plugin, make_context

    return build_plugin("scene", "sim", context=make_context(tmp_path, seed=1),
                        root={"object": obj, "task": "hand over"}, **{"width": W, "height": H, **kw}).run()


@pytest.mark.sim
@pytest.mark.slow
def test_sim_scene_wine_bottle_glass_loses_depth_and_cork_keeps_it(tmp_path):
    obs = _scene(tmp_path, "wine_bottle_01")["observation"]
    gt = obs.ground_truth
    names = {n: k for k, n in gt.part_names.items()}
    nan = np.isnan(obs.depth)
    glass = gt.part_ids == names["body"]
    cork = gt.part_ids == names["cork"]
    assert glass.sum() > 200 and cork.sum() > 10
    assert nan[glass].mean() > 0.65
    assert nan[cork].mean() < 0.2  # matte: only the occlusion band at its edge
    assert obs.source["depth_model"] == "stereo" and obs.source["material_dropout_px"] > 0
    again = _scene(tmp_path, "wine_bottle_01")["observation"]
    assert np.array_equal(again.depth, obs.depth, equal_nan=True)


@pytest.mark.sim
@pytest.mark.slow
def test_sim_scene_ideal_depth_is_the_render_plus_noise(tmp_path):
    """``depth_model=ideal`` is the renderer's depth with the seeded range noise, untouched by the sensor model."""
    ideal = _scene(tmp_path, "wine_bottle_01", depth_model="ideal")["observation"]
    clean = _scene(tmp_path, "wine_bottle_01", depth_model="ideal", depth_noise_m=0.0)["observation"]
    assert not np.isnan(clean.depth[clean.given_mask]).any()
    scale = (np.nan_to_num(clean.depth, nan=0.0) / 0.6) ** 2
    noise = np.random.default_rng([1, 1]).normal(0.0, 0.001, clean.depth.shape) * scale
    assert np.array_equal(ideal.depth, (clean.depth + noise).astype(np.float32), equal_nan=True)
    assert ideal.source["depth_model"] == "ideal" and "material_dropout_px" not in ideal.source
