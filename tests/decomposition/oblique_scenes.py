"""Analytic RGB-D frames of primitive objects on a table, seen from any elevation.

Objects are built from labelled primitives in table coordinates (metres, z up, the table
at z = 0): boxes (``Box``), solid vertical cylinders and open cups (``Cup``: a cylinder
hollow from its floor up). A camera on a sphere around a target point looks at it from
``elevation_deg`` above the table (90 = straight down) and ``azimuth_deg``; every pixel's
ray is intersected with the primitives and the table, so the depth, the mask, the true
support plane and a per-pixel part label are exact (plus optional Gaussian depth noise).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shapegrasp.artifacts import CameraIntrinsics, ObjectMask, ObjectPoints, Observation
from shapegrasp.shapes.ray_solids import box_interval, cylinder_interval


@dataclass(frozen=True)
class Box:
    part: str
    lo: tuple[float, float, float]
    hi: tuple[float, float, float]


@dataclass(frozen=True)
class Cup:
    """A vertical cylinder about (x, y), 0 <= z <= height; hollow above ``floor`` inside
    radius - wall (wall = 0: a solid cylinder)."""

    part: str
    x: float
    y: float
    radius: float
    height: float
    wall: float = 0.0
    floor: float = 0.0






def first_hit(o: np.ndarray, d: np.ndarray, prim) -> np.ndarray:
    """Ray parameter of the first surface of ``prim`` (inf where the ray misses it)."""
    if isinstance(prim, Box):
        t0, t1 = box_interval(o, d, prim.lo, prim.hi)
        return np.where((t1 >= t0) & (t0 > 0), t0, np.inf)
    a0, a1 = cylinder_interval(o, d, prim.x, prim.y, prim.radius, 0.0, prim.height)
    hit = (a1 >= a0) & (a0 > 0)
    if prim.wall <= 0:
        return np.where(hit, a0, np.inf)
    b0, b1 = cylinder_interval(o, d, prim.x, prim.y, prim.radius - prim.wall, prim.floor, prim.height + 1.0)
    in_cavity = (b1 >= b0) & (a0 >= b0) & (a0 <= b1)
    return np.where(hit, np.where(in_cavity, np.where(b1 < a1, b1, np.inf), a0), np.inf)


@dataclass
class Frame:
    observation: Observation
    mask: ObjectMask
    points: ObjectPoints
    labels: np.ndarray  # (H, W) int: 0 background, k = the k-th part name (1-based) of ``parts``
    parts: list[str]

    def part_mask(self, name: str) -> np.ndarray:
        return self.labels == self.parts.index(name) + 1


def camera_to_world(target, elevation_deg: float, azimuth_deg: float, distance_m: float) -> np.ndarray:
    """OpenCV-convention camera pose (x right, y down, z forward) looking at ``target``."""
    e, a = np.radians(elevation_deg), np.radians(azimuth_deg)
    eye = np.asarray(target, float) + distance_m * np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    z = np.asarray(target, float) - eye
    z /= np.linalg.norm(z)
    down = np.array([np.cos(a), np.sin(a), -1.0])  # image down: towards the camera's foot
    y = down - down.dot(z) * z
    y /= np.linalg.norm(y)
    pose = np.eye(4)
    pose[:3, :3] = np.stack([np.cross(y, z), y, z], axis=1)
    pose[:3, 3] = eye
    return pose


def render(prims, *, elevation_deg: float, azimuth_deg: float = 0.0, size=(480, 360), fovy_deg: float = 45.0,
           distance_m: float = 0.45, target=(0.0, 0.0, 0.03), noise_m: float = 0.0, seed: int = 0) -> Frame:
    """Ray-cast the primitives and the table z = 0 into a frame (true support plane given)."""
    w, h = size
    f = 0.5 * h / np.tan(np.radians(fovy_deg) / 2)
    intr = CameraIntrinsics(fx=f, fy=f, cx=(w - 1) / 2, cy=(h - 1) / 2)
    pose = camera_to_world(target, elevation_deg, azimuth_deg, distance_m)
    rot, eye = pose[:3, :3], pose[:3, 3]
    u, v = np.meshgrid(np.arange(w), np.arange(h))
    d_cam = np.stack([(u - intr.cx) / f, (v - intr.cy) / f, np.ones((h, w))], axis=-1)
    d = d_cam @ rot.T  # world directions; the ray parameter is the camera depth z
    o = np.broadcast_to(eye, d.shape)
    with np.errstate(divide="ignore"):
        depth = np.where(d[..., 2] < 0, -eye[2] / d[..., 2], np.inf)
    names = list(dict.fromkeys(p.part for p in prims))
    labels = np.zeros((h, w), np.int32)
    for prim in prims:
        t = first_hit(o, d, prim)
        nearer = t < depth
        depth[nearer] = t[nearer]
        labels[nearer] = names.index(prim.part) + 1
    rng = np.random.default_rng(seed)
    depth = depth + (rng.normal(0.0, noise_m, depth.shape) if noise_m else 0.0)
    depth = np.where(np.isfinite(depth), depth, np.nan).astype(np.float32)
    mask = labels > 0
    vv, uu = np.nonzero(mask)
    pts = intr.deproject(uu, vv, depth[vv, uu].astype(np.float64))
    n_cam = rot.T @ np.array([0.0, 0.0, 1.0])  # table normal in the camera frame
    plane = [*n_cam.tolist(), float(eye[2])]  # n . X + d = height above the table
    rgb = np.full((h, w, 3), 200, np.uint8)
    rgb[mask] = (150, 90, 40)
    obs = Observation(rgb=rgb, depth=depth, intrinsics=intr, in_points=[(int(uu[len(uu) // 2]), int(vv[len(vv) // 2]))],
                      object_name="thing", task="pick up")
    n_mask = int(mask.sum())
    op = ObjectPoints(points=pts, pixels=np.stack([uu, vv], 1).astype(np.int32), depth_confidence=1.0,
                      n_mask_pixels=n_mask, n_invalid=0, n_outliers=0, support_plane=plane)
    return Frame(obs, ObjectMask(mask=mask, method="synthetic"), op, labels, names)


def mug(handle_side: float = 1.0, hollow: bool = True) -> list:
    """A 9.5 cm mug (radius 4.2 cm, 5 mm wall) with a C-shaped handle along +x (or -x)."""
    s = handle_side
    x0, x1 = sorted((s * 0.038, s * 0.075))
    xo0, xo1 = sorted((s * 0.063, s * 0.075))
    return [Cup("body", 0.0, 0.0, 0.042, 0.095, 0.005 if hollow else 0.0, 0.008),
            Box("handle", (x0, -0.006, 0.07), (x1, 0.006, 0.085)),
            Box("handle", (x0, -0.006, 0.015), (x1, 0.006, 0.03)),
            Box("handle", (xo0, -0.006, 0.015), (xo1, 0.006, 0.085))]


def box(lx: float = 0.12, ly: float = 0.07, lz: float = 0.06) -> list:
    return [Box("body", (-lx / 2, -ly / 2, 0.0), (lx / 2, ly / 2, lz))]


def knife() -> list:
    """A table knife lying flat: a 12 cm handle 2 cm wide and 1.8 cm thick, a 14 cm blade
    2.4 cm wide and 2 mm thick on the same base."""
    return [Box("handle", (-0.12, -0.01, 0.0), (0.0, 0.01, 0.018)),
            Box("blade", (0.0, -0.012, 0.0), (0.14, 0.012, 0.002))]


def square_frame(outer: float = 0.10, bar: float = 0.02, height: float = 0.03) -> list:
    """A square frame lying flat: four bars round a through-hole the table shows through."""
    o, i = outer / 2, outer / 2 - bar
    return [Box("frame", (-o, -o, 0.0), (o, -i, height)), Box("frame", (-o, i, 0.0), (o, o, height)),
            Box("frame", (-o, -i, 0.0), (-i, i, height)), Box("frame", (i, -i, 0.0), (o, i, height))]
