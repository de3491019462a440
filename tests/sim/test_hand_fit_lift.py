"""The open hand fitted to the object around the chosen part, shown in physics.

Each object is built here, rendered by the simulated overhead camera (ideal depth), cut
into graph nodes the way the decomposition cut the benchmark's objects, planned by the
`centroid_pca` planner with and without ``fit_hand``, and lifted by the simulated Jaco:

- a mug whose body top the decomposition cut into slices: planned on one slice, the hand
  was centred 2 cm off the body and a finger came down on the rim; fitted, it is centred on
  the body (and the handle passes between the two fingers) and lifts it;
- pliers lying flat, planned on one handle: a finger came down on the other handle;
  fitted, the hand closes on both handles;
- a lying bottle whose neck and cork the decomposition merged: planned at that node's
  centre, a finger pad spilled over the neck's end onto the cork; fitted, the pads'
  footprint stays inside the node at its end towards the body (the centre of mass);
- a hammer head with the handle on one side: only the two fingers, with the gap between
  their pads, can come down on the handle's side; the planner says which side the thumb
  goes on and the executor keeps it (turned round, the thumb lands on the handle).
"""
from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest
from support.plugins import build_plugin, make_context

from shapegrasp.artifacts import (
    ConvexPart,
    ObjectMask,
    PartReasoning,
    SelectedDecomposition,
)
from support.sim_objects import episode_config
from shapegrasp.sim.episode import run_episode
from shapegrasp.sim.object_spec import ObjectSpec, PartSpec

pytestmark = [pytest.mark.sim, pytest.mark.slow]

UPRIGHT = (0.0, -0.7071067811865475, 0.0, 0.7071067811865476)  # a cylinder's axis (x) turned to z


def _perceive(tmp_path: Path, spec: ObjectSpec, nodes: dict):
    """Render ``spec`` on the table and cut its pixels into graph nodes: ``nodes`` maps a node
    label to a function (part ids (H, W), world points (H, W, 3)) -> that node's pixels."""
    from shapegrasp_plugins.scene.sim import SimScene

    from shapegrasp.sim.catalog_scene import render_catalog_scene

    p = SimScene.Params(object=spec.object_id, task="pick up", depth_model="ideal", depth_noise_m=0.0,
                        random_yaw=False, max_offset_m=0.0)
    obs, handle, _ = render_catalog_scene(spec, spec.category, None, p, seed=0)
    ctx = make_context(tmp_path, write_pictures=False)
    mask = ObjectMask(mask=obs.given_mask, method="ground truth")
    points = build_plugin("pointcloud", "masked_depth", context=ctx).run(observation=obs, mask=mask)
    ids = obs.ground_truth.part_ids
    c2w = np.asarray(obs.camera_to_world)
    v, u = np.mgrid[0:obs.height, 0:obs.width]
    z = obs.depth
    cam = np.stack([(u - obs.intrinsics.cx) / obs.intrinsics.fx * z, (v - obs.intrinsics.cy) / obs.intrinsics.fy * z,
                    z], axis=-1)
    world = cam @ c2w[:3, :3].T + c2w[:3, 3]
    parts, labels = [], []
    for label, select in nodes.items():
        sel = select(ids, world) & obs.given_mask
        vs, us = np.nonzero(sel)
        hull = cv2.convexHull(np.stack([us, vs], axis=1).astype(np.float32))[:, 0, :]
        parts.append(ConvexPart(polygon_px=[tuple(map(float, q)) for q in hull], area_px=float(sel.sum())))
        labels.append(label)
    decomposition = SelectedDecomposition(source="2d", gamma=None, reason="test", parts=parts)
    graph = build_plugin("graph", "shape_graph", context=ctx).run(observation=obs, mask=mask, object_points=points,
                                                                 parts=decomposition)
    assert len(graph.nodes) == len(nodes)
    return obs, handle, mask, points, graph, labels, ctx


def _node_with(graph, obs, test) -> str:
    """The id of the graph node whose centroid pixel passes ``test`` (part id there)."""
    ids = obs.ground_truth.part_ids
    for node in graph.nodes:
        u, v = (round(x) for x in node.centroid_px)
        if test(ids[v, u], u, v):
            return node.id
    raise AssertionError("no such node")


def _plan(scene, first: str, **params):
    obs, _, mask, points, graph, labels, ctx = scene
    by_id = {n.id: lab for n, lab in zip(graph.nodes, labels)}
    ranking = [first] + [n for n in graph.node_ids if n != first]
    reasoning = PartReasoning(labels=by_id, scores={n: 1.0 - 0.1 * i for i, n in enumerate(ranking)},
                              ranking=ranking, backend="test")
    return build_plugin("planner", "centroid_pca", context=ctx, **params).run(
        observation=obs, graph=graph, reasoning=reasoning, object_points=points, mask=mask)


