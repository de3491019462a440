"""The RGB-D observation and camera model (SPEC step 1)."""
from __future__ import annotations

from typing import Any

import numpy as np
from pydantic import BaseModel, Field, field_validator, model_validator

from .base import Artifact, check_array


class CameraIntrinsics(BaseModel):
    """Pinhole intrinsics in pixels (image u to the right, v down; camera x right, y down, z forward)."""

    fx: float = Field(gt=0)
    fy: float = Field(gt=0)
    cx: float
    cy: float

    def deproject(self, u: np.ndarray, v: np.ndarray, z: np.ndarray) -> np.ndarray:
        """Pixels (u, v) at depth z (metres) -> (N, 3) points in the camera frame."""
        u = np.asarray(u, dtype=np.float64)
        v = np.asarray(v, dtype=np.float64)
        z = np.asarray(z, dtype=np.float64)
        return np.stack([(u - self.cx) * z / self.fx, (v - self.cy) * z / self.fy, z], axis=-1)

    def project(self, points: np.ndarray) -> np.ndarray:
        """(N, 3) camera-frame points -> (N, 2) pixel coordinates (u, v)."""
        p = np.asarray(points, dtype=np.float64)
        z = p[..., 2]
        return np.stack([p[..., 0] * self.fx / z + self.cx, p[..., 1] * self.fy / z + self.cy], axis=-1)


class GroundTruthParts(BaseModel):
    """Per-pixel part labels a simulator knows (used by metrics and the `sim_mask` segmenter)."""

    model_config = {"arbitrary_types_allowed": True}

    part_ids: Any  # (H, W) int32; 0 = not the object, k > 0 = part k
    part_names: dict[int, str]
    object_id: str = ""


class Observation(Artifact):
    """One RGB-D frame plus the user's request.

    ``depth`` is float32 metres with NaN wherever the sensor gave no valid value (loaders
    convert 0 and non-finite readings to NaN). ``in_points`` are pixel coordinates [u, v].
    """

    rgb: Any
    depth: Any
    intrinsics: CameraIntrinsics
    in_points: list[tuple[int, int]]
    object_name: str
    task: str
    object_attributes: list[str] = []
    confidence: Any = None  # optional (H, W) float32 depth-confidence map
    confidence_threshold: float | None = None
    given_mask: Any = None  # optional (H, W) bool mask supplied by the user or a simulator
    camera_to_world: Any = None  # optional (4, 4) float64 pose of the camera in the world
    ground_truth: GroundTruthParts | None = None
    source: dict[str, Any] = {}  # where the frame came from (paths, simulator item), for the result

    @field_validator("rgb")
    @classmethod
    def _rgb(cls, v: Any) -> np.ndarray:
        check_array(v, "rgb", ndim=3, last_dim=3)
        if v.dtype != np.uint8:
            raise ValueError(f"rgb must be uint8, got {v.dtype}")
        return v

    @field_validator("depth")
    @classmethod
    def _depth(cls, v: Any) -> np.ndarray:
        check_array(v, "depth", ndim=2, dtype_kind="f")
        return v.astype(np.float32, copy=False)

    @model_validator(mode="after")
    def _consistent(self) -> "Observation":
        h, w = self.rgb.shape[:2]
        if self.depth.shape != (h, w):
            raise ValueError(f"image size mismatch: rgb is {w}x{h} but depth is "
                             f"{self.depth.shape[1]}x{self.depth.shape[0]} (width x height)")
        for name in ("confidence", "given_mask"):
            arr = getattr(self, name)
            if arr is not None:
                check_array(arr, name, ndim=2)
                if arr.shape != (h, w):
                    raise ValueError(f"image size mismatch: rgb is {w}x{h} but {name} is "
                                     f"{arr.shape[1]}x{arr.shape[0]} (width x height)")
        if self.given_mask is not None and self.given_mask.dtype != bool:
            self.given_mask = self.given_mask.astype(bool)
        if not self.in_points:
            raise ValueError("no in-points given: click at least one point on the object")
        for u, v in self.in_points:
            if not (0 <= u < w and 0 <= v < h):
                raise ValueError(f"in-point [{u}, {v}] is off the image ({w}x{h} pixels)")
        if self.camera_to_world is not None:
            check_array(self.camera_to_world, "camera_to_world", ndim=2)
            if self.camera_to_world.shape != (4, 4):
                raise ValueError(f"camera_to_world must be 4x4, got {self.camera_to_world.shape}")
        return self

    @property
    def height(self) -> int:
        return int(self.rgb.shape[0])

    @property
    def width(self) -> int:
        return int(self.rgb.shape[1])

    def result_fields(self) -> dict[str, Any]:
        return {
            "object": self.object_name,
            "task": self.task,
            "object_attributes": list(self.object_attributes),
            "in_points": [list(p) for p in self.in_points],
            "image_size": [self.width, self.height],
            "intrinsics": self.intrinsics.model_dump(),
            "source": self.source,
        }
