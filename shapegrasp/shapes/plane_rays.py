"""Pixels without depth placed in 3D: camera rays cut by the support plane shifted to a height.

A part's outline is known for every pixel (the mask), its depth only where the sensor
matched (glossy, metal and glass surfaces lose depth in blobs). These helpers give each
pixel a height above the support plane (its own where measured, else the nearest measured
pixel's) and the 3D point where its viewing ray meets the plane lifted to that height.
"""
from __future__ import annotations

import numpy as np

from shapegrasp.artifacts.observation import CameraIntrinsics
from shapegrasp.shapes.metric import SupportFrame


def ray_plane_points(pixels: np.ndarray, intrinsics: CameraIntrinsics, frame: SupportFrame,
                     heights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(N, 2) pixels (u, v) -> (N, 3) camera-frame points at ``heights`` above the plane, and an
    (N,) bool of which rays meet that plane in front of the camera (the others are NaN)."""
    px = np.asarray(pixels, dtype=np.float64).reshape(-1, 2)
    h = np.broadcast_to(np.asarray(heights, dtype=np.float64), (len(px),))
    rays = np.stack([(px[:, 0] - intrinsics.cx) / intrinsics.fx,
                     (px[:, 1] - intrinsics.cy) / intrinsics.fy, np.ones(len(px))], axis=1)
    denom = rays @ frame.n
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (h - frame.d) / denom  # n.(t r) + d = h
    ok = np.isfinite(t) & (t > 0) & (np.abs(denom) > 1e-9)
    out = np.full((len(px), 3), np.nan)
    out[ok] = rays[ok] * t[ok, None]
    return out, ok


def nearest_measured(pixels: np.ndarray, measured: np.ndarray, values: np.ndarray) -> np.ndarray:
    """For each of (N, 2) ``pixels`` (u, v), the value of the nearest ``measured`` pixel
    ((M, 2) u, v, M >= 1, with (M,) ``values``), nearest in the image (Euclidean)."""
    from scipy.ndimage import distance_transform_edt

    px = np.asarray(pixels, dtype=np.int64).reshape(-1, 2)
    ms = np.asarray(measured, dtype=np.int64).reshape(-1, 2)
    if len(px) == 0:
        return np.zeros(0)
    lo = np.minimum(px.min(axis=0), ms.min(axis=0))
    hi = np.maximum(px.max(axis=0), ms.max(axis=0))
    shape = (int(hi[1] - lo[1]) + 1, int(hi[0] - lo[0]) + 1)  # (rows = v, cols = u)
    img = np.full(shape, np.nan)
    img[ms[:, 1] - lo[1], ms[:, 0] - lo[0]] = values
    missing = ~np.isfinite(img)
    _, (iv, iu) = distance_transform_edt(missing, return_indices=True)
    r, c = px[:, 1] - lo[1], px[:, 0] - lo[0]
    return img[iv[r, c], iu[r, c]]
