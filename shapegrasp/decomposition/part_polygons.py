"""Convex hulls -> image polygons clipped to the object, and folding in too-small parts."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from scipy.spatial import ConvexHull, QhullError
from shapely.geometry import MultiPoint, Polygon

from ..artifacts import ConvexPart
from .mask_polygon import polygons_of


@dataclass
class Candidate:
    """One part before it becomes a ConvexPart: its clipped image polygon and 3D hull."""

    polygon: Polygon
    vertices_m: np.ndarray | None = None


def image_polygon(uv: np.ndarray, shape) -> Polygon | None:
    """Convex hull of pixel points, clipped to ``shape``; the largest piece, or None."""
    uv = np.asarray(uv, dtype=np.float64)
    uv = uv[np.isfinite(uv).all(axis=1)]
    if len(uv) < 3:
        return None
    hull = MultiPoint([tuple(p) for p in uv]).convex_hull
    if not isinstance(hull, Polygon) or hull.area <= 0:
        return None
    return largest_piece(hull.intersection(shape))


def largest_piece(geom) -> Polygon | None:
    pieces = [p for p in polygons_of(geom) if p.area > 0]
    return max(pieces, key=lambda p: p.area) if pieces else None


def fold_small_parts(cands: list[Candidate], object_area: float, min_fraction: float,
                     shape) -> tuple[list[Candidate], int, int]:
    """Merge parts below ``min_fraction`` of the object's area into a neighbour.

    Each small part (largest first) goes into the meaningful part it shares the most
    boundary with (measured as the overlap of a 1.5 px band); the merged part is the
    convex hull of both, clipped to the object again. A small part that touches no
    meaningful part (an isolated fragment) is dropped. If no part is meaningful, the
    largest one is kept as the anchor. Returns (parts, n_merged, n_dropped).
    """
    limit = min_fraction * object_area
    big = [c for c in cands if c.polygon.area >= limit]
    small = sorted((c for c in cands if c.polygon.area < limit), key=lambda c: -c.polygon.area)
    if not big and small:
        big, small = [small[0]], small[1:]
    merged = dropped = 0
    for s in small:
        band = s.polygon.buffer(1.5)
        touch = [band.intersection(b.polygon).area for b in big]
        k = int(np.argmax(touch)) if touch else -1
        if k < 0 or touch[k] <= 0:
            dropped += 1
            continue
        target = big[k]
        union_hull = shapely.union(target.polygon, s.polygon).convex_hull
        poly = largest_piece(union_hull.intersection(shape)) or target.polygon
        verts = None
        if target.vertices_m is not None and s.vertices_m is not None:
            verts = hull_vertices(np.concatenate([target.vertices_m, s.vertices_m]))
        big[k] = Candidate(poly, verts)
        merged += 1
    return big, merged, dropped


def hull_vertices(points: np.ndarray) -> np.ndarray:
    """The vertices of the 3D convex hull of ``points`` (all points if qhull cannot)."""
    try:
        return points[ConvexHull(points).vertices]
    except (QhullError, ValueError):
        return points


def to_convex_parts(cands: list[Candidate]) -> list[ConvexPart]:
    """Candidates -> ConvexParts, largest first, rings counter-clockwise in (u, v)."""
    out = []
    for c in sorted(cands, key=lambda c: -c.polygon.area):
        poly = shapely.geometry.polygon.orient(c.polygon, 1.0)
        ring: list[tuple[float, float]] = []
        for x, y in np.asarray(poly.exterior.coords)[:-1]:
            pt = (round(float(x), 2), round(float(y), 2))
            if not ring or pt != ring[-1]:
                ring.append(pt)
        if len(ring) > 1 and ring[0] == ring[-1]:
            ring.pop()
        verts = None if c.vertices_m is None else [tuple(float(x) for x in v) for v in c.vertices_m]
        out.append(ConvexPart(polygon_px=ring, area_px=round(float(poly.area), 2), vertices_m=verts))
    return out
