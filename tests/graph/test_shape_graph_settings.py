"""The shape graph's settings belong to the library: the plugin takes them as its Params, and
the library builds the same graph from them alone."""
from __future__ import annotations

import typing

import pytest
from pydantic import ValidationError

from shapegrasp.registry import registry
from shapegrasp.shapes.graph_builder import ShapeGraphSettings, build_shape_graph
from shapegrasp.shapes.synthetic import FlatPart, rectangle_m, render_flat_parts
from support.plugins import build_plugin


def _hammer():
    return render_flat_parts([FlatPart(rectangle_m(0.10, 0.02, 0.0), 0.02, (220, 20, 20)),
                              FlatPart(rectangle_m(0.04, 0.04, 0.0, (0.07, 0.0)), 0.02, (20, 20, 220))],
                             distance=0.52)


def _graph(scene, settings):
    return build_shape_graph(scene.observation, scene.mask, scene.object_points, scene.parts, settings)


def test_the_plugin_takes_the_library_settings_as_params():
    assert registry("graph").get("shape_graph").Params is ShapeGraphSettings
    assert typing.get_type_hints(build_shape_graph)["p"] is ShapeGraphSettings


def test_the_library_gives_the_plugins_graph_from_its_settings_alone(ctx):
    sc = _hammer()
    staged = build_plugin("graph", "shape_graph", context=ctx).run(
        observation=sc.observation, mask=sc.mask, object_points=sc.object_points, parts=sc.parts)
    alone = _graph(sc, ShapeGraphSettings())
    assert alone.model_dump() == staged.model_dump() and alone.metric and len(alone.edges) == 1
    no_cm = _graph(sc, ShapeGraphSettings(min_points=10**6))  # the settings given are the ones used
    assert not no_cm.metric and all(n.length_cm is None for n in no_cm.nodes)


def test_the_settings_are_validated_and_frozen():
    with pytest.raises(ValidationError, match="extent_trim"):
        ShapeGraphSettings(extent_trim=0.5)
    with pytest.raises(ValidationError, match="epsilonn"):
        ShapeGraphSettings(epsilonn=0.1)
    with pytest.raises(ValidationError, match="frozen"):
        ShapeGraphSettings().epsilon = 0.2
