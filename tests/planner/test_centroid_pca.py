"""The `centroid_pca` planner on synthetic box tops with known centre, axis and width."""
from pathlib import Path

import numpy as np
import pytest
from omegaconf import OmegaConf

from shapegrasp.artifacts import PartReasoning
from shapegrasp.builder import build_plugin
from shapegrasp.errors import StageError
from shapegrasp.shapes.primitives import image_angle
from shapegrasp.shapes.synthetic import FlatPart, rectangle_m, render_flat_parts
from shapegrasp.stage import RobotSpec, StageContext

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def ctx(tmp_path):
    return StageContext(run_dir=tmp_path / "run", cache_dir=tmp_path / "cache", write_pictures=False,
                        robot=RobotSpec(gripper_max_width_cm=8.5, grasp_margin_cm=1.0))


def stage(ctx, kind, name, **over):
    node = OmegaConf.to_container(OmegaConf.load(ROOT / "conf" / kind / f"{name}.yaml"))
    node.update(over)
    return build_plugin(kind, node, ctx, slot=kind)


def plan(ctx, scene, ranking, **over):
    graph = stage(ctx, "graph", "shape_graph").run(observation=scene.observation, mask=scene.mask,
                                                   object_points=scene.object_points, parts=scene.parts)
    reasoning = PartReasoning(labels={n: f"part {n}" for n in graph.node_ids},
                              scores={n: 1.0 - 0.1 * i for i, n in enumerate(ranking(graph))},
                              ranking=ranking(graph), backend="test")
    grasp = stage(ctx, "planner", "centroid_pca", **over).run(observation=scene.observation, graph=graph,
                                                              reasoning=reasoning,
                                                              object_points=scene.object_points)
    return graph, grasp


def expected_yaw(scene, centre_xy, height, angle_deg):
    a = np.radians(angle_deg)
    p0 = scene.to_camera(centre_xy, height)
    p1 = scene.to_camera((centre_xy[0] + 0.01 * np.cos(a), centre_xy[1] + 0.01 * np.sin(a)), height)
    q = scene.observation.intrinsics.project(np.stack([p0, p1]))
    return image_angle(*(q[1] - q[0]))


def angle_diff(a, b):
    d = abs(a - b) % 180.0
    return min(d, 180.0 - d)


def test_yaml_lists_every_parameter(ctx):
    st = stage(ctx, "planner", "centroid_pca")
    conf = OmegaConf.load(ROOT / "conf" / "planner" / "centroid_pca.yaml")
    assert set(conf) - {"plugin"} == set(type(st).Params.model_fields)


@pytest.mark.parametrize("angle,tilt", [(0, 0), (33, 0), (90, 0), (124, 0), (33, 30), (160, 40)])
def test_box_top_centre_axis_and_width(ctx, angle, tilt):
    centre, height = (0.015, -0.01), 0.03
    # a 12 x 2 cm box, 3 cm tall, its top 0.6 m from the camera when the view is straight down
    scene = render_flat_parts([FlatPart(rectangle_m(0.12, 0.02, angle, centre), height, (200, 40, 40))],
                              distance=0.63, tilt_deg=tilt)
    _, g = plan(ctx, scene, lambda graph: graph.node_ids)
    target = scene.to_camera(centre, height)
    assert np.linalg.norm(np.array(g.position_camera_m) - target) < 0.005
    assert angle_diff(g.yaw_deg, expected_yaw(scene, centre, height, angle)) < 3.0
    assert g.part_width_m == pytest.approx(0.02, abs=0.002)
    assert g.width_m == pytest.approx(g.part_width_m + 0.01)
    assert g.feasible and g.tried == []
    r = np.array(g.rotation_camera)
    assert np.allclose(r.T @ r, np.eye(3), atol=1e-9) and np.linalg.det(r) == pytest.approx(1.0)
    assert np.allclose(r[:, 2], -scene.normal, atol=1e-9)  # approach into the table
    a = np.radians(angle)
    axis = np.cos(a) * scene.e1 + np.sin(a) * scene.e2
    assert abs(r[:, 0] @ axis) < np.sin(np.radians(3.0))  # fingers close across the box
    assert np.allclose(g.pixel, scene.observation.intrinsics.project(np.array([g.position_camera_m]))[0])
    assert g.position_world_m is None and g.rotation_world is None


def _two_parts():
    """A 10 cm wide slab (too wide for the 8.5 cm gripper) and a 2 cm handle beside it."""
    return render_flat_parts([FlatPart(rectangle_m(0.10, 0.10, 0, (-0.07, 0.0)), 0.03, (40, 40, 200)),
                              FlatPart(rectangle_m(0.10, 0.02, 0, (0.05, 0.0)), 0.03, (200, 40, 40))],
                             distance=0.63)


def test_too_wide_part_falls_back_to_the_next(ctx):
    graph, g = plan(ctx, _two_parts(), lambda graph: graph.node_ids)  # slab first (leftmost)
    slab, handle = graph.node_ids
    assert g.node_id == handle and g.feasible
    assert [t["node_id"] for t in g.tried] == [slab]
    assert "wide" in g.tried[0]["reason"] and g.tried[0]["part_width_m"] == pytest.approx(0.10, abs=0.005)
    assert any("fell back" in n for n in g.notes)


