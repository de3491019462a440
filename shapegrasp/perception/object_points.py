"""Masked depth -> the object's point cloud, its depth confidence and the support plane."""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from ..artifacts import CameraIntrinsics, ObjectPoints
from .plane import fit_support_plane


@dataclass
class PointCloudSettings:
    """Knobs of :func:`object_points` (the ``masked_depth`` plugin's parameters)."""

    confidence_threshold: float = 0.5
    outlier_mad_k: float = 4.0
    outlier_percentile: float = 2.0
    outlier_min_margin_m: float = 0.02
    below_plane_tol_m: float = 0.01
    flying_step_m: float = 0.01
    plane_threshold_m: float = 0.008
    plane_exclude_px: int = 5
    min_plane_points: int = 200
    min_plane_fraction: float = 0.3
    seed: int = 0


def depth_outliers(z: np.ndarray, s: PointCloudSettings) -> np.ndarray:
    """Depths far from the object's robust depth range: beyond the [p, 100-p] percentile
    range by more than max(k * 1.4826 * MAD, min_margin)."""
    if len(z) == 0:
        return np.zeros(0, bool)
    med = np.median(z)
    mad = 1.4826 * np.median(np.abs(z - med))
    lo, hi = np.percentile(z, [s.outlier_percentile, 100 - s.outlier_percentile])
    margin = max(s.outlier_mad_k * mad, s.outlier_min_margin_m)
    return (z < lo - margin) | (z > hi + margin)


def flying_pixels(mask_depth: np.ndarray, step: float, min_support: int = 2) -> np.ndarray:
    """(H, W) bool: pixels (with at least two valid 8-neighbours in the mask) that fewer than
    ``min_support`` neighbours lie within ``step`` of in depth: readings that belong to no
    surface, like the mixed foreground/background values at depth edges."""
    h, w = mask_depth.shape
    pad = np.pad(mask_depth, 1, constant_values=np.nan)
    finite = np.isfinite(mask_depth)
    support = np.zeros((h, w), np.int32)
    neighbours = np.zeros((h, w), np.int32)
    with np.errstate(invalid="ignore"):
        for dy in range(3):
            for dx in range(3):
                if dy == 1 and dx == 1:
                    continue
                nb = pad[dy:dy + h, dx:dx + w]
                ok = np.isfinite(nb)
                neighbours += ok
                support += ok & (np.abs(nb - mask_depth) <= step)
    return finite & (neighbours >= 2) & (support < min_support)


def object_points(mask: np.ndarray, depth: np.ndarray, intrinsics: CameraIntrinsics, *,
                  confidence: np.ndarray | None = None, confidence_threshold: float | None = None,
                  settings: PointCloudSettings | None = None) -> ObjectPoints:
    """Deproject the mask's trustworthy depth pixels.

    Invalid: no depth (NaN) or, with a confidence map, confidence below the threshold.
    Outliers: valid depth far from the object's depth range (:func:`depth_outliers`),
    flying pixels (:func:`flying_pixels`) or points below the support plane. ``depth_confidence`` is the share of mask pixels with
    trustworthy depth: above the confidence threshold when a map is given (outliers are
    still dropped from the points), otherwise valid and not an outlier.
    """
    s = settings or PointCloudSettings()
    notes: list[str] = []
    mask = mask.astype(bool)
    n_mask = int(mask.sum())
    vs, us = np.nonzero(mask)
    z = depth[vs, us].astype(np.float64)
    valid = np.isfinite(z) & (z > 0)
    if confidence is not None:
        thr = s.confidence_threshold if confidence_threshold is None else float(confidence_threshold)
        conf_ok = confidence[vs, us] >= thr
        n_low = int((valid & ~conf_ok).sum())
        valid &= conf_ok
        notes.append(f"confidence map: {n_low} mask px with depth below the threshold {thr:g}")
    n_invalid = int(n_mask - valid.sum())

    plane = None
    outside = ~(cv2.dilate(mask.astype(np.uint8), np.ones((2 * s.plane_exclude_px + 1,) * 2, np.uint8)) > 0)
    plane_fit = fit_support_plane(depth, intrinsics, region=outside, threshold=s.plane_threshold_m,
                                  min_inlier_fraction=s.min_plane_fraction, min_points=s.min_plane_points,
                                  seed=s.seed)
    if plane_fit is not None:
        plane = plane_fit.as_list()
    else:
        notes.append("no support plane could be fit to the depth outside the mask")

    out = np.zeros(len(z), bool)
    out[valid] = depth_outliers(z[valid], s)
    if s.flying_step_m > 0:
        md = np.full(depth.shape, np.nan, np.float64)
        md[vs[valid], us[valid]] = z[valid]
        out |= flying_pixels(md, s.flying_step_m)[vs, us]
    pts_all = intrinsics.deproject(us, vs, np.where(valid, z, 0.0))
    if plane_fit is not None:
        below = valid & (plane_fit.height(pts_all) < -s.below_plane_tol_m)
        out |= below
    n_out = int(out.sum())
    keep = valid & ~out
    trusted = int(valid.sum()) if confidence is not None else int(keep.sum())
    conf = trusted / n_mask if n_mask else 0.0
    if keep.sum() == 0:
        notes.append("no valid depth on the object: the 3D branch cannot run")
    return ObjectPoints(points=pts_all[keep].astype(np.float64), pixels=np.stack([us, vs], 1)[keep].astype(np.int32),
                        depth_confidence=float(conf), n_mask_pixels=n_mask, n_invalid=n_invalid,
                        n_outliers=n_out, support_plane=plane, notes=notes)
