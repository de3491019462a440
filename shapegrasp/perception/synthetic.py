"""A small ray-casting renderer of tabletop RGB-D frames with ground truth, for the bundled
sample and for tests.

World frame: the table is the plane z = 0, z up. Objects are unions of primitives (boxes
with a yaw, upright cylinders, spheres). The camera looks at a point on the table from
above, optionally tilted. Depth gets the artifacts of a structured-light / stereo sensor:
noise growing with range (sigma = 1.2 mm + 1.9 mm/m^2 (z - 0.4 m)^2), millimetre
quantisation, dropouts (holes, 0) in small blobs and along depth edges, and flying pixels
that mix foreground and background depth at discontinuities.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from ..artifacts import CameraIntrinsics


@dataclass
class Primitive:
    """One solid. ``size``: box (lx, ly, lz) full extents; cylinder (radius, height);
    sphere (radius,). ``center`` is the solid's centre in the world (metres)."""

    kind: str
    center: tuple[float, float, float]
    size: tuple[float, ...]
    color: tuple[int, int, int]
    object_id: int
    part_id: int = 1
    yaw_deg: float = 0.0
    grain: float = 0.0  # amplitude of a wood-grain stripe texture along the local x axis


@dataclass
class RenderedFrame:
    """A rendered frame and its ground truth (labels are 0 on the table)."""

    rgb: np.ndarray
    depth: np.ndarray  # float32 metres, NaN where the sensor gave nothing
    depth_clean: np.ndarray  # float32 metres without sensor artifacts
    intrinsics: CameraIntrinsics
    camera_to_world: np.ndarray
    object_ids: np.ndarray  # (H, W) int32
    part_ids: np.ndarray  # (H, W) int32, part id of the hit primitive
    table_plane_camera: np.ndarray  # [a, b, c, d] of the table in the camera frame
    extra: dict = field(default_factory=dict)

    def mask(self, object_id: int) -> np.ndarray:
        return self.object_ids == object_id


def look_at(eye: np.ndarray, target: np.ndarray) -> np.ndarray:
    """4x4 camera-to-world pose; camera x right, y down, z forward; image down ~ world -y."""
    z = target - eye
    z = z / np.linalg.norm(z)
    down_hint = np.array([0.0, -1.0, 0.0])
    x = np.cross(down_hint, z)
    x = x / np.linalg.norm(x)
    y = np.cross(z, x)
    pose = np.eye(4)
    pose[:3, :3] = np.stack([x, y, z], axis=1)
    pose[:3, 3] = eye
    return pose