def _lift(scene, grasp, **cfg):
    from shapegrasp_plugins.executor.jaco_sim import grasp_matrix

    obs, handle = scene[0], scene[1]
    res = run_episode(handle, grasp_matrix(grasp, obs), episode_config(hold_s=0.5, frames=0, **cfg),
                      render_frames=False)
    pads = {k: set(v) for k, v in res.pad_parts.items()}
    return res, pads


def _ok(res, pads, allowed: set[str]) -> bool:
    touched = set().union(*pads.values())
    return (res.lift_height_m >= 0.05 and bool(pads["thumb"]) and bool(pads["finger_1"] | pads["finger_2"])
            and touched <= allowed)


MUG = ObjectSpec(object_id="test_mug", category="mug", parts=[
    PartSpec(name="body", shape="cylinder", size=(0.041, 0.045), position=(0.0, 0.0, 0.045),
             rotation_xyzw=UPRIGHT, color=(0.8, 0.8, 0.75), density=700.0),
    PartSpec(name="handle", shape="box", size=(0.017, 0.006, 0.0055), position=(0.055, 0.0, 0.072),
             color=(0.8, 0.8, 0.75), density=700.0),
    PartSpec(name="handle", shape="box", size=(0.017, 0.006, 0.0055), position=(0.055, 0.0, 0.026),
             color=(0.8, 0.8, 0.75), density=700.0),
    PartSpec(name="handle", shape="box", size=(0.0055, 0.006, 0.029), position=(0.067, 0.0, 0.049),
             color=(0.8, 0.8, 0.75), density=700.0)])


def test_a_mug_body_cut_into_slices_is_gripped_round_the_whole_body(tmp_path):
    # the body's top cut along y into a 3.6 cm slice and the rest, as CoACD cut mug_01's
    scene = _perceive(tmp_path, MUG, {
        "body": lambda ids, w: (ids == 1) & (w[..., 0] < -0.005),
        "body ": lambda ids, w: (ids == 1) & (w[..., 0] >= -0.005),
        "handle": lambda ids, w: ids > 1})
    obs, graph = scene[0], scene[4]
    sliver = _node_with(graph, obs, lambda pid, u, v: pid == 1 and _world(scene, u, v)[0] < -0.01)
    old = _plan(scene, sliver, fit_hand=False)
    new = _plan(scene, sliver)
    assert old.node_id == new.node_id == sliver and new.feasible
    # the slice's centre is ~2 cm off the body's axis; the fitted grasp is on it
    assert abs(old.position_world_m[0] + 0.022) < 0.006
    assert np.hypot(*new.position_world_m[:2]) < 0.006
    assert new.width_m == pytest.approx(0.085)  # the whole 8.2 cm body is held: capped at the aperture
    res, pads = _lift(scene, old)
    assert not _ok(res, pads, {"body"}), res.reason  # a finger came down on the rim
    res, pads = _lift(scene, new)
    assert _ok(res, pads, {"body"}), (res.reason, pads)


def _world(scene, u, v) -> np.ndarray:
    """The world point seen at pixel (u, v)."""
    obs = scene[0]
    z = obs.depth[v, u]
    cam = np.array([(u - obs.intrinsics.cx) / obs.intrinsics.fx * z, (v - obs.intrinsics.cy) / obs.intrinsics.fy * z, z])
    c2w = np.asarray(obs.camera_to_world)
    return c2w[:3, :3] @ cam + c2w[:3, 3]


PLIERS = ObjectSpec(object_id="test_pliers", category="pliers", parts=[
    PartSpec(name="handle", shape="box", size=(0.06, 0.0085, 0.0065), position=(-0.03, 0.023, 0.0065),
             color=(0.8, 0.2, 0.2), density=1200.0),
    PartSpec(name="handle", shape="box", size=(0.06, 0.0085, 0.0065), position=(-0.03, -0.023, 0.0065),
             color=(0.8, 0.2, 0.2), density=1200.0),
    PartSpec(name="pivot", shape="box", size=(0.02, 0.032, 0.0065), position=(0.05, 0.0, 0.0065),
             color=(0.5, 0.5, 0.55), density=7800.0)])


def test_pliers_planned_on_one_handle_are_gripped_by_both(tmp_path):
    # the handles are 1.7 cm wide, 4.6 cm apart: the open hand (8.5 cm) centred on one brings a
    # finger down on the other
    scene = _perceive(tmp_path, PLIERS, {"handle": lambda ids, w: (ids == 1) & (w[..., 1] > 0),
                                         "handle ": lambda ids, w: (ids == 1) & (w[..., 1] < 0),
                                         "pivot": lambda ids, w: ids == 3})  # both handles' pixels read 1
    obs, graph = scene[0], scene[4]
    one = _node_with(graph, obs, lambda pid, u, v: pid == 1 and _world(scene, u, v)[1] > 0)
    old, new = _plan(scene, one, fit_hand=False), _plan(scene, one)
    assert old.node_id == new.node_id == one
    assert new.part_width_m == pytest.approx(0.017, abs=0.003)  # the part is still the one handle ...
    assert new.width_m == pytest.approx(0.063 + 0.01, abs=0.006)  # ... the hand holds both
    assert abs(new.position_world_m[1]) < 0.004  # centred between them
    res, pads = _lift(scene, old)
    assert not _ok(res, pads, {"handle"}), res.reason
    res, pads = _lift(scene, new)
    assert _ok(res, pads, {"handle"}), (res.reason, pads)


