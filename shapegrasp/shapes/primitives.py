"""Fit one shape primitive (isosceles triangle, rectangle, circle, ellipse) to a convex part.

The decision, in this order (paper Sec. III-B.2):

1. **circle** when the shape factor ``area / area(minimum enclosing circle)`` is at least
   ``circle_threshold`` (0.9). Checked first: a near-circle simplifies to many points.
2. **triangle** when simplifying the convex outline with ``cv2.approxPolyDP`` at tolerance
   ``epsilon * sqrt(area)`` (epsilon relative to the part's size: the side of the square
   of equal area) leaves exactly three points. The apex is the vertex whose two sides are
   closest in length (first such vertex in outline order on a tie); both legs are set to
   their mean length along their own directions, which moves the base ends.
3. otherwise **rectangle** (``cv2.minAreaRect``) or **ellipse** (same centre, axes and angle
   as that rectangle): whichever has the higher IoU with the part polygon. The ellipse must
   beat the rectangle by more than ``ellipse_margin``; a tie goes to the rectangle.

Aspect ratio is long / short (side, axis, or triangle height vs base), always >= 1.
The angle is that of the long side / major axis (for a triangle the longer of its symmetry
axis and base), in degrees [0, 180) in image coordinates (u right, v down).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Sequence

import cv2
import numpy as np
from shapely.geometry import Polygon

ELLIPSE_SEGMENTS = 72


@dataclass
class FittedPrimitive:
    """The primitive chosen for one part, with the figures that decided it."""

    shape: str  # "triangle" | "rectangle" | "circle" | "ellipse"
    params: dict[str, Any]
    aspect_ratio: float
    angle_deg: float
    scores: dict[str, float] = field(default_factory=dict)


def image_angle(du: float, dv: float) -> float:
    """Direction angle of (du, dv) in image coordinates, degrees in [0, 180)."""
    a = math.degrees(math.atan2(dv, du)) % 180.0
    return 0.0 if a >= 180.0 or a < 0.0 else a


def convex_outline(polygon: Sequence[Sequence[float]]) -> np.ndarray:
    """The convex hull of a polygon's points, (K, 2) float64 counter-clockwise-in-image."""
    pts = np.asarray(polygon, dtype=np.float64).reshape(-1, 2)
    hull = cv2.convexHull(pts.astype(np.float32)).reshape(-1, 2)
    return hull.astype(np.float64)


def ellipse_outline(center: Sequence[float], axes: Sequence[float], angle_deg: float,
                    n: int = ELLIPSE_SEGMENTS) -> np.ndarray:
    """(n, 2) points on the ellipse with full axis lengths ``axes`` (major along angle_deg)."""
    t = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)
    a, b = axes[0] / 2.0, axes[1] / 2.0
    c, s = math.cos(math.radians(angle_deg)), math.sin(math.radians(angle_deg))
    x, y = a * np.cos(t), b * np.sin(t)
    return np.stack([center[0] + c * x - s * y, center[1] + s * x + c * y], axis=1)


def _iou(a: Polygon, b: Polygon) -> float:
    if not b.is_valid:
        b = b.buffer(0)
    inter = a.intersection(b).area
    union = a.union(b).area
    return float(inter / union) if union > 0 else 0.0


def _r(x: Any, nd: int = 2) -> Any:
    if isinstance(x, (list, tuple, np.ndarray)):
        return [_r(v, nd) for v in x]
    return round(float(x), nd)


def isosceles_from_three(pts: np.ndarray) -> tuple[np.ndarray, int]:
    """Three points -> (apex, base1, base2) of an isosceles triangle, and the apex index.

    The apex is the vertex whose adjacent sides differ least in length (relative); the two
    legs keep their directions from the apex and get the mean leg length.
    """
    best, apex_i = math.inf, 0
    for i in range(3):
        a, b, c = pts[i], pts[(i + 1) % 3], pts[(i + 2) % 3]
        l1, l2 = np.linalg.norm(b - a), np.linalg.norm(c - a)
        diff = abs(l1 - l2) / max(l1 + l2, 1e-12)
        if diff < best - 1e-9:
            best, apex_i = diff, i
    a, b, c = pts[apex_i], pts[(apex_i + 1) % 3], pts[(apex_i + 2) % 3]
    l1, l2 = np.linalg.norm(b - a), np.linalg.norm(c - a)
    leg = (l1 + l2) / 2.0
    b2 = a + (b - a) / max(l1, 1e-12) * leg
    c2 = a + (c - a) / max(l2, 1e-12) * leg
    return np.stack([a, b2, c2]), apex_i


