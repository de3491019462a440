"""Object mask -> simplified polygon (outer contours plus the real holes)."""
from __future__ import annotations

import cv2
import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon

from ..errors import InputError


def mask_to_polygon(mask: np.ndarray, tolerance_px: float = 2.0, min_hole_fraction: float = 0.01,
                    min_blob_fraction: float = 0.01) -> MultiPolygon:
    """Trace the mask's contours and simplify them with ``cv2.approxPolyDP``.

    Holes are kept when their area is at least ``min_hole_fraction`` of the object's area
    (a mug's handle loop, scissors' finger loops); smaller ones are segmentation noise and
    are filled. Blobs below ``min_blob_fraction`` of the object's area are dropped.
    Coordinates are pixel positions (u, v) of the pixel centres. Returns a valid
    MultiPolygon (one member per kept blob), each oriented counter-clockwise in (u, v).
    """
    mask = np.asarray(mask, dtype=bool)
    total = float(mask.sum())
    if total == 0:
        raise InputError("the object mask is empty: nothing to decompose; check the segmenter's output")
    contours, hierarchy = cv2.findContours(mask.astype(np.uint8), cv2.RETR_CCOMP, cv2.CHAIN_APPROX_NONE)
    if hierarchy is None:
        raise InputError("the object mask has no contour to decompose")
    hierarchy = hierarchy[0]
    polys: list[Polygon] = []
    for i, contour in enumerate(contours):
        if hierarchy[i][3] != -1:  # a hole; handled with its parent
            continue
        shell = _ring(contour, tolerance_px)
        if shell is None:
            continue
        holes = []
        child = hierarchy[i][2]
        while child != -1:
            hole = _ring(contours[child], tolerance_px)
            if hole is not None and Polygon(hole).area >= min_hole_fraction * total:
                holes.append(hole)
            child = hierarchy[child][0]
        poly = shapely.make_valid(Polygon(shell, holes))
        for piece in polygons_of(poly):
            if piece.area >= min_blob_fraction * total:
                polys.append(shapely.geometry.polygon.orient(piece, 1.0))
    if not polys:
        raise InputError(f"the object mask ({int(total)} pixels) is too small or thin to outline "
                         f"as a polygon; check the segmenter's output")
    return MultiPolygon(polys)


def _ring(contour: np.ndarray, tolerance_px: float) -> np.ndarray | None:
    approx = cv2.approxPolyDP(contour, float(tolerance_px), True).reshape(-1, 2).astype(np.float64)
    if len(approx) < 3:
        return None
    ring = Polygon(approx)
    return approx if ring.area > 0 else None


def polygons_of(geom) -> list[Polygon]:
    """The non-empty polygon members of any shapely geometry (drops points and lines)."""
    if isinstance(geom, Polygon):
        return [geom] if not geom.is_empty else []
    if hasattr(geom, "geoms"):
        out: list[Polygon] = []
        for g in geom.geoms:
            out.extend(polygons_of(g))
        return out
    return []
