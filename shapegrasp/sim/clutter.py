"""Clutter: neighbour objects standing on the table touching (or a few mm from) the target.

Placement works on footprints: each part's outline seen from above (the convex hull of its
geometry projected on the table), so a neighbour placed at a footprint gap g >= 0 from the
target cannot overlap it in 3D (it may stand under an overhanging part only if the gap is
g there too). A neighbour is turned by a random yaw, sent in along a random direction from
the target until its footprint comes within a drawn gap in (0, ``gap_max_m``] of the
target's, and kept if it is clear of the neighbours already placed. Directions within
``clear_half_angle_deg`` of the camera's side are not used: the user has to see the object
to click on it, so nothing stands between it and the camera.

Neighbours are plain shapes (boxes, upright cylinders) or objects the caller hands in (the
benchmark's dev-split catalog objects); they are physical (the arm may hit them) but are no
part of the target's ground truth.
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from .object_spec import ObjectSpec, PartSpec

CIRCLE = np.linspace(0.0, 2 * np.pi, 24, endpoint=False)
STEP_M = 0.001  # how far a neighbour moves in per step while looking for the contact
SIMPLE_COLOURS = ((0.85, 0.2, 0.15), (0.2, 0.45, 0.8), (0.95, 0.8, 0.2), (0.3, 0.65, 0.35),
                  (0.9, 0.9, 0.88), (0.15, 0.15, 0.17), (0.6, 0.4, 0.25), (0.7, 0.5, 0.75))


@dataclass
class Footprint:
    """An object's outline on the table: one convex polygon (CCW, (K, 2) world x, y) per part,
    and the height of its highest point above the table."""

    hulls: list[np.ndarray]
    top: float

    @property
    def points(self) -> np.ndarray:
        return np.concatenate(self.hulls)

    def centre(self) -> np.ndarray:
        pts = self.points
        return (pts.min(0) + pts.max(0)) / 2.0

    def radius(self) -> float:
        return float(np.linalg.norm(self.points - self.centre(), axis=1).max())


def part_points(part: PartSpec) -> np.ndarray:
    """(N, 3) points spanning the part's geometry (its hull), in the object frame."""
    if part.shape == "box":
        hx, hy, hz = part.size[:3]
        local = np.array([[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    elif part.shape in ("cylinder", "capsule"):
        r, hl = float(part.size[0]), float(part.size[1])
        ring = np.stack([np.zeros_like(CIRCLE), r * np.cos(CIRCLE), r * np.sin(CIRCLE)], 1)
        local = np.concatenate([ring + [s * hl, 0.0, 0.0] for s in (-1, 1)])
        if part.shape == "capsule":  # the caps: spheres of radius r at both ends
            lat = np.radians([-60.0, -30.0, 0.0, 30.0, 60.0])
            sphere = np.array([[r * np.sin(b), r * np.cos(b) * np.cos(a), r * np.cos(b) * np.sin(a)]
                               for b in lat for a in CIRCLE] + [[r, 0, 0], [-r, 0, 0]])
            local = np.concatenate([local] + [sphere + [s * hl, 0.0, 0.0] for s in (-1, 1)])
    else:
        local = np.asarray(part.vertices, dtype=float)
    return Rotation.from_quat(part.rotation_xyzw).apply(local) + np.asarray(part.position)


def hull_2d(points: np.ndarray) -> np.ndarray:
    """Convex hull (CCW, no repeated end) of 2D points (Andrew's monotone chain)."""
    pts = np.unique(np.round(np.asarray(points, dtype=float), 9), axis=0)
    if len(pts) < 3:
        return pts

    def half(seq: np.ndarray) -> list[np.ndarray]:
        out: list[np.ndarray] = []
        for p in seq:
            while len(out) >= 2 and _cross(out[-1] - out[-2], p - out[-2]) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = half(pts), half(pts[::-1])
    return np.array(lower[:-1] + upper[:-1])


def _cross(a: np.ndarray, b: np.ndarray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def footprint(spec: ObjectSpec, position, quat_wxyz, table_top_z: float = 0.0) -> Footprint:
    """The footprint of ``spec`` standing at ``position`` with orientation ``quat_wxyz`` (world)."""
    w, x, y, z = quat_wxyz
    R = Rotation.from_quat([x, y, z, w])
    hulls, top = [], -np.inf
    for part in spec.parts:
        pts = R.apply(part_points(part)) + np.asarray(position, dtype=float)
        hulls.append(hull_2d(pts[:, :2]))
        top = max(top, float(pts[:, 2].max()))
    return Footprint(hulls=hulls, top=top - table_top_z)


def polygon_gap(a: np.ndarray, b: np.ndarray) -> float:
    """Signed gap between two convex polygons: their distance, or minus the depth of their
    overlap (the least separating-axis overlap)."""
    overlap = np.inf
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=0) - poly
        normals = np.stack([edges[:, 1], -edges[:, 0]], 1)
        normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-15)
        pa, pb = a @ normals.T, b @ normals.T
        sep = np.maximum(pb.min(0) - pa.max(0), pa.min(0) - pb.max(0))
        if sep.max() > 0:
            return min(_vertex_edge_distance(a, b), _vertex_edge_distance(b, a))
        overlap = min(overlap, float(-sep.max()))
    return -overlap


def _vertex_edge_distance(pts: np.ndarray, poly: np.ndarray) -> float:
    start, end = poly, np.roll(poly, -1, axis=0)
    d = end - start
    t = np.clip(((pts[:, None, :] - start[None]) * d[None]).sum(-1) / np.maximum((d * d).sum(-1), 1e-15), 0, 1)
    nearest = start[None] + t[..., None] * d[None]
    return float(np.linalg.norm(pts[:, None, :] - nearest, axis=-1).min())


def footprint_gap(a: Footprint, b: Footprint) -> float:
    """Signed gap between two footprints (negative: they overlap)."""
    return min(polygon_gap(p, q) for p in a.hulls for q in b.hulls)


def simple_shape(rng: np.random.Generator, k: int) -> ObjectSpec:
    """A plain box or upright cylinder (4-12 cm across, 3-12 cm tall) standing on z = 0."""
    colour = SIMPLE_COLOURS[int(rng.integers(len(SIMPLE_COLOURS)))]
    material = "glossy" if rng.random() < 0.3 else "matte"
    if rng.random() < 0.5:
        half = (float(rng.uniform(0.02, 0.06)), float(rng.uniform(0.02, 0.05)), float(rng.uniform(0.015, 0.06)))
        part = PartSpec(name="box", shape="box", size=half, position=(0.0, 0.0, half[2]), color=colour,
                        material=material, density=400.0)
    else:
        r, hl = float(rng.uniform(0.02, 0.045)), float(rng.uniform(0.02, 0.06))
        s = float(np.sqrt(0.5))  # local x (the cylinder's axis) turned onto world z
        part = PartSpec(name="cylinder", shape="cylinder", size=(r, hl), position=(0.0, 0.0, hl),
                        rotation_xyzw=(0.0, -s, 0.0, s), color=colour, material=material, density=400.0)
    return ObjectSpec(object_id=f"clutter_{part.name}_{k}", category=part.name, parts=[part])


def neighbour_specs(rng: np.random.Generator, n: int, source: str, candidates: Sequence[str],
                    build: Callable[[str], ObjectSpec] | None, max_size_m: float) -> list[ObjectSpec]:
    """``n`` neighbours: plain shapes, catalog objects (``candidates`` built by ``build``, those
    wider than ``max_size_m`` skipped) or a coin toss between them (``source``: shapes |
    catalog | mixed). A catalog draw that finds nothing small enough gives a plain shape."""
    out: list[ObjectSpec] = []
    for k in range(n):
        want_catalog = source == "catalog" or (source == "mixed" and rng.random() < 0.5)
        spec = None
        if want_catalog and candidates and build is not None:
            for i in rng.permutation(len(candidates))[:8]:
                cand = build(candidates[int(i)])
                if 2 * footprint(cand, (0, 0, 0), (1, 0, 0, 0)).radius() <= max_size_m:
                    spec = cand
                    break
        out.append(spec if spec is not None else simple_shape(rng, k))
    return out


def _angle_gap_deg(a: float, b: float) -> float:
    return abs((a - b + 180.0) % 360.0 - 180.0)


def place_neighbours(rng: np.random.Generator, target: Footprint, specs: Sequence[ObjectSpec], *,
                     gap_max_m: float, camera_azimuth_deg: float, clear_half_angle_deg: float,
                     table_top_z: float, drop_m: float = 0.0005, tries: int = 24,
                     ) -> list[tuple[ObjectSpec, tuple[float, ...], float]]:
    """Poses for the neighbours: [(spec, (x, y, z, qw, qx, qy, qz), gap to the target)];
    a neighbour that finds no free place in ``tries`` directions is left out."""
    placed: list[tuple[ObjectSpec, tuple[float, ...], float]] = []
    others: list[Footprint] = []
    centre = target.centre()
    for spec in specs:
        for _ in range(tries):
            theta = float(rng.uniform(0.0, 360.0))
            yaw = float(rng.uniform(0.0, 2 * np.pi))
            want = float(rng.uniform(0.1, 1.0)) * gap_max_m if gap_max_m > 0 else 0.0
            if _angle_gap_deg(theta, camera_azimuth_deg) < clear_half_angle_deg:
                continue
            q = (float(np.cos(yaw / 2)), 0.0, 0.0, float(np.sin(yaw / 2)))
            own = footprint(spec, (0.0, 0.0, 0.0), q)
            offset = -own.centre()
            d = np.array([np.cos(np.radians(theta)), np.sin(np.radians(theta))])
            def fp_at(r: float, own: Footprint = own, base: np.ndarray = centre + offset,
                      d: np.ndarray = d) -> Footprint:
                return _shifted(own, base + r * d)
            r = _contact_distance(target, fp_at, target.radius() + own.radius() + 0.02, want)
            if r is None:
                continue
            fp = fp_at(r)
            if any(footprint_gap(fp, o) < 0.002 for o in others):
                continue
            xy = centre + r * d + offset
            placed.append((spec, (float(xy[0]), float(xy[1]), table_top_z + drop_m, *q), footprint_gap(target, fp)))
            others.append(fp)
            break
    return placed


def _shifted(fp: Footprint, xy: np.ndarray) -> Footprint:
    return Footprint(hulls=[h + xy for h in fp.hulls], top=fp.top)


def _contact_distance(target: Footprint, fp_at: Callable[[float], Footprint], r_far: float,
                      want: float) -> float | None:
    """The distance along the direction at which the neighbour's gap to the target is ``want``
    (coming in from ``r_far``), or None when it never comes that close.

    The gap changes by at most the distance moved, so a step as long as the gap's excess
    over ``want`` cannot jump over a part; closer in, the steps are ``STEP_M``."""
    r, g = r_far, footprint_gap(target, fp_at(r_far))
    if g < want:
        return None
    while r > 0:
        r_in = max(r - max(g - want, STEP_M), 0.0)
        g_in = footprint_gap(target, fp_at(r_in))
        if g_in < want:
            lo, hi = r_in, r  # gap(lo) < want <= gap(hi)
            for _ in range(24):
                mid = (lo + hi) / 2
                lo, hi = (lo, mid) if footprint_gap(target, fp_at(mid)) >= want else (mid, hi)
            return hi
        r, g = r_in, g_in
    return None