def _triangle(tri: np.ndarray) -> FittedPrimitive:
    (apex, b1, b2), _ = isosceles_from_three(tri)
    mid = (b1 + b2) / 2.0
    base_vec, axis_vec = b2 - b1, mid - apex
    base, height = float(np.linalg.norm(base_vec)), float(np.linalg.norm(axis_vec))
    long_vec = axis_vec if height >= base else base_vec
    params = {"vertices": _r([apex, b1, b2]), "apex": _r(apex), "base_length": _r(base),
              "height": _r(height), "leg_length": _r(np.linalg.norm(b1 - apex))}
    return FittedPrimitive("triangle", params, max(base, height) / max(min(base, height), 1e-9),
                           image_angle(*long_vec))


def _rect_geometry(hull: np.ndarray) -> tuple[tuple[float, float], float, float, float, np.ndarray]:
    """minAreaRect -> (centre, long side, short side, angle of the long side, corners)."""
    rect = cv2.minAreaRect(hull.astype(np.float32))
    corners = cv2.boxPoints(rect).astype(np.float64)
    e1, e2 = corners[1] - corners[0], corners[2] - corners[1]
    l1, l2 = float(np.linalg.norm(e1)), float(np.linalg.norm(e2))
    long_vec = e1 if l1 >= l2 else e2
    center = (float(rect[0][0]), float(rect[0][1]))
    return center, max(l1, l2), min(l1, l2), image_angle(*long_vec), corners


def fit_primitive(polygon: Sequence[Sequence[float]], *, epsilon: float = 0.08,
                  circle_threshold: float = 0.9, ellipse_margin: float = 0.0) -> FittedPrimitive:
    """Choose and fit the primitive of one convex part (see the module docstring).

    Raises ValueError for a degenerate polygon (fewer than three distinct points or no area).
    """
    hull = convex_outline(polygon)
    if len(hull) < 3:
        raise ValueError("polygon has fewer than three distinct points")
    poly = Polygon(hull)
    area = float(poly.area)
    if not area > 1e-9:
        raise ValueError("polygon has no area")
    (ccx, ccy), radius = cv2.minEnclosingCircle(hull.astype(np.float32))
    circularity = area / (math.pi * max(float(radius), 1e-12) ** 2)
    scores: dict[str, float] = {"circularity": round(circularity, 4)}
    if circularity >= circle_threshold:
        return FittedPrimitive("circle", {"center": _r((ccx, ccy)), "radius": _r(radius)},
                               1.0, 0.0, scores)

    eps_px = epsilon * math.sqrt(area)
    simplified = cv2.approxPolyDP(hull.astype(np.float32).reshape(-1, 1, 2), eps_px, True).reshape(-1, 2)
    scores["n_simplified"] = float(len(simplified))
    if len(simplified) == 3:
        fit = _triangle(simplified.astype(np.float64))
        fit.scores = scores
        return fit

    center, long_side, short_side, angle, corners = _rect_geometry(hull)
    short_side = max(short_side, 1e-9)
    iou_rect = _iou(poly, Polygon(corners))
    iou_ell = _iou(poly, Polygon(ellipse_outline(center, (long_side, short_side), angle)))
    scores.update(iou_rectangle=round(iou_rect, 4), iou_ellipse=round(iou_ell, 4))
    aspect = long_side / short_side
    if iou_ell > iou_rect + ellipse_margin:
        return FittedPrimitive("ellipse", {"center": _r(center), "axes": _r((long_side, short_side)),
                                           "angle_deg": _r(angle)}, aspect, angle, scores)
    return FittedPrimitive("rectangle", {"center": _r(center), "size": _r((long_side, short_side)),
                                         "angle_deg": _r(angle), "corners": _r(corners)},
                           aspect, angle, scores)
