"""Which depths the object points trust is the library's setting: the `masked_depth` plugin's
Params extend it with only the support plane fit's settings, and the library gives the
plugin's points from its settings alone."""
from __future__ import annotations

import typing

import numpy as np
import pytest
from pydantic import ValidationError

from shapegrasp.artifacts import CameraIntrinsics, ObjectMask
from shapegrasp.io import make_observation
from shapegrasp.perception.object_points import ObjectPointsSettings, fit_plane_outside_mask, object_points
from shapegrasp.registry import registry

K = CameraIntrinsics(fx=200.0, fy=200.0, cx=79.5, cy=59.5)
H, W = 120, 160
PLANE_FIT = ["plane_threshold_m", "plane_exclude_px", "min_plane_points", "min_plane_fraction"]


def _scene():
    """A fronto-parallel table (0.6 m) with a 40x30 px box (0.55 m) on it, a few flying pixels
    (between the box and the table) and one reflection far behind."""
    depth = np.full((H, W), 0.6, np.float32)
    mask = np.zeros((H, W), bool)
    mask[45:75, 60:100] = True
    depth[mask] = 0.55
    depth[50, 70] = depth[60, 80] = 0.565  # within the depth range, off their neighbours
    depth[65, 90] = 3.0
    return depth, mask


def test_the_plugin_extends_the_library_settings_with_only_the_plane_fit():
    P = registry("pointcloud").get("masked_depth").Params
    assert issubclass(P, ObjectPointsSettings)
    assert list(P.model_fields) == [*ObjectPointsSettings.model_fields, *PLANE_FIT]
    assert typing.get_type_hints(object_points)["p"] is ObjectPointsSettings


def test_the_library_gives_the_plugins_points_from_its_settings_alone(ctx):
    from support.plugins import build_plugin

    depth, mask = _scene()
    obs = make_observation(rgb=np.full((H, W, 3), 128, np.uint8), depth=depth, intrinsics=K, in_points=[(80, 60)],
                           object_name="box", task="pick up")
    staged = build_plugin("pointcloud", "masked_depth", context=ctx).run(
        observation=obs, mask=ObjectMask(mask=mask, method="given"))
    P = registry("pointcloud").get("masked_depth").Params()
    plane = fit_plane_outside_mask(mask, depth, K, exclude_px=P.plane_exclude_px, threshold_m=P.plane_threshold_m,
                                   min_fraction=P.min_plane_fraction, min_points=P.min_plane_points, seed=ctx.seed)
    alone = object_points(mask, depth, K, plane, ObjectPointsSettings())
    assert np.array_equal(alone.points, staged.points) and np.array_equal(alone.pixels, staged.pixels)
    assert (alone.n_outliers, alone.n_invalid) == (staged.n_outliers, staged.n_invalid) == (3, 0)
    # the settings given are the ones used: with flying pixels off only the reflection is an outlier
    assert object_points(mask, depth, K, plane, ObjectPointsSettings(flying_step_m=0.0)).n_outliers == 1


def test_the_settings_are_validated_and_frozen():
    with pytest.raises(ValidationError, match="outlier_percentile"):
        ObjectPointsSettings(outlier_percentile=50)
    with pytest.raises(ValidationError, match="plane_threshold_m"):
        ObjectPointsSettings(plane_threshold_m=0.01)  # the plane fit's setting is the plugin's
    with pytest.raises(ValidationError, match="frozen"):
        ObjectPointsSettings().flying_step_m = 0.0
    with pytest.raises(ValidationError, match="frozen"):
        registry("pointcloud").get("masked_depth").Params().plane_exclude_px = 3
