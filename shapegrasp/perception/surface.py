"""Where one surface ends on a real depth camera: depth steps that survive the sensor's noise,
concave creases (where two convex surfaces meet: objects touching, an object on another), and
readings seen at a grazing angle (flying pixels between a foreground edge and what is behind).

Normals: tangents of the box-smoothed organized point cloud (integral-image normals).
"""
from __future__ import annotations

import numpy as np

from ..artifacts import CameraIntrinsics


def point_map(depth: np.ndarray, intrinsics: CameraIntrinsics) -> np.ndarray:
    """(H, W, 3) camera-frame points, NaN where the depth is invalid."""
    h, w = depth.shape
    vv, uu = np.mgrid[0:h, 0:w]
    return intrinsics.deproject(uu, vv, depth).astype(np.float32)


def surface_normals(depth: np.ndarray, intrinsics: CameraIntrinsics, *, span_px: int = 4,
                    where: np.ndarray | None = None) -> np.ndarray:
    """(H, W, 3) unit normals facing the camera, NaN where unknown: the cross product of the
    organized point cloud's tangents along rows and columns, each the difference of the
    points ``span_px`` either side after box-smoothing over ``span_px`` (PCL's integral-image
    normal estimation, AVERAGE_3D_GRADIENT), so a depth camera's per-pixel noise and mm
    quantisation average out; a few OpenCV box filters, no per-pixel eigen-solve. Only at
    ``where`` (and the pixels ``2 span_px`` around it) when given."""
    import cv2

    valid = np.isfinite(depth)
    pts = np.where(valid[..., None], point_map(depth, intrinsics), 0.0).astype(np.float32)
    size = (2 * span_px + 1,) * 2
    count = cv2.boxFilter(valid.astype(np.float32), -1, size, normalize=False, borderType=cv2.BORDER_CONSTANT)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = cv2.boxFilter(pts, -1, size, normalize=False, borderType=cv2.BORDER_CONSTANT) / count[..., None]
    mean[count < 0.5 * size[0] * size[1]] = np.nan
    k = span_px
    du = np.full_like(mean, np.nan)
    dv = np.full_like(mean, np.nan)
    du[:, k:-k] = mean[:, 2 * k:] - mean[:, :-2 * k]
    dv[k:-k] = mean[2 * k:] - mean[:-2 * k]
    n = np.cross(du, dv)
    with np.errstate(invalid="ignore", divide="ignore"):
        n /= np.linalg.norm(n, axis=2, keepdims=True)
    ok = valid & np.isfinite(n).all(axis=2)
    if where is not None:
        ok &= cv2.dilate(where.astype(np.uint8), np.ones((4 * span_px + 1,) * 2, np.uint8)) > 0
    n[~ok] = np.nan
    flip = np.einsum("ijk,ijk->ij", np.nan_to_num(n), pts) > 0  # face the camera (at the origin)
    n[flip] *= -1
    return n


def _pairs(shape: tuple[int, int], span: int):
    """Slices (a, b, centre) for pixel pairs ``2 * span`` apart along rows and columns."""
    s2 = 2 * span
    yield (slice(None), slice(0, -s2)), (slice(None), slice(s2, None)), (slice(None), slice(span, -span))
    yield (slice(0, -s2), slice(None)), (slice(s2, None), slice(None)), (slice(span, -span), slice(None))


def convexity(points: np.ndarray, normals: np.ndarray, *, span: int = 4) -> np.ndarray:
    """(H, W) local convexity at each pixel: the smaller, over its row and its column, of
    (n_a - n_b) . (p_a - p_b) / |p_a - p_b| for the points ``span`` px either side (LCCP's
    criterion, Stein et al. 2014): < 0 where two surfaces meet concavely (objects touching,
    one standing on another; about -1 for a right angle), ~0 on flat, > 0 on convex
    surfaces. NaN where unknown."""
    out = np.full(points.shape[:2], np.inf, np.float32)
    with np.errstate(invalid="ignore", divide="ignore"):
        for a, b, c in _pairs(points.shape[:2], span):
            d = points[a] - points[b]
            sc = np.einsum("ijk,ijk->ij", normals[a] - normals[b], d) / np.linalg.norm(d, axis=2)
            out[c] = np.fmin(out[c], sc)
    out[~np.isfinite(out)] = np.nan
    return out


def concave_crease_lines(conv: np.ndarray, tol: float, *, width_px: int = 3) -> np.ndarray:
    """(H, W) bool: the crease lines of a convexity map, ``width_px`` wide: pixels below
    ``-tol`` that are the lowest within 5x5 (a crease reads as a band as wide as the normals'
    window; its lowest line is where the surfaces meet), grown to ``width_px``."""
    import cv2

    c = np.nan_to_num(conv, nan=0.0).astype(np.float32)
    line = (c < -tol) & (c <= cv2.erode(c, np.ones((5, 5), np.uint8)) + 1e-6)
    if width_px > 1:
        line = cv2.dilate(line.astype(np.uint8), np.ones((width_px, width_px), np.uint8)) > 0
    return line


def grazing(points: np.ndarray, normals: np.ndarray, *, min_cos: float = 0.15) -> np.ndarray:
    """(H, W) bool: surfaces seen almost edge-on (|cos| between normal and line of sight <
    ``min_cos``): on a depth camera these are mostly flying pixels across a depth edge."""
    with np.errstate(invalid="ignore", divide="ignore"):
        ray = points / np.linalg.norm(points, axis=2, keepdims=True)
        c = np.abs(np.einsum("ijk,ijk->ij", normals, ray))
    return c < min_cos


def depth_steps(depth: np.ndarray, step_m: float, noise_per_m2: float) -> np.ndarray:
    """(H, W) bool: pixels whose two row or column neighbours differ in depth by more than
    ``step_m + noise_per_m2 * z**2`` (a stereo camera's depth noise grows with the square of the
    distance; quantisation at 1 m is a few mm)."""
    edge = np.zeros(depth.shape, bool)
    tol = step_m + noise_per_m2 * np.square(depth)
    with np.errstate(invalid="ignore"):
        edge[:, 1:-1] |= np.abs(depth[:, 2:] - depth[:, :-2]) > tol[:, 1:-1]
        edge[1:-1, :] |= np.abs(depth[2:, :] - depth[:-2, :]) > tol[1:-1, :]
    return edge
