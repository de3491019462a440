"""Checks on what a user or a client sends, shared by the CLI (``python -m shapegrasp``) and the
grasp service: the words (object, task, attributes, frame ids), the numbers, the camera's
intrinsics and the depth image. Each failure is one line naming the value and what is wrong
with it, raised before any heavy work:

- words: one line of printable text; control characters (NUL, ANSI escapes, bidi overrides)
  are refused, whitespace runs become one space, at most ``MAX_TEXT`` characters;
- numbers: finite (no NaN, no infinity, nothing that overflows to it), within a stated range;
- intrinsics: a focal length whose field of view a camera can have (``MIN_FOV_DEG`` to
  ``MAX_FOV_DEG``), square-ish pixels, a principal point near the image;
- depth: a depth camera's dtype (16-bit integers or floats: an 8-bit image is a picture of
  depth whose range is lost) and values a depth camera measures (``DEPTH_RANGE_M`` after the
  scale), so a wrong ``depth_scale`` is named instead of giving a confident grasp in the wrong place.
"""
from __future__ import annotations

import math
import unicodedata
from typing import TYPE_CHECKING, Any

from .errors import InputError

if TYPE_CHECKING:  # numpy is imported by the depth checks only (the CLI's --help needs none of it)
    import numpy as np

MAX_TEXT = 500
MIN_FOV_DEG, MAX_FOV_DEG = 1.0, 175.0
MAX_PIXEL_ASPECT = 4.0
DEPTH_RANGE_M = (0.05, 20.0)  # the median valid reading of any RGB-D camera on a robot
BIDI_CONTROLS = {"\u202a", "\u202b", "\u202c", "\u202d", "\u202e", "\u2066", "\u2067", "\u2068", "\u2069"}


def plain_text(name: str, value: Any, *, max_len: int = MAX_TEXT) -> str:
    """``value`` as one line of printable text (whitespace runs collapsed); InputError otherwise."""
    text = " ".join(str(value if value is not None else "").split())
    bad = next((c for c in text if unicodedata.category(c) == "Cc" or c in BIDI_CONTROLS), None)
    if bad is not None:
        raise InputError(f"{name} holds the control character U+{ord(bad):04X}: send plain text "
                         f"(no NUL, escape sequences or direction overrides)")
    if len(text) > max_len:
        raise InputError(f"{name} is longer than {max_len} characters ({len(text)})")
    return text


def finite_number(name: str, value: Any, *, lo: float | None = None, hi: float | None = None) -> float:
    """``value`` as a finite float within [lo, hi]; InputError naming it otherwise."""
    try:
        if isinstance(value, bool):
            raise TypeError
        number = float(value)
    except (TypeError, ValueError, OverflowError):
        raise InputError(f"{name} must be a number, got {_short(value)}") from None
    if not math.isfinite(number):
        raise InputError(f"{name} must be a finite number, got {_short(value)}")
    if (lo is not None and number < lo) or (hi is not None and number > hi):
        raise InputError(f"{name} must be between {lo:g} and {hi:g}, got {number:g}")
    return number


def field_of_view_deg(focal_px: float, size_px: int) -> float:
    return math.degrees(2.0 * math.atan(size_px / (2.0 * focal_px)))


def check_intrinsics(fx: float, fy: float, cx: float, cy: float, width: int, height: int, where: str) -> None:
    """Refuse intrinsics no camera of this image size has (``where`` names the camera file)."""
    for key, focal, size in (("fx", fx, width), ("fy", fy, height)):
        fov = field_of_view_deg(focal, size)
        if not MIN_FOV_DEG <= fov <= MAX_FOV_DEG:
            raise InputError(f"{where}: {key} = {focal:g} px gives a {fov:.3g} deg field of view over {size} px; "
                             f"a camera has {MIN_FOV_DEG:g}-{MAX_FOV_DEG:g} deg (are these the intrinsics of "
                             f"this {width}x{height} image, in pixels?)")
    if not 1.0 / MAX_PIXEL_ASPECT <= fx / fy <= MAX_PIXEL_ASPECT:
        raise InputError(f"{where}: fx / fy = {fx / fy:.3g}; pixels that are not close to square mean "
                         f"fx and fy are from different image sizes")
    for key, centre, size in (("cx", cx, width), ("cy", cy, height)):
        if not -0.5 * size <= centre <= 1.5 * size:
            raise InputError(f"{where}: {key} = {centre:g} px lies far outside the {width}x{height} image; "
                             f"the principal point is near the image centre")


def check_depth_dtype(dtype: np.dtype, where: str) -> None:
    """An 8-bit or boolean depth image lost the camera's range: refuse it with the reason."""
    import numpy as np

    dt = np.dtype(dtype)
    if dt.kind == "b" or (dt.kind in "iu" and dt.itemsize == 1):
        raise InputError(f"{where} is {dt} (8-bit): that is a picture of depth, not a depth camera's "
                         f"reading; send 16-bit PNG (millimetres) or .npy/.npz float metres")
    if dt.kind not in "iuf":
        raise InputError(f"{where} has non-numeric dtype {dt}")


def check_depth_values(depth_m: np.ndarray, scale: float, where: str) -> None:
    """Refuse a depth image whose readings (after ``scale`` metres per unit) no depth camera
    gives: the wrong ``depth_scale`` is the usual cause. A frame with no valid reading at all
    passes (the pipeline then works from the 2D mask alone and says so)."""
    import numpy as np

    valid = depth_m[np.isfinite(depth_m)]
    if valid.size == 0:
        return
    median = float(np.median(valid))
    lo, hi = DEPTH_RANGE_M
    if not lo <= median <= hi:
        raise InputError(f"{where}: the median reading is {median:.4g} m with depth_scale {scale:g} m per unit, "
                         f"outside the {lo:g}-{hi:g} m a depth camera measures; set depth_scale (metres per "
                         f"stored unit: 0.001 for millimetres) in the camera file or scene.depth_scale")


def _short(value: Any, n: int = 40) -> str:
    text = repr(value)
    return text if len(text) <= n else text[:n] + "..."


def experiment_problem(overrides: list[str], conf_dirs: Any) -> str | None:
    """A one-line message for ``+experiment=`` / ``experiment=`` naming anything but one of the
    experiments in the config folders (``conf_dirs``: the package's, plus any the operator put on
    the search path) by name: a path such as ``../../etc/x`` reaches any YAML file. None: fine."""
    from pathlib import Path

    dirs = [conf_dirs] if isinstance(conf_dirs, (str, Path)) else list(conf_dirs)
    known = sorted({f.stem for d in dirs for f in (Path(d) / "experiment").glob("*.yaml")})
    for arg in overrides:
        key, sep, value = str(arg).strip().partition("=")
        if not sep or key.lstrip("+~") != "experiment":
            continue
        for name in (v.strip() for v in value.split(",")):
            if name not in known:
                return (f"unknown experiment {name[:60]!r}: experiments are named, not given as paths; choose one "
                        f"of {', '.join(known)} (conf/experiment/*.yaml)")
    return None
