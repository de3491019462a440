"""Plain words for a click that is not on an object: an in-point on a plane other than the
support plane (the floor, a carpet, another table), and a mask far smaller than any object
that can be grasped at its depth (a speck, an edge, a thin rim), instead of a silent tiny mask."""
from __future__ import annotations

import numpy as np

from ..artifacts import CameraIntrinsics
from .plane import PlaneFit


def plane_under_click(planes: list[PlaneFit], support: PlaneFit | None, depth: np.ndarray,
                      intrinsics: CameraIntrinsics, u: int, v: int, threshold: float) -> int | None:
    """The 1-based index of a fitted plane (not the support plane) the pixel (u, v) lies on, or None."""
    z = depth[v, u]
    if not np.isfinite(z):
        return None
    p = intrinsics.deproject(np.array([u]), np.array([v]), np.array([z]))
    for i, plane in enumerate(planes):
        if plane is not support and abs(float(plane.height(p)[0])) < threshold:
            return i + 1
    return None


def small_mask_warning(mask: np.ndarray, depth: np.ndarray, intrinsics: CameraIntrinsics,
                       min_area_cm2: float) -> str | None:
    """A warning when the mask's area on the object's surface, seen at its median depth, is
    under ``min_area_cm2``; None otherwise (or without depth on the mask)."""
    z = depth[mask]
    z = z[np.isfinite(z)]
    if len(z) == 0:
        return None
    zm = float(np.median(z))
    area_cm2 = float(mask.sum()) * (zm / intrinsics.fx) * (zm / intrinsics.fy) * 1e4
    if area_cm2 >= min_area_cm2:
        return None
    return (f"warning: the mask is only {int(mask.sum())} px, about {area_cm2:.1f} cm^2 at {zm:.2f} m "
            f"(< min_object_area_cm2={min_area_cm2:g}): smaller than an object a gripper could take; "
            f"the in-points may be on a speck, an edge or a thin part of something else: check the mask "
            f"or move/add in-points")
