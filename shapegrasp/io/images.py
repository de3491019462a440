"""Readers for the per-pixel files of one RGB-D frame: colour, depth, mask, confidence.

Every failure is an :class:`~shapegrasp.errors.InputError` whose one-line message names
the file and what to do. Arrays come back in the conventions of :class:`Observation`:
RGB uint8 (H, W, 3) in RGB order, depth float32 metres with NaN where invalid, masks
bool (H, W), confidence float32 (H, W).
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import numpy as np

from ..errors import InputError
from ..input_checks import check_depth_dtype, check_depth_values

IMAGE_SUFFIXES = {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff"}
ARRAY_SUFFIXES = {".npy", ".npz"}


def existing_file(path: str | Path, what: str) -> Path:
    """``path`` as a Path when it names a regular file; InputError saying what it is otherwise."""
    p = Path(path).expanduser()
    if p.is_dir():
        raise InputError(f"{what} path {p} is a directory; give the {what} image file in it")
    if p.exists() and not p.is_file():
        raise InputError(f"{what} path {p} is not a regular file (a device, pipe or socket); give an image file")
    if not p.is_file():
        raise InputError(f"{what} file not found: {p}")
    return p


def _load_array(p: Path, what: str, npz_keys: tuple[str, ...]) -> np.ndarray:
    """An array from .npy, or from .npz (first of ``npz_keys`` present, else its only array)."""
    try:
        if p.suffix.lower() == ".npy":
            return np.load(p, allow_pickle=False)
        with np.load(p, allow_pickle=False) as z:
            names = list(z.files)
            for key in npz_keys:
                if key in names:
                    return z[key]
            if len(names) == 1:
                return z[names[0]]
            raise InputError(f"{what} file {p} holds arrays {names}; name one of them "
                             f"{list(npz_keys)} or keep a single array")
    except InputError:
        raise
    except Exception as exc:  # numpy raises ValueError/OSError/zipfile errors on bad files
        raise InputError(f"{what} file {p} could not be read as a numpy array: {exc}") from None


def _load_image(p: Path, what: str) -> np.ndarray:
    arr = cv2.imread(str(p), cv2.IMREAD_UNCHANGED)
    if arr is None:
        raise InputError(f"{what} file {p} could not be read as an image (corrupt or unsupported format)")
    return arr


def _load_any(path: str | Path, what: str, npz_keys: tuple[str, ...]) -> tuple[Path, np.ndarray, bool]:
    """(path, array, came_from_image_file)."""
    p = existing_file(path, what)
    suffix = p.suffix.lower()
    if suffix in ARRAY_SUFFIXES:
        return p, _load_array(p, what, npz_keys), False
    if suffix in IMAGE_SUFFIXES:
        return p, _load_image(p, what), True
    raise InputError(f"{what} file {p} has unsupported type '{suffix}'; use "
                     f"{', '.join(sorted(IMAGE_SUFFIXES | ARRAY_SUFFIXES))}")


def read_rgb(path: str | Path) -> np.ndarray:
    """Colour image -> (H, W, 3) uint8 in RGB order.

    Image files (PNG/JPG/...) are read with OpenCV (BGR on disk order) and converted; an
    alpha channel is dropped and a grey image is repeated to 3 channels. ``.npy``/``.npz``
    arrays are taken as RGB already; float arrays in [0, 1] are scaled to 0..255.
    """
    p, arr, from_image = _load_any(path, "rgb", ("rgb", "color", "image"))
    if arr.ndim == 2:
        arr = np.repeat(arr[:, :, None], 3, axis=2)
    if arr.ndim != 3 or arr.shape[2] not in (3, 4):
        raise InputError(f"rgb file {p} must be an H x W x 3 colour image, got shape {arr.shape}")
    if from_image:
        code = cv2.COLOR_BGRA2RGB if arr.shape[2] == 4 else cv2.COLOR_BGR2RGB
        arr = cv2.cvtColor(arr, code)
    else:
        arr = arr[:, :, :3]
    if arr.dtype == np.uint16:
        arr = (arr // 257).astype(np.uint8)
    elif arr.dtype.kind == "f":
        finite = arr[np.isfinite(arr)]
        top = 1.0 if finite.size == 0 or finite.max() <= 1.0 else 255.0
        arr = np.clip(np.nan_to_num(arr) * (255.0 / top), 0, 255).round().astype(np.uint8)
    elif arr.dtype != np.uint8:
        if arr.dtype.kind not in "iu" or arr.min() < 0 or arr.max() > 255:
            raise InputError(f"rgb file {p} has dtype {arr.dtype} with values outside 0..255")
        arr = arr.astype(np.uint8)
    return np.ascontiguousarray(arr)


def default_depth_scale(dtype: np.dtype) -> float:
    """Metres per stored unit when neither the camera file nor the user says: integers are
    millimetres, floats are metres."""
    return 0.001 if np.dtype(dtype).kind in "iu" else 1.0


def read_depth(path: str | Path, depth_scale: float | None = None) -> tuple[np.ndarray, float]:
    """Depth image -> ((H, W) float32 metres with NaN where invalid, scale used).

    ``depth_scale`` is metres per stored unit (0.001 for millimetres); None picks
    :func:`default_depth_scale` from the stored dtype. Zero, negative, NaN and infinite
    readings become NaN.
    """
    p, arr, _ = _load_any(path, "depth", ("depth", "depth_m", "depth_mm"))
    if arr.ndim == 3 and arr.shape[2] == 1:
        arr = arr[:, :, 0]
    if arr.ndim != 2:
        raise InputError(f"depth file {p} must be a single-channel H x W image, got shape {arr.shape}"
                         + (" (a colour PNG? save depth as 16-bit grey PNG or .npy)" if arr.ndim == 3 else ""))
    check_depth_dtype(arr.dtype, f"depth file {p}")
    scale = default_depth_scale(arr.dtype) if depth_scale is None else float(depth_scale)
    if not np.isfinite(scale) or scale <= 0:
        raise InputError(f"depth_scale must be a positive number of metres per unit, got {depth_scale!r}")
    with np.errstate(invalid="ignore", over="ignore"):
        depth = arr.astype(np.float64) * scale
        depth[~np.isfinite(depth) | (depth <= 0)] = np.nan
    check_depth_values(depth, scale, f"depth file {p}")
    return depth.astype(np.float32), scale


def read_mask(path: str | Path) -> np.ndarray:
    """Object mask -> (H, W) bool. Accepts 0/255 or 0/1 images (1 or 3 channels, any
    non-zero pixel is the object; an alpha channel is ignored) and bool/int .npy arrays."""
    p, arr, from_image = _load_any(path, "mask", ("mask",))
    if arr.ndim == 3:
        if arr.shape[2] not in (1, 3, 4):
            raise InputError(f"mask file {p} must be H x W (or H x W x 1/3 channels), got shape {arr.shape}")
        arr = arr[:, :, :3].max(axis=2) if arr.shape[2] > 1 else arr[:, :, 0]
    if arr.ndim != 2:
        raise InputError(f"mask file {p} must be a 2D H x W mask, got shape {arr.shape}")
    if arr.dtype.kind not in "biuf":
        raise InputError(f"mask file {p} has non-numeric dtype {arr.dtype}")
    return np.asarray(np.nan_to_num(arr) > 0)


def read_confidence(path: str | Path) -> np.ndarray:
    """Depth-confidence map -> (H, W) float32 in 0..1 (uint8 images / 255, uint16 / 65535;
    float arrays are kept as they are, so the threshold is in their own units)."""
    p, arr, _ = _load_any(path, "confidence", ("confidence", "conf"))
    if arr.ndim == 3 and arr.shape[2] == 1:
        arr = arr[:, :, 0]
    if arr.ndim != 2:
        raise InputError(f"confidence file {p} must be a single-channel H x W map, got shape {arr.shape}")
    if arr.dtype == np.uint8:
        return arr.astype(np.float32) / 255.0
    if arr.dtype == np.uint16:
        return arr.astype(np.float32) / 65535.0
    if arr.dtype.kind not in "biuf":
        raise InputError(f"confidence file {p} has non-numeric dtype {arr.dtype}")
    return np.nan_to_num(arr.astype(np.float32), nan=0.0)


def check_same_size(reference: tuple[str, np.ndarray], **others: Any) -> None:
    """Raise InputError when any given array's H x W differs from the reference's."""
    ref_name, ref = reference
    h, w = ref.shape[:2]
    for name, arr in others.items():
        if arr is None:
            continue
        if arr.shape[:2] != (h, w):
            raise InputError(f"image size mismatch: {ref_name} is {w}x{h} but {name} is "
                             f"{arr.shape[1]}x{arr.shape[0]} (width x height); give files of one frame")
