"""The run's 3D view (shapegrasp/scene3d.py): scene3d.glb loads back in trimesh with the object's
points coloured by part, the support plane and the gripper at the grasp pose; scene3d.png is a
picture of it. One run per frame: the bundled sample (the default config) and the real knife frame
(tests/data/shapegrasp_knife: sparse confidence-filtered depth)."""
from __future__ import annotations

import cv2
import numpy as np
import pytest
import trimesh

from support.run_frames import FRAMES, run_frame

from shapegrasp.drawing import SELECTED_COLOR
from shapegrasp.scene3d import MAX_POINTS, PNG_SIZE, point_parts, write_scene3d


@pytest.fixture(scope="module", params=sorted(FRAMES))
def run(request, tmp_path_factory):
    return run_frame(request.param, tmp_path_factory.mktemp(f"scene3d_{request.param}"))


def _loaded(run) -> trimesh.Scene:
    scene = trimesh.load(run.run_dir / "scene3d.glb", force="scene")
    assert isinstance(scene, trimesh.Scene)
    return scene


def _world(scene: trimesh.Scene, name: str) -> np.ndarray:
    """The vertices of the geometry at node ``name``, in the scene's (camera) frame."""
    transform, geom = scene.graph[name]
    return trimesh.transform_points(np.asarray(scene.geometry[geom].vertices), transform)


def test_the_run_writes_the_glb_and_the_png(run):
    for name in ("scene3d.glb", "scene3d.png"):
        assert (run.run_dir / name).stat().st_size > 0


def test_the_point_cloud_holds_the_objects_valid_points_coloured_by_part(run):
    scene = _loaded(run)
    clouds = [g for g in scene.geometry.values() if isinstance(g, trimesh.PointCloud)]
    assert len(clouds) == 1
    pts, pix = run.artifacts["object_points"].valid()
    assert len(pts) <= MAX_POINTS  # so every valid point is there, in order
    got = _world(scene, "object_points")
    assert got.shape == pts.shape
    np.testing.assert_allclose(got, pts, atol=1e-5)  # float32 in the file
    colors = np.asarray(clouds[0].colors)[:, :3]
    graph, grasp, obs = run.artifacts["graph"], run.artifacts["grasp"], run.artifacts["observation"]
    parts = point_parts(pix, graph, obs.height, obs.width)
    per_part = {}
    for i, node in enumerate(graph.nodes):
        own = np.unique(colors[parts == i], axis=0)
        assert len(own) == 1, f"{node.id}: {len(own)} colours"  # one colour per part
        per_part[node.id] = tuple(int(c) for c in own[0])
    assert len(set(per_part.values())) == len(per_part) >= 2  # different parts, different colours
    assert per_part[grasp.node_id] == SELECTED_COLOR  # as in overlay.png


def test_the_gripper_is_boxes_centred_on_the_grasp_and_opened_to_its_width(run):
    scene = _loaded(run)
    grasp = run.artifacts["grasp"]
    names = [n for n in scene.graph.nodes_geometry if n.startswith("gripper_")]
    assert len(names) >= 3
    for n in names:
        assert isinstance(scene.geometry[scene.graph[n][1]], trimesh.Trimesh)
        assert len(_world(scene, n)) == 8  # a box
    fingers = [_world(scene, n).mean(axis=0) for n in ("gripper_finger_a", "gripper_finger_b")]
    centre = (fingers[0] + fingers[1]) / 2.0
    assert np.linalg.norm(centre - np.asarray(grasp.position_camera_m)) < 1e-3
    closing = np.asarray(grasp.rotation_camera)[:, 0]
    gap = abs(float((fingers[0] - fingers[1]) @ closing))  # between the finger centres: width + a finger
    inner = min(abs(float((v - centre) @ closing)) for v in _world(scene, "gripper_finger_a"))
    assert inner == pytest.approx(grasp.width_m / 2.0, abs=1e-4) and gap > grasp.width_m
    # the palm is behind the fingers along the approach axis
    approach = np.asarray(grasp.rotation_camera)[:, 2]
    assert float((_world(scene, "gripper_palm").mean(axis=0) - centre) @ approach) < 0


def test_the_support_plane_patch_lies_on_the_fitted_plane_under_the_object(run):
    scene = _loaded(run)
    plane = np.asarray(run.artifacts["object_points"].support_plane, dtype=np.float64)
    corners = _world(scene, "support_plane")
    assert len(corners) == 4
    n = np.linalg.norm(plane[:3])
    assert np.abs(corners @ plane[:3] + plane[3]).max() / n < 1e-4
    assert np.ptp(corners, axis=0).max() >= 0.1  # at least 10 cm across


def test_the_png_is_a_picture_of_parts_and_gripper(run):
    img = cv2.imread(str(run.run_dir / "scene3d.png"), cv2.IMREAD_COLOR)
    assert img is not None and (img.shape[1], img.shape[0]) == PNG_SIZE
    rgb = img[..., ::-1].astype(int)
    assert len(np.unique(rgb.reshape(-1, 3), axis=0)) > 20 and rgb.std() > 10  # not blank
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    assert ((r > 120) & (b > 120) & (g < 60)).sum() > 500  # the gripper (magenta)
    assert ((g > 120) & (r < 60) & (b < 60)).sum() > 100  # the grasped part (green)


def test_a_run_without_a_grasp_writes_no_3d_view(run, tmp_path):
    for missing in ("grasp", "graph", "object_points"):
        artifacts = {k: v for k, v in run.artifacts.items() if k != missing}
        assert write_scene3d(tmp_path, artifacts) == []
    assert list(tmp_path.iterdir()) == []


def test_without_a_support_plane_the_view_has_no_patch(run, tmp_path):
    artifacts = dict(run.artifacts)
    artifacts["object_points"] = artifacts["object_points"].model_copy(update={"support_plane": None})
    artifacts.pop("support_plane", None)
    assert write_scene3d(tmp_path, artifacts) == ["scene3d.glb", "scene3d.png"]
    scene = trimesh.load(tmp_path / "scene3d.glb", force="scene")
    assert "support_plane" not in scene.graph.nodes_geometry and "gripper_palm" in scene.graph.nodes_geometry
    assert cv2.imread(str(tmp_path / "scene3d.png")).shape[:2] == PNG_SIZE[::-1]
