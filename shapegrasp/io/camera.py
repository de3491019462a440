"""Reader for the camera file: a JSON object with pinhole intrinsics.

Required keys: ``fx``, ``fy``, ``cx``, ``cy`` (pixels). Optional: ``depth_scale`` (metres
per stored depth unit, e.g. 0.001 for millimetre PNGs), ``width`` / ``height`` (checked
against the images), ``camera_to_world`` (4x4 row-major pose of the camera in the world).
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..artifacts import CameraIntrinsics
from ..errors import InputError
from .images import existing_file

REQUIRED_KEYS = ("fx", "fy", "cx", "cy")


@dataclass
class CameraFile:
    """What a camera file holds."""

    intrinsics: CameraIntrinsics
    depth_scale: float | None = None
    width: int | None = None
    height: int | None = None
    camera_to_world: np.ndarray | None = None


def _number(data: dict[str, Any], key: str, p: Path, *, positive: bool = False) -> float:
    value = data[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(f"camera file {p}: '{key}' must be a number, got {value!r}")
    if positive and value <= 0:
        raise InputError(f"camera file {p}: '{key}' must be positive, got {value!r}")
    return float(value)


def read_camera(path: str | Path) -> CameraFile:
    """Parse a camera JSON file; a missing or malformed key is an InputError naming it."""
    p = existing_file(path, "camera")
    try:
        data = json.loads(p.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InputError(f"camera file {p} is not valid JSON: {exc}") from None
    if not isinstance(data, dict):
        raise InputError(f"camera file {p} must hold a JSON object with {', '.join(REQUIRED_KEYS)}")
    for key in REQUIRED_KEYS:
        if key not in data:
            raise InputError(f"camera file {p} is missing key '{key}' (needs {', '.join(REQUIRED_KEYS)} in pixels)")
    fx, fy = (_number(data, k, p, positive=True) for k in ("fx", "fy"))
    cx, cy = (_number(data, k, p) for k in ("cx", "cy"))
    out = CameraFile(intrinsics=CameraIntrinsics(fx=fx, fy=fy, cx=cx, cy=cy))
    if data.get("depth_scale") is not None:
        out.depth_scale = _number(data, "depth_scale", p, positive=True)
    for key in ("width", "height"):
        if data.get(key) is not None:
            setattr(out, key, int(_number(data, key, p, positive=True)))
    if data.get("camera_to_world") is not None:
        try:
            pose = np.asarray(data["camera_to_world"], dtype=np.float64)
        except (TypeError, ValueError):
            pose = np.zeros(0)
        if pose.shape != (4, 4) or not np.all(np.isfinite(pose)):
            raise InputError(f"camera file {p}: 'camera_to_world' must be a 4x4 matrix of numbers")
        out.camera_to_world = pose
    return out


def write_camera(path: str | Path, intrinsics: CameraIntrinsics, **extra: Any) -> None:
    """Write a camera file that :func:`read_camera` reads back (extra keys as given)."""
    data: dict[str, Any] = intrinsics.model_dump()
    for k, v in extra.items():
        data[k] = np.asarray(v).tolist() if isinstance(v, np.ndarray) else v
    Path(path).write_text(json_lines(data))


def json_lines(data: dict[str, Any]) -> str:
    """JSON text with one top-level key per line (nested lists stay on their line)."""
    body = ",\n".join(f" {json.dumps(str(k))}: {json.dumps(v)}" for k, v in data.items())
    return "{\n" + body + "\n}\n"
