"""Contacts between parts: which convex parts touch or overlap, and how long the contact is.

Two parts are in contact when their outlines are at most ``tol`` pixels apart. The
contact region is the intersection of both outlines grown by ``tol / 2``; its contact
length is the long side of that region's minimum rotated rectangle minus ``tol`` (the
growth adds ``tol / 2`` at each end), floored at 0. For parts sharing a boundary segment
this is the segment's length; for overlapping parts, the overlap's long extent; parts
touching at one point get 0. The two ends of that long side's centre line are returned
so the caller can measure the contact in 3D.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
from shapely.geometry import Polygon
from shapely.geometry.base import BaseGeometry


@dataclass(frozen=True)
class Contact:
    """One contact: its length in pixels and the two end points [u, v] of its long axis."""

    length_px: float
    ends: tuple[tuple[float, float], tuple[float, float]]


def _polygon(pts: Sequence[Sequence[float]]) -> Polygon:
    poly = Polygon(np.asarray(pts, dtype=np.float64).reshape(-1, 2))
    return poly if poly.is_valid else poly.buffer(0)


def long_axis(region: BaseGeometry) -> tuple[np.ndarray, np.ndarray, float]:
    """End points and length of the centre line of a region's minimum rotated rectangle.

    Degenerate regions (shapely returns a LineString or a Point for them) give their own
    segment, or a zero-length axis."""
    mrr = region.minimum_rotated_rectangle
    if mrr.geom_type != "Polygon":
        pts = np.asarray(mrr.coords, dtype=np.float64).reshape(-1, 2)
        if len(pts) == 0:
            return np.zeros(2), np.zeros(2), 0.0
        return pts[0], pts[-1], float(np.linalg.norm(pts[-1] - pts[0]))
    box = np.asarray(mrr.exterior.coords, dtype=np.float64)[:4]
    e1, e2 = box[1] - box[0], box[2] - box[1]
    l1, l2 = float(np.linalg.norm(e1)), float(np.linalg.norm(e2))
    if l1 >= l2:  # long side e1: its centre line runs between the mid-points of the short sides
        return (box[0] + box[3]) / 2.0, (box[1] + box[2]) / 2.0, l1
    return (box[0] + box[1]) / 2.0, (box[3] + box[2]) / 2.0, l2


def find_contact(a: Sequence[Sequence[float]], b: Sequence[Sequence[float]], tol: float) -> Contact | None:
    """The contact of outlines ``a`` and ``b`` ([[u, v], ...]), or None when farther than ``tol`` px."""
    pa, pb = _polygon(a), _polygon(b)
    if pa.is_empty or pb.is_empty or pa.distance(pb) > tol:
        return None
    half = max(tol, 1e-3) / 2.0
    region = pa.buffer(half).intersection(pb.buffer(half))
    if region.is_empty:
        return None
    p0, p1, long_side = long_axis(region)
    length = max(long_side - 2.0 * half, 0.0)
    mid, direction = (p0 + p1) / 2.0, (p1 - p0) / max(long_side, 1e-12)
    q0, q1 = mid - direction * length / 2.0, mid + direction * length / 2.0
    return Contact(length_px=length, ends=((float(q0[0]), float(q0[1])), (float(q1[0]), float(q1[1]))))