def test_too_wide_part_without_fallback_is_infeasible(ctx):
    graph, g = plan(ctx, _two_parts(), lambda graph: graph.node_ids, fallback_to_next=False)
    assert g.node_id == graph.node_ids[0] and not g.feasible
    assert g.part_width_m == pytest.approx(0.10, abs=0.005)
    assert any("not feasible" in n for n in g.notes)


def test_every_node_too_wide_returns_the_best_infeasible(ctx):
    scene = render_flat_parts([FlatPart(rectangle_m(0.10, 0.10, 0, (-0.055, 0.0)), 0.03),
                               FlatPart(rectangle_m(0.10, 0.10, 0, (0.055, 0.0)), 0.03, (0, 0, 255))],
                              distance=0.8)
    graph, g = plan(ctx, scene, lambda graph: graph.node_ids[::-1])
    assert g.node_id == graph.node_ids[1] and not g.feasible
    assert [t["node_id"] for t in g.tried] == [graph.node_ids[0]]


def _holed(scene, graph_node_polygon):
    """The scene's object points minus those inside one part (as if that part had no depth)."""
    from shapegrasp.shapes.raster import pixels_inside, polygon_mask

    o = scene.object_points
    keep = ~pixels_inside(o.pixels, polygon_mask(graph_node_polygon, scene.observation.height,
                                                 scene.observation.width))
    return o.model_copy(update={"points": o.points[keep], "pixels": o.pixels[keep]})


def test_node_without_points_falls_back_or_fails(ctx):
    scene = _two_parts()
    graph = stage(ctx, "graph", "shape_graph").run(observation=scene.observation, mask=scene.mask,
                                                   object_points=scene.object_points, parts=scene.parts)
    slab, handle = graph.node_ids
    reasoning = PartReasoning(labels={}, scores={handle: 1.0, slab: 0.5}, ranking=[handle, slab], backend="t")
    holed = _holed(scene, graph.node(handle).polygon_px)
    args = dict(observation=scene.observation, graph=graph, reasoning=reasoning, object_points=holed)
    g = stage(ctx, "planner", "centroid_pca").run(**args)
    assert g.tried[0]["node_id"] == handle and "3D points" in g.tried[0]["reason"]
    assert g.node_id == slab and not g.feasible  # the only measurable node is too wide
    with pytest.raises(StageError, match="valid 3D points"):
        stage(ctx, "planner", "centroid_pca", fallback_to_next=False).run(**args)
    empty = holed.model_copy(update={"points": np.zeros((0, 3)), "pixels": np.zeros((0, 2), np.int32)})
    with pytest.raises(StageError, match="none of the nodes"):
        stage(ctx, "planner", "centroid_pca").run(**{**args, "object_points": empty})


def test_unknown_node_in_ranking_is_a_stage_error(ctx):
    scene = _two_parts()
    graph = stage(ctx, "graph", "shape_graph").run(observation=scene.observation, mask=scene.mask,
                                                   object_points=scene.object_points, parts=scene.parts)
    bad = PartReasoning(labels={}, scores={"rect9": 1.0}, ranking=["rect9"], backend="t")
    with pytest.raises(StageError, match="rect9"):
        stage(ctx, "planner", "centroid_pca").run(observation=scene.observation, graph=graph, reasoning=bad,
                                                  object_points=scene.object_points)


def test_world_frame_from_a_known_extrinsic(ctx):
    # camera 0.9 m above the world origin looking straight down: camera z = world -z, x = world x, y = -y
    t = np.eye(4)
    t[:3, :3] = np.diag([1.0, -1.0, -1.0])
    t[:3, 3] = [0.2, 0.1, 0.9]
    centre = (0.0, 0.02)
    scene = render_flat_parts([FlatPart(rectangle_m(0.12, 0.02, 45, centre), 0.03)], distance=0.9,
                              camera_to_world=t)
    _, g = plan(ctx, scene, lambda graph: graph.node_ids)
    pc = scene.to_camera(centre, 0.03)
    expected = t[:3, :3] @ pc + t[:3, 3]
    assert np.allclose(g.position_world_m, expected, atol=0.005)
    assert g.position_world_m[2] == pytest.approx(0.03, abs=0.003)  # the top is 3 cm above the table (z=0)
    rw = np.array(g.rotation_world)
    assert np.allclose(rw, t[:3, :3] @ np.array(g.rotation_camera))
    assert np.allclose(rw[:, 2], [0, 0, -1], atol=1e-9)  # approach straight down in the world
    axis_world = t[:3, :3] @ (np.cos(np.radians(45)) * scene.e1 + np.sin(np.radians(45)) * scene.e2)
    assert np.allclose(axis_world, [np.sqrt(0.5), np.sqrt(0.5), 0])
    assert abs(rw[:, 0] @ axis_world) < 0.05  # closing across the box, in the world too


def test_margin_capped_at_the_gripper_width_is_noted(tmp_path):
    ctx = StageContext(run_dir=tmp_path, cache_dir=tmp_path, write_pictures=False,
                       robot=RobotSpec(gripper_max_width_cm=2.5, grasp_margin_cm=1.0))
    scene = render_flat_parts([FlatPart(rectangle_m(0.12, 0.02, 0), 0.03)], distance=0.63)
    _, g = plan(ctx, scene, lambda graph: graph.node_ids)
    assert g.feasible and g.width_m == pytest.approx(0.025)
    assert any("capped" in n for n in g.notes)