def _rot_z(deg: float) -> np.ndarray:
    a = np.deg2rad(deg)
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _hit_box(o: np.ndarray, d: np.ndarray, p: Primitive) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t, world normal, local hit point) for rays o + t d against an oriented box; t = inf on miss."""
    r = _rot_z(p.yaw_deg)
    lo = (o - np.asarray(p.center)) @ r  # world -> local is R^T x, written as x R for rows
    ld = d @ r
    half = np.asarray(p.size) / 2.0
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / np.where(np.abs(ld) < 1e-12, 1e-12, ld)
        t1 = (-half - lo) * inv
        t2 = (half - lo) * inv
    tnear = np.minimum(t1, t2)
    tfar = np.maximum(t1, t2)
    t_in = tnear.max(axis=1)
    axis = tnear.argmax(axis=1)
    t_out = tfar.min(axis=1)
    hit = (t_out >= t_in) & (t_out > 0) & (t_in > 0)
    t = np.where(hit, t_in, np.inf)
    n_local = np.zeros_like(ld)
    n_local[np.arange(len(ld)), axis] = -np.sign(ld[np.arange(len(ld)), axis])
    local_hit = lo + t_in[:, None] * ld
    return t, n_local @ r.T, local_hit


def _hit_cylinder(o: np.ndarray, d: np.ndarray, p: Primitive):
    radius, height = p.size
    c = np.asarray(p.center)
    lo = o - c
    a = d[:, 0] ** 2 + d[:, 1] ** 2
    b = 2 * (lo[:, 0] * d[:, 0] + lo[:, 1] * d[:, 1])
    cc = lo[:, 0] ** 2 + lo[:, 1] ** 2 - radius ** 2
    disc = b * b - 4 * a * cc
    with np.errstate(invalid="ignore", divide="ignore"):
        t_side = (-b - np.sqrt(disc)) / (2 * a)
    z_side = lo[:, 2] + t_side * d[:, 2]
    side_ok = (disc >= 0) & (t_side > 0) & (np.abs(z_side) <= height / 2)
    with np.errstate(invalid="ignore", divide="ignore"):
        t_top = (height / 2 - lo[:, 2]) / d[:, 2]
    top_pt = lo + t_top[:, None] * d
    top_ok = (t_top > 0) & (top_pt[:, 0] ** 2 + top_pt[:, 1] ** 2 <= radius ** 2)
    t = np.full(len(d), np.inf)
    t[side_ok] = t_side[side_ok]
    use_top = top_ok & (t_top < t)
    t[use_top] = t_top[use_top]
    hitp = lo + np.where(np.isfinite(t), t, 0)[:, None] * d
    n = np.zeros_like(d)
    n[:, :2] = hitp[:, :2] / radius
    n[use_top] = (0.0, 0.0, 1.0)
    return t, n, hitp


def _hit_sphere(o: np.ndarray, d: np.ndarray, p: Primitive):
    radius = p.size[0]
    lo = o - np.asarray(p.center)
    a = (d * d).sum(1)
    b = 2 * (lo * d).sum(1)
    cc = (lo * lo).sum(1) - radius ** 2
    disc = b * b - 4 * a * cc
    with np.errstate(invalid="ignore"):
        t = (-b - np.sqrt(disc)) / (2 * a)
    ok = (disc >= 0) & (t > 0)
    t = np.where(ok, t, np.inf)
    hitp = lo + np.where(ok, t, 0)[:, None] * d
    return t, hitp / radius, hitp


_HIT = {"box": _hit_box, "cylinder": _hit_cylinder, "sphere": _hit_sphere}


def _smooth_noise(rng: np.random.Generator, shape: tuple[int, int], sigma: float) -> np.ndarray:
    n = cv2.GaussianBlur(rng.standard_normal(shape).astype(np.float32), (0, 0), sigma)
    return n / (n.std() + 1e-9)


def render(primitives: list[Primitive], *, width: int = 320, height: int = 240, fov_deg: float = 58.0,
           eye: tuple[float, float, float] = (0.0, -0.1, 0.6), target: tuple[float, float, float] = (0.0, 0.0, 0.0),
           table_color: tuple[int, int, int] = (196, 198, 204), seed: int = 0, artifacts: bool = True,
           n_hole_blobs: int = 5, flying_fraction: float = 0.35, edge_dropout: float = 0.15) -> RenderedFrame:
    """Ray-cast the table and primitives; return RGB, noisy depth and ground truth."""
    rng = np.random.default_rng(seed)
    f = (width / 2) / np.tan(np.deg2rad(fov_deg) / 2)
    K = CameraIntrinsics(fx=f, fy=f, cx=(width - 1) / 2, cy=(height - 1) / 2)
    pose = look_at(np.asarray(eye, float), np.asarray(target, float))
    rot, origin = pose[:3, :3], pose[:3, 3]
    vv, uu = np.mgrid[0:height, 0:width]
    d_cam = np.stack([(uu.ravel() - K.cx) / K.fx, (vv.ravel() - K.cy) / K.fy, np.ones(uu.size)], axis=1)
    d = d_cam @ rot.T  # camera z component of d is 1, so the ray parameter t is the depth
    o = np.broadcast_to(origin, d.shape)

    with np.errstate(divide="ignore"):
        t_best = np.where(d[:, 2] < 0, -origin[2] / d[:, 2], np.inf)
    normal = np.tile([0.0, 0.0, 1.0], (len(d), 1))
    obj = np.zeros(len(d), np.int32)
    part = np.zeros(len(d), np.int32)
    color = np.tile(np.asarray(table_color, float), (len(d), 1))
    shade_tex = np.ones(len(d))
    for prim in primitives:
        t, n, local = _HIT[prim.kind](o, d, prim)
        closer = t < t_best
        t_best[closer] = t[closer]
        normal[closer] = n[closer]
        obj[closer] = prim.object_id
        part[closer] = prim.part_id
        color[closer] = prim.color
        if prim.grain:
            g = 1 + prim.grain * np.sin(local[:, 0] * 900.0 + 3.0 * np.sin(local[:, 0] * 70.0 + local[:, 1] * 400.0))
            shade_tex[closer] = g[closer]

    light = np.array([0.35, -0.45, 1.0])
    light /= np.linalg.norm(light)
    lambert = np.clip(normal @ light, 0, 1)
    table = obj == 0
    texture = 1 + 0.04 * _smooth_noise(rng, (height, width), 6).ravel()
    texture[~table] = 1 + 0.02 * _smooth_noise(rng, (height, width), 1.5).ravel()[~table]
    shade = (0.35 + 0.65 * lambert) * shade_tex * texture
    rgb = color * shade[:, None]
    rgb = rgb.reshape(height, width, 3)
    rgb = cv2.GaussianBlur(rgb.astype(np.float32), (3, 3), 0.7)
    rgb = rgb + rng.normal(0, 2.0, rgb.shape)
    rgb = np.clip(rgb, 0, 255).round().astype(np.uint8)

    depth_clean = np.where(np.isfinite(t_best), t_best, np.nan).reshape(height, width).astype(np.float32)
    depth = depth_clean.astype(np.float64).copy()
    if artifacts:
        depth = _sensor_artifacts(rng, depth, n_hole_blobs, flying_fraction, edge_dropout)

    n_world = np.array([0.0, 0.0, 1.0])
    n_cam = rot.T @ n_world
    d_cam_plane = -float(n_cam @ (rot.T @ (np.zeros(3) - origin)))
    return RenderedFrame(rgb=rgb, depth=depth.astype(np.float32), depth_clean=depth_clean, intrinsics=K,
                         camera_to_world=pose, object_ids=obj.reshape(height, width),
                         part_ids=part.reshape(height, width),
                         table_plane_camera=np.array([*n_cam, d_cam_plane]))


def _sensor_artifacts(rng: np.random.Generator, depth: np.ndarray, n_blobs: int,
                      flying_fraction: float, edge_dropout: float) -> np.ndarray:
    h, w = depth.shape
    clean = depth.copy()
    sigma = 0.0012 + 0.0019 * (clean - 0.4) ** 2
    depth = clean + rng.standard_normal(clean.shape) * sigma
    # depth edges: a neighbour more than 1.5 cm nearer or farther
    pad = np.pad(clean, 1, mode="edge")
    neigh = np.stack([pad[1:-1, :-2], pad[1:-1, 2:], pad[:-2, 1:-1], pad[2:, 1:-1]])
    step = neigh - clean[None]
    edge = np.abs(step).max(axis=0) > 0.015
    ey, ex = np.nonzero(edge)
    pick = rng.random(len(ey))
    fly = pick < flying_fraction
    far = np.abs(step[:, ey, ex]).argmax(axis=0)
    other = neigh[far, ey, ex]
    mix = rng.uniform(0.2, 0.8, len(ey))
    depth[ey[fly], ex[fly]] = (mix * clean[ey, ex] + (1 - mix) * other)[fly]
    drop = (pick >= flying_fraction) & (pick < flying_fraction + edge_dropout)
    depth[ey[drop], ex[drop]] = 0.0
    for _ in range(n_blobs):
        cy, cx = rng.integers(0, h), rng.integers(0, w)
        ax = int(rng.integers(2, 7)), int(rng.integers(2, 5))
        blob = np.zeros((h, w), np.uint8)
        cv2.ellipse(blob, (int(cx), int(cy)), ax, float(rng.uniform(0, 180)), 0, 360, 1, -1)
        depth[blob > 0] = 0.0
    depth = np.round(depth * 1000.0) / 1000.0  # millimetre quantisation
    depth[~np.isfinite(depth) | (depth <= 0)] = np.nan
    return depth


def hammer(object_id: int = 1, center: tuple[float, float] = (0.0, 0.0), yaw_deg: float = 25.0,
           handle_length: float = 0.22) -> list[Primitive]:
    """A hammer lying on the table: wooden handle (part 1) and a taller steel head (part 2)."""
    r = _rot_z(yaw_deg)
    cx, cy = center
    hl, hw = handle_length, 0.028
    head_len, head_w, head_h = 0.11, 0.036, 0.040
    handle_c = np.array([cx, cy, 0.0]) + r @ np.array([-head_w / 2, 0.0, 0.0])
    head_c = np.array([cx, cy, 0.0]) + r @ np.array([hl / 2, 0.0, 0.0])
    return [
        Primitive("box", (handle_c[0], handle_c[1], hw / 2), (hl, hw, hw), (150, 96, 52),
                  object_id, 1, yaw_deg, grain=0.06),
        Primitive("box", (head_c[0], head_c[1], head_h / 2), (head_w, head_len, head_h), (112, 114, 122),
                  object_id, 2, yaw_deg),
    ]


def sample_hammer_frame(seed: int = 0) -> tuple[RenderedFrame, dict]:
    """The bundled sample: a hammer on a table, camera 0.6 m above, tilted about 10 degrees."""
    prims = hammer(1, center=(-0.01, 0.005), yaw_deg=25.0)
    frame = render(prims, eye=(0.0, -0.105, 0.595), target=(0.0, 0.0, 0.0), seed=seed)
    request = {"object": "hammer", "task": "hand over",
               "in_points": [_pixel_of(frame, prims[0]), _pixel_of(frame, prims[1])],
               "part_names": {"1": "handle", "2": "head"}}
    return frame, request


def cluttered_frame(seed: int = 1, width: int = 320, height: int = 240) -> tuple[RenderedFrame, dict]:
    """A hammer among other objects, a box touching its head, camera tilted about 25 degrees."""
    target = hammer(1, center=(0.0, 0.0), yaw_deg=-15.0, handle_length=0.2)
    head = target[1]
    r = _rot_z(-15.0)
    touching_c = np.array(head.center[:2]) + (r @ np.array([head.size[0] / 2 + 0.03, 0.0, 0.0]))[:2]
    others = [
        Primitive("box", (touching_c[0], touching_c[1], 0.03), (0.06, 0.09, 0.06), (60, 110, 170), 2, 1, -15.0),
        Primitive("cylinder", (-0.12, 0.11, 0.05), (0.04, 0.10), (200, 60, 50), 3),
        Primitive("box", (-0.12, 0.11 - 0.052, 0.05), (0.018, 0.03, 0.012), (200, 60, 50), 3, 2),
        Primitive("sphere", (0.12, 0.12, 0.03), (0.03,), (90, 160, 80), 4),
        Primitive("box", (-0.05, -0.13, 0.012), (0.14, 0.09, 0.024), (170, 160, 90), 5, 1, 10.0),
    ]
    frame = render(target + others, width=width, height=height, eye=(0.05, -0.28, 0.55),
                   target=(0.0, 0.0, 0.0), seed=seed, n_hole_blobs=8)
    request = {"object": "hammer", "task": "hand over",
               "in_points": [_pixel_of(frame, target[0]), _pixel_of(frame, target[1])]}
    return frame, request


def _pixel_of(frame: RenderedFrame, prim: Primitive) -> list[int]:
    """The visible pixel of a primitive nearest its projected centre (an in-point on it)."""
    K = frame.intrinsics
    world_to_cam = np.linalg.inv(frame.camera_to_world)
    top = np.array([*prim.center[:2], prim.center[2] + (prim.size[-1] / 2 if prim.kind == "box" else 0), 1.0])
    uv = K.project((world_to_cam @ top)[None, :3])[0]
    sel = (frame.object_ids == prim.object_id) & (frame.part_ids == prim.part_id)
    ys, xs = np.nonzero(sel)
    i = int(np.argmin((xs - uv[0]) ** 2 + (ys - uv[1]) ** 2))
    return [int(xs[i]), int(ys[i])]
