"""Depth completion inside the object mask for the 3D decomposer: every mask pixel gets a depth.

Stereo and structured-light sensors lose depth in blobs on glossy and metal surfaces, in
the occlusion band beside a depth edge, and where a confidence map distrusts it; the point
cloud stage also removes flying pixels and outliers. Left as holes, those pixels become
pits and notches in the column solid, which CoACD cuts around, and pixels no part covers.

Each missing mask pixel takes the **farthest** valid depth around it (repeated 5x5 grey
dilation of the valid depths, on the mask's bounding box only): an occlusion band belongs
to the farther surface, and a local mean would put points in mid-air between a handle and
the body behind it, or above a cup's inside. This is a modelling choice of the 3D branch
only; the point cloud the planner uses keeps the measured points.
"""
from __future__ import annotations

import cv2
import numpy as np


def complete_depth(points: np.ndarray, pixels: np.ndarray, mask: np.ndarray,
                   max_rounds: int = 200) -> tuple[np.ndarray, np.ndarray, tuple[int, int]]:
    """(depth crop (h, w) float32, NaN off the mask; measured crop (h, w) bool; (v0, u0) offset
    of the crop in the image). Pixels out of reach after ``max_rounds`` dilations stay NaN."""
    vs, us = np.nonzero(mask)
    v0, v1, u0, u1 = int(vs.min()), int(vs.max()) + 1, int(us.min()), int(us.max()) + 1
    m = np.asarray(mask[v0:v1, u0:u1], bool)
    pv, pu = pixels[:, 1] - v0, pixels[:, 0] - u0
    idx = np.nonzero((pv >= 0) & (pv < m.shape[0]) & (pu >= 0) & (pu < m.shape[1]))[0]
    idx = idx[m[pv[idx], pu[idx]]]  # only the mask's own points complete the mask
    cur = np.full(m.shape, -np.inf, np.float32)
    cur[pv[idx], pu[idx]] = points[idx, 2]
    measured = np.isfinite(cur)
    todo = m & ~measured
    kernel = np.ones((5, 5), np.uint8)
    for _ in range(max_rounds):
        if not todo.any():
            break
        grown = cv2.dilate(cur, kernel, borderType=cv2.BORDER_CONSTANT, borderValue=-np.inf)
        ok = todo & np.isfinite(grown)
        if not ok.any():
            break
        cur[ok] = grown[ok]
        todo &= ~ok
    out = np.where(m & np.isfinite(cur), cur, np.nan).astype(np.float32)
    return out, measured & m, (v0, u0)


def completed_points(points: np.ndarray, pixels: np.ndarray, mask: np.ndarray, fx: float, fy: float,
                     cx: float, cy: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every mask pixel with a depth, measured or completed: (points (M, 3) camera frame,
    pixels (M, 2) int64 (u, v), measured (M,) bool)."""
    depth, measured, (v0, u0) = complete_depth(points, pixels, mask)
    vv, uu = np.nonzero(np.isfinite(depth))
    z = depth[vv, uu].astype(np.float64)
    u, v = uu + u0, vv + v0
    pts = np.stack([(u - cx) * z / fx, (v - cy) * z / fy, z], axis=1)
    return pts, np.stack([u, v], 1).astype(np.int64), measured[vv, uu]
