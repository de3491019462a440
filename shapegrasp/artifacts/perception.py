"""Object mask and object point cloud (SPEC steps 2 and 3)."""
from __future__ import annotations

from typing import Any

import numpy as np
from pydantic import field_validator

from .base import Artifact, check_array


class ObjectMask(Artifact):
    """Binary mask of the target object, (H, W) bool."""

    mask: Any
    method: str
    notes: list[str] = []  # e.g. "kept the blob holding the in-points; dropped 2 others"

    @field_validator("mask")
    @classmethod
    def _mask(cls, v: Any) -> np.ndarray:
        check_array(v, "mask", ndim=2)
        return v.astype(bool, copy=False)

    @property
    def area_px(self) -> int:
        return int(self.mask.sum())

    def result_fields(self) -> dict[str, Any]:
        return {"mask": {"method": self.method, "area_px": self.area_px, "notes": list(self.notes)}}


class ObjectPoints(Artifact):
    """The object's 3D points in the camera frame and how trustworthy its depth is.

    ``pixels[i]`` is the (u, v) pixel that ``points[i]`` was deprojected from.
    ``depth_confidence`` is the fraction of mask pixels with trustworthy depth (0..1).
    """

    points: Any  # (N, 3) float64 metres, camera frame
    pixels: Any  # (N, 2) int32 (u, v)
    depth_confidence: float
    n_mask_pixels: int
    n_invalid: int  # mask pixels with no depth (0, NaN) or below the confidence threshold
    n_outliers: int  # mask pixels whose depth is valid but far from the object's depth
    support_plane: list[float] | None = None  # [a, b, c, d], a x + b y + c z + d = 0, camera frame
    notes: list[str] = []

    @field_validator("points")
    @classmethod
    def _points(cls, v: Any) -> np.ndarray:
        check_array(v, "points", ndim=2, last_dim=3, dtype_kind="f")
        return v

    @field_validator("pixels")
    @classmethod
    def _pixels(cls, v: Any) -> np.ndarray:
        check_array(v, "pixels", ndim=2, last_dim=2, dtype_kind="iu")
        return v

    @property
    def n_points(self) -> int:
        return int(self.points.shape[0])

    def result_fields(self) -> dict[str, Any]:
        return {"point_cloud": {
            "n_points": self.n_points, "n_mask_pixels": self.n_mask_pixels,
            "n_invalid": self.n_invalid, "n_outliers": self.n_outliers,
            "depth_confidence": round(float(self.depth_confidence), 4),
            "support_plane": self.support_plane, "notes": list(self.notes)}}
