"""The depth_plane segmentation's settings belong to the library: the `depth_plane` segmenter's
Params are them (a subclass with no field of its own), and the library segments a frame from
them alone exactly as the plugin does."""
from __future__ import annotations

import typing

import numpy as np
import pytest
from pydantic import ValidationError

from shapegrasp.errors import InputError
from shapegrasp.io import make_observation
from shapegrasp.perception.depth_plane_settings import DepthPlaneSettings
from shapegrasp.perception.depth_segment import segment_by_colour, segment_by_depth_plane
from shapegrasp.perception.flat_seed import flat_region
from shapegrasp.perception.seams import grow_object
from shapegrasp.registry import registry


def _params():
    return registry("segmenter").get("depth_plane").Params


def _obs(frame, in_points, depth=None):
    return make_observation(rgb=frame.rgb, depth=frame.depth if depth is None else depth,
                            intrinsics=frame.intrinsics, in_points=[tuple(p) for p in in_points],
                            object_name="hammer", task="hand over")


def test_the_plugin_takes_the_library_settings_as_params():
    P = _params()
    assert issubclass(P, DepthPlaneSettings)
    assert list(P.model_fields) == list(DepthPlaneSettings.model_fields)  # no field of its own, same order
    assert P.model_json_schema()["title"] == "Params"
    assert P(depth_step_m=0.02).model_dump() == DepthPlaneSettings(depth_step_m=0.02).model_dump()
    for fn in (segment_by_depth_plane, segment_by_colour, grow_object, flat_region):
        assert typing.get_type_hints(fn)["s"] is DepthPlaneSettings


def _same(staged, alone):
    assert np.array_equal(staged["mask"].mask, alone.mask)
    assert (staged["mask"].method, staged["mask"].notes) == (alone.method, alone.notes)


def test_the_library_segments_the_plugins_mask_from_its_settings_alone(build, ctx, clutter):
    frame, request = clutter
    plugin = build("segmenter", "depth_plane")
    assert plugin.params.model_dump() == DepthPlaneSettings().model_dump()  # the config changes no default
    staged = plugin.run(observation=_obs(frame, request["in_points"]))
    alone = segment_by_depth_plane(frame.rgb, frame.depth, frame.intrinsics, [tuple(p) for p in request["in_points"]],
                                   DepthPlaneSettings(), seed=ctx.seed)
    _same(staged, alone)
    assert alone.method == "depth_plane" and alone.mask.sum() > 0
    assert staged["support_plane"].coefficients == alone.plane.as_list()
    # the settings given are the ones used: a least mask area above this one makes it an error
    with pytest.raises(InputError, match="min_area_px"):
        segment_by_depth_plane(frame.rgb, frame.depth, frame.intrinsics, [tuple(p) for p in request["in_points"]],
                               DepthPlaneSettings(min_area_px=int(alone.mask.sum()) + 1), seed=ctx.seed)


def test_the_library_segments_on_colour_alone_as_the_plugin_does(build, ctx, clutter):
    frame, request = clutter
    no_depth = np.full(frame.depth.shape, np.nan, np.float32)
    staged = build("segmenter", "depth_plane").run(observation=_obs(frame, request["in_points"], no_depth))
    alone = segment_by_depth_plane(frame.rgb, no_depth, frame.intrinsics, [tuple(p) for p in request["in_points"]],
                                   DepthPlaneSettings(), seed=ctx.seed)
    _same(staged, alone)
    assert alone.method == "depth_plane/colour_only"


def test_the_settings_are_validated_and_frozen():
    with pytest.raises(ValidationError, match="grazing_cos"):
        DepthPlaneSettings(grazing_cos=1.0)
    with pytest.raises(ValidationError, match="max_planes"):
        _params()(max_planes=0)
    with pytest.raises(ValidationError, match="depth_stepm"):
        DepthPlaneSettings(depth_stepm=0.02)
    with pytest.raises(ValidationError, match="frozen"):
        DepthPlaneSettings().depth_step_m = 0.02
    with pytest.raises(ValidationError, match="frozen"):
        _params()().use_given_mask = False
