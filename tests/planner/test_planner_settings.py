"""The grasp planners' settings belong to the library: the plugins take them as their Params, and
the library plans the same grasps from them alone."""
from __future__ import annotations

import typing

import numpy as np
import pytest
from pydantic import ValidationError

from shapegrasp.artifacts import PartReasoning
from shapegrasp.grasping.part_samples import neighbour_samples, object_samples
from shapegrasp.grasping.six_dof import SixDofSettings, plan_six_dof_grasps, robot_reach
from shapegrasp.grasping.top_down import TopDownSettings, plan_top_down_grasp
from shapegrasp.plugin import RobotSpec
from shapegrasp.registry import registry
from shapegrasp.shapes.graph_builder import ShapeGraphSettings, build_shape_graph
from shapegrasp.shapes.synthetic import FlatPart, rectangle_m, render_flat_parts
from support.plugins import build_plugin, make_context

# a camera 0.52 m above the table looking straight down (OpenCV axes; world z up)
DOWN = np.array([[1.0, 0, 0, 0], [0, -1.0, 0, 0], [0, 0, -1.0, 0.52], [0, 0, 0, 1.0]])
BASE = (-0.5, 0.0, 0.0)  # the robot base, world frame


@pytest.fixture
def ctx(tmp_path):
    return make_context(tmp_path, write_pictures=False)


@pytest.fixture(scope="module")
def hammer():
    """A 10 x 2 cm red handle and a 4 x 4 cm blue head, 2 cm tall; the graph and a ranking,
    handle first."""
    sc = render_flat_parts([FlatPart(rectangle_m(0.10, 0.02, 0.0), 0.02, (220, 20, 20)),
                            FlatPart(rectangle_m(0.04, 0.04, 0.0, (0.07, 0.0)), 0.02, (20, 20, 220))],
                           distance=0.52, camera_to_world=DOWN)
    graph = build_shape_graph(sc.observation, sc.mask, sc.object_points, sc.parts, ShapeGraphSettings())
    handle = min(graph.nodes, key=lambda n: n.centroid_px[0]).id  # the handle lies left of the head
    ranking = [handle] + [n for n in graph.node_ids if n != handle]
    reasoning = PartReasoning(labels={n: "handle" if n == handle else "head" for n in graph.node_ids},
                              scores={n: 1.0 - 0.5 * i for i, n in enumerate(ranking)}, ranking=ranking,
                              backend="test")
    return sc, graph, reasoning


def _staged(ctx, hammer, option, **over):
    sc, graph, reasoning = hammer
    return build_plugin("planner", option, context=ctx, **over).run(
        observation=sc.observation, graph=graph, reasoning=reasoning, object_points=sc.object_points, mask=sc.mask)


def _top_down(ctx, hammer, settings):
    sc, graph, reasoning = hammer
    return plan_top_down_grasp(sc.observation, graph, reasoning, sc.object_points, sc.mask, ctx.robot, settings)


def _six_dof(ctx, hammer, settings):
    sc, graph, reasoning = hammer
    return plan_six_dof_grasps(sc.observation, graph, reasoning, sc.object_points, sc.mask, ctx.robot, settings,
                               robot_reach(sc.observation, settings))


def test_the_plugins_take_the_library_settings_as_params():
    assert registry("planner").get("centroid_pca").Params is TopDownSettings
    assert registry("planner").get("six_dof").Params is SixDofSettings
    assert issubclass(SixDofSettings, TopDownSettings)  # six_dof's top-down candidate takes every one
    assert list(SixDofSettings.model_fields)[:len(TopDownSettings.model_fields)] == list(TopDownSettings.model_fields)
    for fn in (plan_top_down_grasp, object_samples, neighbour_samples):
        assert typing.get_type_hints(fn)["p"] is TopDownSettings
    hints = typing.get_type_hints(plan_six_dof_grasps)
    assert hints["p"] is SixDofSettings and hints["robot"] is RobotSpec


def test_the_library_gives_the_centroid_pca_grasp_from_its_settings_alone(ctx, hammer):
    staged = _staged(ctx, hammer, "centroid_pca")
    alone = _top_down(ctx, hammer, TopDownSettings())
    assert alone.model_dump() == staged.model_dump()
    assert alone.feasible and alone.label == "handle" and alone.alternatives
    assert not _top_down(ctx, hammer, TopDownSettings(max_alternatives=0)).alternatives  # the settings given count
    assert (_staged(ctx, hammer, "centroid_pca", max_alternatives=0).model_dump()
            == _top_down(ctx, hammer, TopDownSettings(max_alternatives=0)).model_dump())


def test_the_library_gives_the_six_dof_grasp_from_its_settings_alone(ctx, hammer):
    staged = _staged(ctx, hammer, "six_dof", robot_base_world_m=BASE)
    alone = _six_dof(ctx, hammer, SixDofSettings(robot_base_world_m=BASE))
    assert alone.model_dump() == staged.model_dump()
    assert alone.feasible and alone.strategy == "top_down" and alone.label == "handle"
    assert len(alone.candidates) == SixDofSettings().max_candidates - 1
    assert not _six_dof(ctx, hammer, SixDofSettings(max_candidates=1)).candidates
    # the reach of the settings is the one checked: a base 0.1 m of reach away leaves nothing feasible
    far = _six_dof(ctx, hammer, SixDofSettings(robot_base_world_m=BASE, reach_m=0.1))
    assert not far.feasible and any("robot base" in f for f in far.score_terms["failures"])
    assert far.model_dump() == _staged(ctx, hammer, "six_dof", robot_base_world_m=BASE, reach_m=0.1).model_dump()


def test_robot_reach_puts_the_base_in_the_camera_frame(hammer):
    sc, _, _ = hammer
    reach = robot_reach(sc.observation, SixDofSettings(robot_base_world_m=BASE, reach_m=0.7))
    assert reach.reach_m == 0.7 and np.allclose(reach.base, [-0.5, 0.0, 0.52])
    simulated = robot_reach(sc.observation, SixDofSettings(), simulated_base_world=(0.0, 0.5, 0.0))
    assert np.allclose(simulated.base, [0.0, -0.5, 0.52])
    assert robot_reach(sc.observation, SixDofSettings()).base is None  # no base known


def test_the_settings_are_validated_and_frozen():
    with pytest.raises(ValidationError, match="extent_trim"):
        TopDownSettings(extent_trim=0.5)
    with pytest.raises(ValidationError, match="cone_deg"):
        SixDofSettings(cone_deg=90.0)
    with pytest.raises(ValidationError, match="top_quantile"):
        SixDofSettings(top_quantile=0.0)  # the top-down settings are checked in six_dof's too
    with pytest.raises(ValidationError, match="min_pointz"):
        TopDownSettings(min_pointz=3)
    with pytest.raises(ValidationError, match="frozen"):
        TopDownSettings().min_points = 3
    with pytest.raises(ValidationError, match="frozen"):
        SixDofSettings().seed = 1