BOTTLE = ObjectSpec(object_id="test_bottle", category="wine bottle", parts=[
    PartSpec(name="body", shape="cylinder", size=(0.038, 0.09), position=(-0.06, 0.0, 0.038),
             color=(0.2, 0.4, 0.2), density=700.0),
    PartSpec(name="shoulder", shape="cylinder", size=(0.026, 0.01), position=(0.04, 0.0, 0.038),
             color=(0.2, 0.4, 0.2), density=700.0),
    PartSpec(name="neck", shape="cylinder", size=(0.014, 0.0425), position=(0.0925, 0.0, 0.038),
             color=(0.2, 0.4, 0.2), density=700.0),
    PartSpec(name="cork", shape="cylinder", size=(0.015, 0.01), position=(0.145, 0.0, 0.038),
             color=(0.7, 0.55, 0.35), density=500.0)])


def test_a_short_neck_merged_with_its_cork_is_gripped_clear_of_the_cork(tmp_path):
    # the 8.5 cm neck and the 2 cm cork in one node (as CoACD merged them): its centre is 1 cm
    # towards the cork and the pads' 7 cm footprint then reaches 0.25 cm onto it
    scene = _perceive(tmp_path, BOTTLE, {"body": lambda ids, w: (ids == 1) | (ids == 2),
                                         "neck": lambda ids, w: ids >= 3})
    obs, graph = scene[0], scene[4]
    neck = _node_with(graph, obs, lambda pid, u, v: pid >= 3)
    old, new = _plan(scene, neck, fit_hand=False), _plan(scene, neck)
    assert old.position_world_m[0] == pytest.approx(0.1025, abs=0.004)
    assert 0.085 <= new.position_world_m[0] <= 0.095  # towards the body, the footprint on the neck
    res, pads = _lift(scene, old)
    assert "cork" in set().union(*pads.values()), pads
    res, pads = _lift(scene, new)
    assert _ok(res, pads, {"neck", "shoulder"}), (res.reason, pads)


HAMMER = ObjectSpec(object_id="test_t_hammer", category="hammer", parts=[
    PartSpec(name="handle", shape="box", size=(0.14, 0.0125, 0.012), position=(-0.01, 0.0, 0.012),
             color=(0.7, 0.45, 0.2), density=600.0),
    PartSpec(name="head", shape="box", size=(0.015, 0.053, 0.014), position=(0.145, 0.0, 0.014),
             color=(0.3, 0.3, 0.35), density=7800.0)])


def test_a_hammer_head_is_gripped_with_the_handle_between_the_two_fingers(tmp_path):
    scene = _perceive(tmp_path, HAMMER, {"handle": lambda ids, w: ids == 1, "head": lambda ids, w: ids == 2})
    obs, graph = scene[0], scene[4]
    head = _node_with(graph, obs, lambda pid, u, v: pid == 2)
    g = _plan(scene, head)
    assert g.node_id == head and g.feasible
    assert any("thumb must come down" in n for n in g.notes)
    closing = np.array(g.rotation_world)[:, 0]
    assert closing[0] > 0.95  # from the two fingers (over the handle, at -x) towards the thumb (+x)
    res, pads = _lift(scene, g)
    assert _ok(res, pads, {"head"}), (res.reason, pads)
    assert res.details["thumb_side"] == "as planned"  # the executor kept the planned side
    turned = g.model_copy(update={"rotation_world": (np.array(g.rotation_world) @ np.diag([-1.0, -1.0, 1.0])).tolist()})
    res, pads = _lift(scene, turned)  # the thumb on the handle's side: it comes down on the handle
    assert not _ok(res, pads, {"head"}), (res.reason, pads)


def test_the_robot_configs_hand_is_the_simulated_jacos():
    """The robot config's finger geometry is the simulated KG-3's (jaco_urdf), and its open aperture
    matches the robot config's gripper width."""

    from shapegrasp.plugin import robot_preset
    from shapegrasp.sim.jaco_urdf import (
        FINGER_BASE_R,
        FINGER_HALF_T,
        FINGER_HALF_W,
        FINGER_SPLAY,
        FINGERS,
        PROX_LEN,
    )

    p = robot_preset()
    assert p.finger_width_cm == pytest.approx(200 * FINGER_HALF_W)
    assert p.finger_thickness_cm == pytest.approx(200 * FINGER_HALF_T)
    (_, _, y1, _), (_, _, y2, _) = FINGERS[1], FINGERS[2]
    assert p.finger_spread_cm == pytest.approx(100 * abs(y1 - y2))
    open_cm = 200 * (FINGER_BASE_R + PROX_LEN * np.sin(FINGER_SPLAY) - FINGER_HALF_T)
    assert open_cm == pytest.approx(robot_preset().gripper_max_width_cm, abs=0.2)
