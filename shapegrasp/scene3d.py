"""The run's 3D view: the object's points coloured by part, the support plane and the gripper at the
grasp pose, as ``scene3d.glb`` (any glTF viewer) and a rendered ``scene3d.png``.

Coordinates are the camera frame in metres, as the artifacts are (x right, y down, z forward: a
viewer that takes glTF's y as up shows the scene upside down). In the GLB:

* ``object_points``: a point cloud of the object's valid points (all of them up to
  :data:`MAX_POINTS`, else that many evenly spaced), each in its part's colour as in
  ``overlay.png`` (the grasped part :data:`~shapegrasp.drawing.SELECTED_COLOR`, the others
  :data:`~shapegrasp.drawing.PART_COLORS` by node index); a point outside every part's outline grey;
* ``support_plane``: a square patch of the support plane under the object (1.3 times the object's
  larger in-plane extent (its 1-99 % quantiles), at least 10 cm), when the run fitted a plane;
* ``gripper_finger_a``, ``gripper_finger_b``, ``gripper_palm``, ``gripper_wrist``: a parallel-jaw
  gripper of boxes in :data:`~shapegrasp.drawing.GRASP_COLOR` (red when the grasp is infeasible),
  posed by the grasp (x closing, z approach): the fingers' inner faces ``width_m`` apart, both
  fingers centred on the grasp position (the gripper's centre; the pads reach
  :data:`FINGER_LENGTH` / 2 beyond it along the approach), the palm and the wrist behind them.

The PNG (:data:`PNG_SIZE`) shows the same from an oblique virtual camera above the support plane
(:mod:`shapegrasp.scene3d_render`), the points the darker the lower they are, titled with the
object, the task and the grasped part, with the parts' colours and a 5 cm bar along the bottom.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .drawing import GRASP_COLOR, PART_COLORS, SELECTED_COLOR

PNG_SIZE = (800, 600)  # (width, height) of scene3d.png
MAX_POINTS = 200_000
UNASSIGNED_COLOR = (150, 150, 150)
PLANE_COLOR = (200, 200, 200)
# the gripper model (m): fingers along the approach axis (z), thin along the closing axis (x)
FINGER_LENGTH = 0.03
FINGER_THICKNESS = 0.008
FINGER_BREADTH = 0.02
PALM_THICKNESS = 0.012
PALM_BREADTH = 0.03
WRIST_SIDE = 0.02
WRIST_LENGTH = 0.05


@dataclass
class Scene3D:
    """What the GLB and the PNG show (camera frame, metres)."""

    points: np.ndarray  # (N, 3)
    colors: np.ndarray  # (N, 3) uint8
    node_index: np.ndarray  # (N,) index into the graph's nodes, -1 outside every part
    legend: list[tuple[str, tuple[int, int, int]]]  # (node id, colour), in graph order
    boxes: list[tuple[str, np.ndarray, tuple[float, float, float]]]  # (name, 4x4 pose, extents)
    gripper_color: tuple[int, int, int]
    plane_corners: np.ndarray | None  # (4, 3) or None without a support plane
    up: np.ndarray  # the support plane's normal towards the camera (the view's up)
    spacing_m: float  # the points' typical spacing (median nearest-neighbour distance)
    closing: np.ndarray  # the grasp's closing axis (x column of its rotation)
    title: str


def point_parts(pixels: np.ndarray, graph: Any, height: int, width: int) -> np.ndarray:
    """(N,) the index of the first node whose outline holds each point's pixel (as the grasp
    planner assigns them), -1 for none."""
    from .shapes.raster import polygon_mask

    node_of = np.full((height, width), -1, np.int32)
    for i, node in enumerate(graph.nodes):
        node_of[polygon_mask(node.polygon_px, height, width) & (node_of < 0)] = i
    pix = np.asarray(pixels, dtype=np.int64).reshape(-1, 2)
    inside = (pix[:, 0] >= 0) & (pix[:, 0] < width) & (pix[:, 1] >= 0) & (pix[:, 1] < height)
    out = np.full(len(pix), -1, np.int32)
    out[inside] = node_of[pix[inside, 1], pix[inside, 0]]
    return out


def part_colors(graph: Any, grasped: str | None) -> list[tuple[int, int, int]]:
    """Each node's colour as in overlay.png: the grasped part's own colour, the others by index."""
    return [SELECTED_COLOR if n.id == grasped else PART_COLORS[i % len(PART_COLORS)]
            for i, n in enumerate(graph.nodes)]


def gripper_boxes(grasp: Any) -> list[tuple[str, np.ndarray, tuple[float, float, float]]]:
    """The gripper's boxes as (name, 4x4 pose in the camera frame, extents along x, y, z)."""
    pose = np.eye(4)
    pose[:3, :3] = np.asarray(grasp.rotation_camera, dtype=np.float64).reshape(3, 3)
    pose[:3, 3] = np.asarray(grasp.position_camera_m, dtype=np.float64)
    half = float(grasp.width_m) / 2.0
    x_f = half + FINGER_THICKNESS / 2.0
    z_palm = -FINGER_LENGTH / 2.0 - PALM_THICKNESS / 2.0
    z_wrist = -FINGER_LENGTH / 2.0 - PALM_THICKNESS - WRIST_LENGTH / 2.0
    local = [("gripper_finger_a", (x_f, 0.0, 0.0), (FINGER_THICKNESS, FINGER_BREADTH, FINGER_LENGTH)),
             ("gripper_finger_b", (-x_f, 0.0, 0.0), (FINGER_THICKNESS, FINGER_BREADTH, FINGER_LENGTH)),
             ("gripper_palm", (0.0, 0.0, z_palm), (2 * (half + FINGER_THICKNESS), PALM_BREADTH, PALM_THICKNESS)),
             ("gripper_wrist", (0.0, 0.0, z_wrist), (WRIST_SIDE, WRIST_SIDE, WRIST_LENGTH))]
    out = []
    for name, centre, extents in local:
        offset = np.eye(4)
        offset[:3, 3] = centre
        out.append((name, pose @ offset, extents))
    return out


