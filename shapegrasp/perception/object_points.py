"""Masked depth -> the object's point cloud and its depth confidence.

Which depths are trusted, each setting with its default, is :class:`ObjectPointsSettings`
(the base of the ``masked_depth`` point cloud plugin's ``Params``, which adds the support
plane fit's settings).
"""
from __future__ import annotations

import cv2
import numpy as np
from pydantic import ConfigDict, Field

from ..artifacts import CameraIntrinsics, ObjectPoints
from ..plugin import Params
from .plane import PlaneFit, fit_support_plane


class ObjectPointsSettings(Params):
    """Which of the mask's depth pixels become object points: the confidence threshold and the
    outlier tests (depth range, support plane, flying pixels)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    confidence_threshold: float = Field(0.5, description="with a confidence map and no threshold from the "
                                        "scene, depth below this is untrusted")
    outlier_mad_k: float = Field(4.0, gt=0, description="outlier margin in robust sigmas (1.4826 x MAD) "
                                 "beyond the object's depth range")
    outlier_percentile: float = Field(2.0, ge=0, lt=50, description="the depth range is the [p, 100-p] "
                                      "percentile range of the mask's depths")
    outlier_min_margin_m: float = Field(0.02, ge=0, description="least outlier margin beyond that range, m")
    below_plane_tol_m: float = Field(0.01, ge=0, description="points this far below the support plane are outliers")
    flying_step_m: float = Field(0.01, ge=0, description="a pixel this far (m) from the median depth of its "
                                 "mask neighbours is a flying pixel (outlier); 0 = off")


def depth_outliers(z: np.ndarray, *, percentile: float, mad_k: float, min_margin_m: float) -> np.ndarray:
    """Depths far from the object's robust depth range: beyond the [p, 100-p] percentile
    range by more than max(k * 1.4826 * MAD, min_margin)."""
    if len(z) == 0:
        return np.zeros(0, bool)
    med = np.median(z)
    mad = 1.4826 * np.median(np.abs(z - med))
    lo, hi = np.percentile(z, [percentile, 100 - percentile])
    margin = max(mad_k * mad, min_margin_m)
    return (z < lo - margin) | (z > hi + margin)


def fit_plane_outside_mask(mask: np.ndarray, depth: np.ndarray, intrinsics: CameraIntrinsics, *,
                           exclude_px: int, threshold_m: float, min_fraction: float, min_points: int,
                           seed: int) -> PlaneFit | None:
    """The support plane fitted to the valid depth outside the mask grown by ``exclude_px``."""
    grown = cv2.dilate(mask.astype(np.uint8), np.ones((2 * exclude_px + 1,) * 2, np.uint8)) > 0
    return fit_support_plane(depth, intrinsics, region=~grown, threshold=threshold_m,
                             min_inlier_fraction=min_fraction, min_points=min_points, seed=seed)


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


def object_points(mask: np.ndarray, depth: np.ndarray, intrinsics: CameraIntrinsics, plane: PlaneFit | None,
                  p: ObjectPointsSettings, *, confidence: np.ndarray | None = None,
                  confidence_threshold: float | None = None) -> ObjectPoints:
    """Deproject the mask's trustworthy depth pixels (``plane``: the support plane, or None).

    Invalid: no depth (NaN) or, with a confidence map, confidence below the threshold.
    Outliers: valid depth far from the object's depth range (:func:`depth_outliers`),
    flying pixels (:func:`flying_pixels`) or points below the support plane. ``depth_confidence`` is the share of mask pixels with
    trustworthy depth: above the confidence threshold when a map is given (outliers are
    still dropped from the points), otherwise valid and not an outlier.
    """
    notes: list[str] = []
    mask = mask.astype(bool)
    n_mask = int(mask.sum())
    vs, us = np.nonzero(mask)
    z = depth[vs, us].astype(np.float64)
    valid = np.isfinite(z) & (z > 0)
    if confidence is not None:
        thr = p.confidence_threshold if confidence_threshold is None else float(confidence_threshold)
        conf_ok = confidence[vs, us] >= thr
        n_low = int((valid & ~conf_ok).sum())
        valid &= conf_ok
        notes.append(f"confidence map: {n_low} mask px with depth below the threshold {thr:g}")
    n_invalid = int(n_mask - valid.sum())

    out = np.zeros(len(z), bool)
    out[valid] = depth_outliers(z[valid], percentile=p.outlier_percentile, mad_k=p.outlier_mad_k,
                                min_margin_m=p.outlier_min_margin_m)
    if p.flying_step_m > 0:
        md = np.full(depth.shape, np.nan, np.float64)
        md[vs[valid], us[valid]] = z[valid]
        out |= flying_pixels(md, p.flying_step_m)[vs, us]
    pts_all = intrinsics.deproject(us, vs, np.where(valid, z, 0.0))
    if plane is not None:
        below = valid & (plane.height(pts_all) < -p.below_plane_tol_m)
        out |= below
    n_out = int(out.sum())
    keep = valid & ~out
    trusted = int(valid.sum()) if confidence is not None else int(keep.sum())
    conf = trusted / n_mask if n_mask else 0.0
    if keep.sum() == 0:
        notes.append("no valid depth on the object: the 3D branch cannot run")
    return ObjectPoints(points=pts_all[keep].astype(np.float64), pixels=np.stack([us, vs], 1)[keep].astype(np.int32),
                        depth_confidence=float(conf), n_mask_pixels=n_mask, n_invalid=n_invalid,
                        n_outliers=n_out, support_plane=plane.as_list() if plane is not None else None,
                        notes=notes)
