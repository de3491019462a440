"""The decompositions own their settings: typed, validated, frozen, each default written once;
the decomposer plugins take them as their Params, and the library runs from them alone."""
from __future__ import annotations

import typing

import pytest
from pydantic import ValidationError

import support.decomp_scenes as scenes
from shapegrasp.decomposition.mask_decomposition import MaskDecompositionSettings, decompose_mask
from shapegrasp.decomposition.point_decomposition import (PointDecompositionSettings, decompose_points,
                                                          voxel_solid)
from shapegrasp.decomposition.settings import CoacdSearchParams
from shapegrasp.registry import registry


@pytest.mark.parametrize("plugin,settings,functions", [
    ("coacd_2d", MaskDecompositionSettings, [decompose_mask]),
    ("coacd_3d", PointDecompositionSettings, [decompose_points, voxel_solid]),
])
def test_each_decomposer_takes_its_library_settings_as_params(plugin, settings, functions):
    assert registry("decomposer").get(plugin).Params is settings
    for fn in functions:
        assert typing.get_type_hints(fn)["p"] is settings, fn.__name__


@pytest.mark.parametrize("settings", [MaskDecompositionSettings, PointDecompositionSettings])
def test_no_setting_restates_a_default_of_the_shared_search(settings):
    own = settings.__dict__.get("__annotations__", {})
    base = CoacdSearchParams.model_fields
    restated = [k for k in own if k in base and settings.model_fields[k].default == base[k].default]
    assert restated == []


def test_the_settings_are_validated_and_frozen():
    with pytest.raises(ValidationError, match="thickness"):
        MaskDecompositionSettings(thickness=0)
    with pytest.raises(ValidationError, match="gamma_stat"):
        MaskDecompositionSettings(gamma_stat=0.1)  # a typo is an error, not a silent default
    with pytest.raises(ValidationError, match="part_outline"):
        PointDecompositionSettings(part_outline="hull")
    s = PointDecompositionSettings()
    with pytest.raises(ValidationError, match="frozen"):
        s.convex_fill = 0.5
    assert (MaskDecompositionSettings().gamma_start, s.gamma_start) == (0.15, 0.2)  # each its own schedule


def test_the_2d_library_gives_the_plugins_result_from_its_settings_alone(make_stage):
    obs, mask, _ = scenes.frame(scenes.t_shape())
    pixels = mask.for_image(obs.width, obs.height)
    alone, _ = decompose_mask(pixels, MaskDecompositionSettings(cache=False), None)
    staged = make_stage("coacd_2d", cache=False).run(observation=obs, mask=mask)
    assert alone.n_parts == staged.n_parts == 2
    assert [p.polygon_px for p in alone.parts] == [p.polygon_px for p in staged.parts]
    started, _ = decompose_mask(pixels, MaskDecompositionSettings(cache=False, gamma_start=0.05), None)
    assert started.trials[0].gamma == 0.05  # the settings given are the ones used


def test_the_3d_library_runs_from_its_settings_alone():
    obs, mask, op = scenes.frame(scenes.t_shape(), noise_m=0.001)
    points, pixels = op.valid()
    out, _ = decompose_points(mask.for_image(obs.width, obs.height), points, pixels, op.support_plane,
                              obs.intrinsics, PointDecompositionSettings(cache=False), None)
    assert out.source == "3d" and out.available and out.n_parts == 2
    few, _ = decompose_points(mask.for_image(obs.width, obs.height), points[:40], pixels[:40], op.support_plane,
                              obs.intrinsics, PointDecompositionSettings(cache=False), None)
    assert not few.available and "need 50" in few.reason  # min_points' default
