"""Small builders for labelled primitive parts (boxes, cylinders, capsules, convex prisms).

All lengths are metres; the object frame has z up and the object rests on z = 0.
Cylinders and capsules have their axis along the part's local x axis (see PartSpec), so
the helpers here take an axis direction and compute the rotation.
"""
from __future__ import annotations

import math

import numpy as np

from shapegrasp.sim.object_spec import PartSpec

Color = tuple[float, float, float]


def quat_z(yaw: float) -> tuple[float, float, float, float]:
    """Rotation about z by ``yaw`` radians, as (x, y, z, w)."""
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def quat_x_to(direction: tuple[float, float, float]) -> tuple[float, float, float, float]:
    """The rotation (x, y, z, w) that turns the local x axis onto ``direction``."""
    d = np.asarray(direction, dtype=float)
    d = d / np.linalg.norm(d)
    x = np.array([1.0, 0.0, 0.0])
    c = float(np.dot(x, d))
    if c > 1 - 1e-12:
        return (0.0, 0.0, 0.0, 1.0)
    if c < -1 + 1e-12:
        return (0.0, 0.0, 1.0, 0.0)  # half turn about z
    axis = np.cross(x, d)
    axis /= np.linalg.norm(axis)
    half = math.acos(c) / 2
    s = math.sin(half)
    return (float(axis[0] * s), float(axis[1] * s), float(axis[2] * s), math.cos(half))


def box(name: str, center: tuple[float, float, float], half: tuple[float, float, float],
        color: Color, *, yaw: float = 0.0, density: float = 500.0) -> PartSpec:
    """A box with half extents ``half`` (in its own frame), turned by ``yaw`` about z."""
    return PartSpec(name=name, shape="box", size=tuple(float(h) for h in half),
                    position=tuple(float(c) for c in center), rotation_xyzw=quat_z(yaw),
                    color=_clip(color), density=density)


def cylinder(name: str, center: tuple[float, float, float], radius: float, half_length: float,
             color: Color, *, axis: tuple[float, float, float] = (1.0, 0.0, 0.0),
             density: float = 500.0, shape: str = "cylinder") -> PartSpec:
    """A cylinder (or capsule) whose axis points along ``axis``."""
    return PartSpec(name=name, shape=shape, size=(float(radius), float(half_length)),
                    position=tuple(float(c) for c in center), rotation_xyzw=quat_x_to(axis),
                    color=_clip(color), density=density)


def capsule(name: str, center: tuple[float, float, float], radius: float, half_length: float,
            color: Color, *, axis: tuple[float, float, float] = (1.0, 0.0, 0.0),
            density: float = 500.0) -> PartSpec:
    """A capsule: a cylinder of ``half_length`` with hemispherical caps of ``radius``."""
    return cylinder(name, center, radius, half_length, color, axis=axis, density=density,
                    shape="capsule")


def prism(name: str, outline_xy: list[tuple[float, float]], z0: float, z1: float, color: Color,
          *, density: float = 500.0) -> PartSpec:
    """A convex prism: the convex outline (object-frame x, y) extruded from z0 to z1.

    The vertices are given relative to the outline's centroid, which becomes the part's
    position, so the part frame sits inside the part.
    """
    pts = np.asarray(outline_xy, dtype=float)
    cx, cy = pts.mean(axis=0)
    zc = (z0 + z1) / 2
    hz = (z1 - z0) / 2
    verts = [(float(x - cx), float(y - cy), float(s * hz)) for s in (-1.0, 1.0) for x, y in pts]
    return PartSpec(name=name, shape="convex", size=(), vertices=verts,
                    position=(float(cx), float(cy), float(zc)), color=_clip(color),
                    density=density)


def frustum(name: str, x0: float, x1: float, r0: float, r1: float, zc: float, color: Color,
            *, segments: int = 16, density: float = 500.0) -> PartSpec:
    """A convex truncated cone lying along x from x0 (radius r0) to x1 (radius r1), axis at height zc."""
    verts = []
    xm = (x0 + x1) / 2
    for x, r in ((x0, r0), (x1, r1)):
        for k in range(segments):
            a = 2 * math.pi * k / segments
            verts.append((float(x - xm), float(r * math.cos(a)), float(r * math.sin(a))))
    return PartSpec(name=name, shape="convex", size=(), vertices=verts,
                    position=(float(xm), 0.0, float(zc)), color=_clip(color), density=density)


def jitter(rng: np.random.Generator, color: Color, amount: float = 0.04) -> Color:
    """A colour close to ``color`` (so instances of one palette entry still differ)."""
    return _clip(tuple(float(c) + float(rng.uniform(-amount, amount)) for c in color))


def _clip(color: Color) -> Color:
    return tuple(float(min(1.0, max(0.0, c))) for c in color)  # type: ignore[return-value]


def rotate(q: tuple[float, float, float, float], pts: np.ndarray) -> np.ndarray:
    """Rotate (N, 3) points by the unit quaternion q = (x, y, z, w)."""
    x, y, z, w = q
    r = np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])
    return pts @ r.T


def part_points(part: PartSpec, segments: int = 24) -> np.ndarray:
    """Points on the surface of a part, in the object frame (enough for bounds and widths)."""
    if part.shape == "box":
        hx, hy, hz = part.size
        local = np.array([[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1)
                          for sz in (-1, 1)], dtype=float)
    elif part.shape in ("cylinder", "capsule"):
        r, hl = part.size
        a = np.linspace(0, 2 * np.pi, segments, endpoint=False)
        ring = np.stack([np.zeros_like(a), r * np.cos(a), r * np.sin(a)], axis=1)
        local = np.concatenate([ring + [-hl, 0, 0], ring + [hl, 0, 0]])
        if part.shape == "capsule":
            local = np.concatenate([local, [[-hl - r, 0, 0], [hl + r, 0, 0]]])
    else:
        local = np.asarray(part.vertices, dtype=float)
    return rotate(part.rotation_xyzw, local) + np.asarray(part.position, dtype=float)


def bounds(parts: list[PartSpec]) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned (min, max) corners of all parts, object frame."""
    pts = np.concatenate([part_points(p) for p in parts])
    return pts.min(axis=0), pts.max(axis=0)


def rest_on_table(parts: list[PartSpec]) -> list[PartSpec]:
    """Shift the parts so the object is centred in x, y and its lowest point is at z = 0."""
    lo, hi = bounds(parts)
    shift = np.array([-(lo[0] + hi[0]) / 2, -(lo[1] + hi[1]) / 2, -lo[2]])
    return [p.model_copy(update={"position": tuple(float(v) for v in np.asarray(p.position) + shift)})
            for p in parts]
