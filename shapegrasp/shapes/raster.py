"""Polygons to pixels: rasterise a part outline and pick the object points inside it."""
from __future__ import annotations

from typing import Sequence

import cv2
import numpy as np

_SHIFT = 4  # sub-pixel bits for cv2.fillPoly


def polygon_mask(polygon: Sequence[Sequence[float]], height: int, width: int) -> np.ndarray:
    """(H, W) bool: the pixels whose centres lie inside ``polygon`` ([[u, v], ...]).

    Sub-pixel vertex positions are kept (fillPoly with 4 fractional bits); a polygon too
    small to cover any pixel centre still marks the pixels along its outline.
    """
    out = np.zeros((height, width), np.uint8)
    pts = np.asarray(polygon, dtype=np.float64).reshape(-1, 2)
    if len(pts) == 0 or not np.all(np.isfinite(pts)):
        return out.astype(bool)
    fixed = np.round(pts * (1 << _SHIFT)).astype(np.int32).reshape(-1, 1, 2)
    cv2.fillPoly(out, [fixed], 1, lineType=cv2.LINE_8, shift=_SHIFT)
    return out.astype(bool)


def pixels_inside(pixels: np.ndarray, region: np.ndarray) -> np.ndarray:
    """Boolean selector over ``pixels`` ((N, 2) int u, v): which fall inside ``region`` (H, W)."""
    px = np.asarray(pixels).reshape(-1, 2)
    if px.size == 0:
        return np.zeros(0, bool)
    h, w = region.shape
    u, v = px[:, 0].astype(np.int64), px[:, 1].astype(np.int64)
    ok = (u >= 0) & (u < w) & (v >= 0) & (v < h)
    sel = np.zeros(len(px), bool)
    sel[ok] = region[v[ok], u[ok]]
    return sel
