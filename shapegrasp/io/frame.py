"""Load one RGB-D frame from files and turn it into an :class:`Observation`."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import ValidationError

from ..artifacts import CameraIntrinsics, Observation
from ..errors import InputError
from ..input_checks import check_intrinsics, finite_number
from .camera import read_camera
from .images import check_same_size, read_confidence, read_depth, read_mask, read_rgb


@dataclass
class Frame:
    """The arrays of one frame as read from disk, all of one H x W."""

    rgb: np.ndarray
    depth: np.ndarray
    intrinsics: CameraIntrinsics
    depth_scale: float
    mask: np.ndarray | None = None
    confidence: np.ndarray | None = None
    camera_to_world: np.ndarray | None = None
    source: dict[str, Any] = field(default_factory=dict)


def load_frame(rgb: str | Path, depth: str | Path, camera: str | Path, *,
               mask: str | Path | None = None, confidence: str | Path | None = None,
               depth_scale: float | None = None) -> Frame:
    """Read and cross-check the files of one frame.

    The depth scale is, in order: ``depth_scale`` (the user's override), the camera file's
    ``depth_scale``, else the dtype default (integer -> millimetres, float -> metres).
    """
    cam = read_camera(camera)
    rgb_arr = read_rgb(rgb)
    scale = depth_scale if depth_scale is not None else cam.depth_scale
    depth_arr, used_scale = read_depth(depth, scale)
    mask_arr = read_mask(mask) if mask else None
    conf_arr = read_confidence(confidence) if confidence else None
    check_same_size(("rgb", rgb_arr), depth=depth_arr, mask=mask_arr, confidence=conf_arr)
    h, w = rgb_arr.shape[:2]
    if (cam.width is not None and cam.width != w) or (cam.height is not None and cam.height != h):
        raise InputError(f"camera file {camera} is for {cam.width}x{cam.height} images but the rgb "
                         f"is {w}x{h}; give the intrinsics of this image size")
    k = cam.intrinsics
    check_intrinsics(k.fx, k.fy, k.cx, k.cy, w, h, f"camera file {camera}")
    source = {"rgb": str(rgb), "depth": str(depth), "camera": str(camera), "depth_scale": used_scale}
    if mask:
        source["mask"] = str(mask)
    if confidence:
        source["confidence"] = str(confidence)
    return Frame(rgb=rgb_arr, depth=depth_arr, intrinsics=cam.intrinsics, depth_scale=used_scale,
                 mask=mask_arr, confidence=conf_arr, camera_to_world=cam.camera_to_world, source=source)


def parse_in_points(points: Any) -> list[tuple[int, int]]:
    """``[[u, v], ...]`` (numbers, as a list or a JSON/YAML string) -> list of int pixel tuples."""
    if isinstance(points, str):
        import yaml  # PyYAML comes with omegaconf

        try:
            points = yaml.safe_load(points)
        except yaml.YAMLError:
            raise InputError(f"in_points {points!r} is not a list like [[u, v], [u, v]]") from None
    shape = f"in_points must be a list of [u, v] pixel pairs, got {_short(points)}"
    if isinstance(points, (str, bytes, dict)) or not hasattr(points, "__iter__"):
        raise InputError(shape)
    out = []
    for p in points:
        if isinstance(p, (str, bytes, dict)) or not hasattr(p, "__len__") or len(p) != 2:
            raise InputError(shape)
        u, v = (finite_number("an in-point coordinate", c, lo=-1e6, hi=1e6) for c in p)
        out.append((int(round(u)), int(round(v))))
    if not out:
        raise InputError("no in-points given: click at least one point on the object (scene.in_points=[[u,v]])")
    return out


def _short(value: Any, n: int = 80) -> str:
    text = repr(value)
    return text if len(text) <= n else text[:n] + "..."


def make_observation(**fields: Any) -> Observation:
    """Build an Observation; its validation failures become one-line InputErrors."""
    try:
        return Observation(**fields)
    except ValidationError as exc:
        err = exc.errors()[0]
        msg = str(err.get("msg", exc))
        if msg.startswith("Value error, "):
            msg = msg[len("Value error, "):]
        loc = ".".join(str(p) for p in err.get("loc", ()))
        raise InputError(f"bad observation: {msg}" + (f" (field '{loc}')" if loc else "")) from None


def frame_to_observation(frame: Frame, *, in_points: Any, object_name: str, task: str,
                         object_attributes: list[str] | None = None,
                         confidence_threshold: float | None = None, **extra: Any) -> Observation:
    """An Observation from a loaded frame and the user's request."""
    return make_observation(
        rgb=frame.rgb, depth=frame.depth, intrinsics=frame.intrinsics,
        in_points=parse_in_points(in_points), object_name=object_name, task=task,
        object_attributes=list(object_attributes or []), confidence=frame.confidence,
        confidence_threshold=confidence_threshold, given_mask=frame.mask,
        camera_to_world=frame.camera_to_world, source=dict(frame.source), **extra)
