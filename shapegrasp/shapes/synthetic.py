"""Synthetic RGB-D frames of flat parts lying on a support plane, with exact masks.

For tests and benchmarks of the graph builder and grasp planner: every part is a convex
polygon given in metres in the support plane's own 2D frame, raised ``height`` above the
plane (its top face, parallel to the plane). Depth is exact ray casting, so known sizes,
positions and axes can be checked against what the stages measure.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np
from matplotlib.path import Path as MplPath

from shapegrasp.artifacts import (CameraIntrinsics, ConvexPart, ObjectMask, ObjectPoints, Observation,
                                  SelectedDecomposition)


@dataclass
class FlatPart:
    """A convex polygon (metres, in-plane coordinates) whose top face is ``height`` above the plane."""

    polygon_m: Sequence[Sequence[float]]
    height: float = 0.02
    rgb: tuple[int, int, int] = (255, 0, 0)


@dataclass
class SyntheticScene:
    """What ``render_flat_parts`` made: the stage inputs plus the geometry used."""

    observation: Observation
    mask: ObjectMask
    object_points: ObjectPoints
    parts: SelectedDecomposition
    plane: list[float]  # [a, b, c, d], normal towards the camera
    origin: np.ndarray  # plane point of in-plane (0, 0), camera frame
    e1: np.ndarray
    e2: np.ndarray
    normal: np.ndarray
    part_masks: list[np.ndarray] = field(default_factory=list)

    def to_camera(self, xy: Sequence[float], height: float) -> np.ndarray:
        """In-plane (x, y) at ``height`` above the plane -> camera-frame point."""
        return self.origin + xy[0] * self.e1 + xy[1] * self.e2 + height * self.normal


def render_flat_parts(parts: Sequence[FlatPart], *, width: int = 320, height: int = 240, f: float = 300.0,
                      distance: float = 0.6, tilt_deg: float = 0.0, table_rgb=(200, 200, 200),
                      camera_to_world: np.ndarray | None = None) -> SyntheticScene:
    """Render ``parts`` on a plane ``distance`` m in front of the camera, tilted about the camera x axis."""
    intr = CameraIntrinsics(fx=f, fy=f, cx=width / 2.0, cy=height / 2.0)
    t = np.radians(tilt_deg)
    normal = np.array([0.0, np.sin(t), -np.cos(t)])  # towards the camera
    origin = np.array([0.0, 0.0, distance])
    e1 = np.array([1.0, 0.0, 0.0])
    e2 = np.cross(normal, e1)
    uu, vv = np.meshgrid(np.arange(width, dtype=np.float64), np.arange(height, dtype=np.float64))
    rays = np.stack([(uu - intr.cx) / intr.fx, (vv - intr.cy) / intr.fy, np.ones_like(uu)], axis=-1)
    depth = np.full((height, width), np.nan)
    rgb = np.empty((height, width, 3), np.uint8)
    rgb[:] = table_rgb
    lam = ((origin @ normal) / (rays @ normal))  # table hit
    depth[:] = lam
    label = np.zeros((height, width), np.int32)
    convex_parts = []
    for k, part in enumerate(parts, start=1):
        top = origin + part.height * normal
        lam = (top @ normal) / (rays @ normal)
        hit = rays * lam[..., None] - top
        xy = np.stack([hit @ e1, hit @ e2], axis=-1).reshape(-1, 2)
        poly = np.asarray(part.polygon_m, dtype=np.float64)
        inside = MplPath(poly).contains_points(xy).reshape(height, width) & (lam < depth)
        depth[inside] = lam[inside]
        label[inside] = k
        rgb[inside] = part.rgb
        corners = np.array([top + x * e1 + y * e2 for x, y in poly])
        convex_parts.append(intr.project(corners))
    masks = [label == k for k in range(1, len(parts) + 1)]  # after occlusion by later parts
    z = depth[..., None] * rays  # camera-frame points
    obj = label > 0
    vs, us = np.nonzero(obj)
    obs = Observation(rgb=rgb, depth=depth.astype(np.float32), intrinsics=intr,
                      in_points=[(int(us[len(us) // 2]), int(vs[len(vs) // 2]))] if len(us) else [(0, 0)],
                      object_name="thing", task="pick up", camera_to_world=camera_to_world)
    mask = ObjectMask(mask=obj, method="synthetic")
    plane = [*normal.tolist(), float(-(origin @ normal))]
    pts = ObjectPoints(points=z[vs, us].astype(np.float64), pixels=np.stack([us, vs], axis=1).astype(np.int32),
                       depth_confidence=1.0, n_mask_pixels=int(obj.sum()), n_invalid=0, n_outliers=0,
                       support_plane=plane)
    sel = SelectedDecomposition(source="2d", gamma=0.1, reason="synthetic",
                                parts=[ConvexPart(polygon_px=[tuple(map(float, p)) for p in px],
                                                  area_px=float(m.sum())) for px, m in zip(convex_parts, masks)])
    return SyntheticScene(observation=obs, mask=mask, object_points=pts, parts=sel, plane=plane,
                          origin=origin, e1=e1, e2=e2, normal=normal, part_masks=masks)


def rectangle_m(length: float, width: float, angle_deg: float = 0.0,
                center: Sequence[float] = (0.0, 0.0)) -> np.ndarray:
    """Corners of a length x width rectangle rotated by ``angle_deg`` in the plane (metres)."""
    a = np.radians(angle_deg)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    c = np.array([[-length / 2, -width / 2], [length / 2, -width / 2], [length / 2, width / 2],
                  [-length / 2, width / 2]])
    return c @ rot.T + np.asarray(center, dtype=np.float64)
