"""Frames of boxes and cylinders on a table, ray cast with open3d from a camera looking down at
an angle: the depth, the object's mask, points, support plane and one graph node per object part
(its mask's convex hull), so a grasp planner sees the sides a slanted camera sees."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shapegrasp.artifacts import (CameraIntrinsics, ObjectMask, ObjectPoints, Observation, PartReasoning,
                                  ShapeGraph, ShapeNode)


@dataclass
class Solid:
    """A box (``size`` x, y, z) or an upright cylinder (``radius``, ``height``) standing on the table at
    ``xy`` (world, z up, table top z = 0), lifted by ``z0``; ``part`` names the object's part it is
    (None: a neighbouring object, not in the mask)."""

    xy: tuple[float, float]
    size: tuple[float, float, float] | None = None
    radius: float = 0.0
    height: float = 0.0
    z0: float = 0.0
    part: str | None = None

    def mesh(self):
        import trimesh

        if self.size is not None:
            m = trimesh.creation.box(extents=self.size)
            m.apply_translation([self.xy[0], self.xy[1], self.z0 + self.size[2] / 2])
        else:
            m = trimesh.creation.cylinder(radius=self.radius, height=self.height, sections=48)
            m.apply_translation([self.xy[0], self.xy[1], self.z0 + self.height / 2])
        return m


@dataclass
class Frame:
    observation: Observation
    mask: ObjectMask
    object_points: ObjectPoints
    graph: ShapeGraph
    parts: dict[str, int]  # part name -> node index
    camera_to_world: np.ndarray

    def reasoning(self, scores: dict[str, float]) -> PartReasoning:
        """Labels = part names; ``scores`` by part name; ranking by score."""
        ids = {n.id: n.label for n in self.graph.nodes}
        sc = {i: float(scores.get(lab, 0.0)) for i, lab in ids.items()}
        return PartReasoning(labels=ids, scores=sc, ranking=sorted(ids, key=lambda i: -sc[i]), backend="test")

    def up_camera(self) -> np.ndarray:
        return self.camera_to_world[:3, :3].T @ np.array([0.0, 0.0, 1.0])


def look_at(eye, target) -> np.ndarray:
    """camera_to_world (OpenCV: x right, y down, z forward) of a camera at ``eye`` looking at ``target``."""
    eye, target = np.asarray(eye, float), np.asarray(target, float)
    z = target - eye
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    if np.linalg.norm(x) < 1e-6:
        x = np.array([1.0, 0.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    t = np.eye(4)
    t[:3, :3] = np.column_stack([x, y, z])
    t[:3, 3] = eye
    return t


def render(solids: list[Solid], *, elevation_deg: float = 45.0, azimuth_deg: float = 0.0, distance: float = 0.6,
           target=(0.0, 0.0, 0.08), width: int = 320, height: int = 240, f: float = 320.0) -> Frame:
    """Ray cast the table (a 1 m square, top at z = 0) and ``solids``; see the module docstring."""
    import cv2
    import open3d as o3d

    e, a = np.radians(elevation_deg), np.radians(azimuth_deg)
    eye = np.asarray(target) + distance * np.array([-np.cos(e) * np.cos(a), -np.cos(e) * np.sin(a), np.sin(e)])
    c2w = look_at(eye, target)
    scene = o3d.t.geometry.RaycastingScene()
    import trimesh

    table = trimesh.creation.box(extents=(1.0, 1.0, 0.02))
    table.apply_translation([0, 0, -0.01])
    ids = []
    for m in [table] + [s.mesh() for s in solids]:
        ids.append(scene.add_triangles(o3d.core.Tensor(np.asarray(m.vertices, np.float32)),
                                       o3d.core.Tensor(np.asarray(m.faces, np.uint32))))
    intr = CameraIntrinsics(fx=f, fy=f, cx=width / 2.0, cy=height / 2.0)
    uu, vv = np.meshgrid(np.arange(width, dtype=np.float64), np.arange(height, dtype=np.float64))
    d_cam = np.stack([(uu - intr.cx) / f, (vv - intr.cy) / f, np.ones_like(uu)], axis=-1)  # z = 1: t is depth
    d_world = d_cam @ c2w[:3, :3].T
    rays = np.concatenate([np.broadcast_to(eye, d_world.shape), d_world], axis=-1).astype(np.float32)
    hit = scene.cast_rays(o3d.core.Tensor(rays))
    depth = hit["t_hit"].numpy().astype(np.float32)
    gid = hit["geometry_ids"].numpy().astype(np.int64)
    depth[~np.isfinite(depth)] = np.nan
    which = np.full(gid.shape, -1)
    for k, i in enumerate(ids[1:]):
        which[gid == i] = k
    names = [s.part for s in solids]
    obj = np.isin(which, [k for k, n in enumerate(names) if n is not None])
    rgb = np.full((height, width, 3), 180, np.uint8)
    rgb[obj] = (200, 60, 60)
    obs = Observation(rgb=rgb, depth=depth, intrinsics=intr, in_points=[tuple(int(x) for x in np.argwhere(obj)[0][::-1])],
                      object_name="thing", task="pick up", camera_to_world=c2w)
    vs, us = np.nonzero(obj)
    pts = intr.deproject(us, vs, depth[vs, us].astype(np.float64))
    n_c = c2w[:3, :3].T @ np.array([0.0, 0.0, 1.0])
    plane = [*n_c.tolist(), float(c2w[2, 3])]
    op = ObjectPoints(points=pts, pixels=np.stack([us, vs], axis=1).astype(np.int32), depth_confidence=1.0,
                      n_mask_pixels=int(obj.sum()), n_invalid=0, n_outliers=0, support_plane=plane)
    nodes, parts = [], {}
    for name in dict.fromkeys(n for n in names if n is not None):
        m = np.isin(which, [k for k, n in enumerate(names) if n == name])
        hull = cv2.convexHull(np.argwhere(m)[:, ::-1].astype(np.int32)).reshape(-1, 2).astype(float)
        (cu, cv), (w_, h_), ang = cv2.minAreaRect(hull.astype(np.float32))
        parts[name] = len(nodes)
        nodes.append(ShapeNode(id=f"rect{len(nodes)}", shape="rectangle", polygon_px=[tuple(p) for p in hull],
                               primitive={}, centroid_px=(float(cu), float(cv)), area_px=float(m.sum()),
                               aspect_ratio=float(max(w_, h_) / max(min(w_, h_), 1.0)), angle_deg=float(ang % 180),
                               color="red", label=name))
    return Frame(observation=obs, mask=ObjectMask(mask=obj, method="synthetic"), object_points=op,
                 graph=ShapeGraph(nodes=nodes), parts=parts, camera_to_world=c2w)