def plane_patch(plane: Any, points: np.ndarray) -> np.ndarray | None:
    """(4, 3) corners of a square of the support plane centred under the points, aligned with
    their principal in-plane axis; None without a plane."""
    from .shapes.metric import support_frame

    if plane is None:
        return None
    frame = support_frame(plane)
    xy = frame.coords(points)
    centre = np.median(xy, axis=0)
    d = xy - centre
    cov = d.T @ d / max(len(d), 1)
    major = np.linalg.eigh(cov)[1][:, -1] if len(d) > 1 else np.array([1.0, 0.0])
    minor = np.array([-major[1], major[0]])
    extent = max(float(np.ptp(np.quantile(d @ axis, [0.01, 0.99]))) for axis in (major, minor))  # robust
    h = max(1.3 * extent, 0.10) / 2.0
    corners = [centre + h * (sa * major + sb * minor) for sa, sb in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    return frame.lift(np.asarray(corners), 0.0)


def build_scene3d(artifacts: dict[str, Any]) -> Scene3D | None:
    """The scene from the run's artifacts; None when the run has no object points, graph or grasp."""
    from .shapes.metric import support_frame

    obs, obj, graph, grasp = (artifacts.get(k) for k in ("observation", "object_points", "graph", "grasp"))
    if obs is None or obj is None or graph is None or grasp is None:
        return None
    pts, pix = obj.valid()
    pose_ok = np.isfinite(np.asarray(grasp.position_camera_m, dtype=np.float64)).all() and \
        np.isfinite(np.asarray(grasp.rotation_camera, dtype=np.float64)).all()
    if len(pts) == 0 or not pose_ok:
        return None
    if len(pts) > MAX_POINTS:
        keep = np.linspace(0, len(pts) - 1, MAX_POINTS).astype(np.int64)
        pts, pix = pts[keep], pix[keep]
    node_index = point_parts(pix, graph, obs.height, obs.width)
    palette = part_colors(graph, grasp.node_id)
    lut = np.array(palette + [UNASSIGNED_COLOR], dtype=np.uint8)  # index -1: the last row
    plane = obj.support_plane
    if plane is None and artifacts.get("support_plane") is not None:
        plane = artifacts["support_plane"].coefficients
    if plane is not None:  # a plane without a usable normal is no plane
        p = np.asarray(plane, dtype=np.float64).reshape(-1)
        plane = plane if len(p) == 4 and np.isfinite(p).all() and np.linalg.norm(p[:3]) > 1e-12 else None
    label = f" ({grasp.label})" if grasp.label else ""
    title = f"{obs.object_name} / {obs.task}: grasp {grasp.node_id}{label}"
    if not grasp.feasible:
        title += " - infeasible"
    return Scene3D(points=pts, colors=lut[node_index], node_index=node_index,
                   legend=[(n.id, c) for n, c in zip(graph.nodes, palette)], boxes=gripper_boxes(grasp),
                   gripper_color=GRASP_COLOR if grasp.feasible else (255, 0, 0),
                   plane_corners=plane_patch(plane, pts), up=support_frame(plane).n, title=title,
                   spacing_m=point_spacing(pts), closing=np.asarray(grasp.rotation_camera, float).reshape(3, 3)[:, 0])


def point_spacing(points: np.ndarray, n_query: int = 2000) -> float:
    """The median distance from a point to its nearest neighbour (m; up to ``n_query`` points asked)."""
    from scipy.spatial import cKDTree

    if len(points) < 2:
        return 0.0
    query = points[np.linspace(0, len(points) - 1, min(n_query, len(points))).astype(np.int64)]
    dist = cKDTree(points).query(query, k=2)[0][:, 1]
    return float(np.median(dist))


def _box_corners(pose: np.ndarray, extents: tuple[float, float, float]) -> np.ndarray:
    """(8, 3) corners in trimesh.creation.box's order (bits 2, 1, 0 of the index: x, y, z high)."""
    signs = np.array([[(i >> 2) & 1, (i >> 1) & 1, i & 1] for i in range(8)], dtype=np.float64) * 2 - 1
    local = signs * np.asarray(extents) / 2.0
    return local @ pose[:3, :3].T + pose[:3, 3]


def view_direction(up: np.ndarray, closing: np.ndarray) -> np.ndarray:
    """Where the PNG's eye is, horizontally (from the scene): 45 degrees off the closing axis (both
    fingers and the part across them show), of the four such the one nearest the image's bottom
    side (the camera's +y on the plane), so the photo's right stays about right."""
    up = up / np.linalg.norm(up)
    c = closing - (closing @ up) * up
    if np.linalg.norm(c) < 1e-6:  # approach along the normal's plane: any horizontal axis
        c = np.cross(up, [1.0, 0.0, 0.0]) if abs(up[0]) < 0.9 else np.cross(up, [0.0, 1.0, 0.0])
    c = c / np.linalg.norm(c)
    p = np.cross(up, c)
    cands = [sa * c + sb * p for sa in (-1, 1) for sb in (-1, 1)]
    return max(cands, key=lambda h: float(h @ np.array([0.0, 1.0, 0.0])))


def write_glb(scene: Scene3D, path: Path) -> None:
    import trimesh

    out = trimesh.Scene()
    rgba = np.concatenate([scene.colors, np.full((len(scene.colors), 1), 255, np.uint8)], axis=1)
    out.add_geometry(trimesh.PointCloud(scene.points, colors=rgba), geom_name="object_points",
                     node_name="object_points")
    if scene.plane_corners is not None:  # both windings: seen from above and below
        patch = trimesh.Trimesh(vertices=scene.plane_corners, faces=[[0, 1, 2], [0, 2, 3], [0, 2, 1], [0, 3, 2]],
                                process=False)
        patch.visual.face_colors = (*PLANE_COLOR, 255)
        out.add_geometry(patch, geom_name="support_plane", node_name="support_plane")
    for name, pose, extents in scene.boxes:
        box = trimesh.creation.box(extents=extents, transform=pose)
        box.visual.face_colors = (*scene.gripper_color, 255)
        out.add_geometry(box, geom_name=name, node_name=name)
    path.write_bytes(out.export(file_type="glb"))


def render_png(scene: Scene3D) -> np.ndarray:
    """The scene seen obliquely from above the support plane (RGB uint8, :data:`PNG_SIZE`)."""
    import cv2

    from .scene3d_render import Canvas, oblique_view

    corners = [_box_corners(p, e) for _, p, e in scene.boxes]
    lo, hi = np.quantile(scene.points, [0.01, 0.99], axis=0)  # a stray point may fall off the picture
    box = np.array([[(hi if (i >> k) & 1 else lo)[k] for k in range(3)] for i in range(8)])
    extent = [box, *corners] + ([scene.plane_corners] if scene.plane_corners is not None else [])
    view = oblique_view(scene.up, view_direction(scene.up, scene.closing), np.vstack(extent), PNG_SIZE, azimuth_deg=0.0)
    canvas = Canvas(view)
    if scene.plane_corners is not None:
        canvas.polygon(scene.plane_corners, PLANE_COLOR, shade=False)
    # squares about as wide as the points are apart in the picture, so the surface looks closed
    radius = int(np.clip(np.ceil(0.5 * scene.spacing_m * view.scale), 1, 4))
    # brighter the higher above the plane (heights show on surfaces of one colour)
    height = scene.points @ scene.up
    h_lo, h_hi = np.quantile(height, [0.02, 0.98])
    shade = 0.7 + 0.3 * np.clip((height - h_lo) / max(h_hi - h_lo, 1e-6), 0.0, 1.0)
    canvas.points(scene.points, (scene.colors * shade[:, None]).astype(np.uint8), radius_px=radius)
    for c in corners:
        canvas.box(c, scene.gripper_color)
    img = canvas.rgb
    w, h = PNG_SIZE
    cv2.putText(img, scene.title, (12, 27), cv2.FONT_HERSHEY_SIMPLEX, 0.7, (20, 20, 20), 2, cv2.LINE_AA)
    x = 12
    for node_id, color in scene.legend:  # legend: the parts' colours with their ids
        cv2.rectangle(img, (x, h - 26), (x + 14, h - 12), color, -1)
        cv2.putText(img, node_id, (x + 19, h - 13), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (20, 20, 20), 1, cv2.LINE_AA)
        x += 30 + cv2.getTextSize(node_id, cv2.FONT_HERSHEY_SIMPLEX, 0.5, 1)[0][0]
    bar = int(round(0.05 * view.scale))  # 5 cm along the view's right axis (orthographic: true length)
    cv2.line(img, (w - 16 - bar, h - 18), (w - 16, h - 18), (20, 20, 20), 2)
    cv2.putText(img, "5 cm", (w - 16 - bar, h - 25), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (20, 20, 20), 1, cv2.LINE_AA)
    return img


def write_scene3d(run_dir: Path, artifacts: dict[str, Any]) -> list[str]:
    """Write scene3d.glb and scene3d.png into ``run_dir``; return the names written (none when the
    run has no object points, graph or grasp)."""
    scene = build_scene3d(artifacts)
    if scene is None:
        return []
    from .drawing import save_png

    run_dir = Path(run_dir)
    write_glb(scene, run_dir / "scene3d.glb")
    save_png(run_dir / "scene3d.png", render_png(scene))
    return ["scene3d.glb", "scene3d.png"]
