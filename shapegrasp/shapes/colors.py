"""The 16 basic web colours, and the dominant one of a set of pixels."""
from __future__ import annotations

import numpy as np

#: The HTML 4 / CSS basic colours, in their canonical order (ties go to the earlier one).
WEB_COLORS: dict[str, tuple[int, int, int]] = {
    "black": (0, 0, 0), "silver": (192, 192, 192), "gray": (128, 128, 128),
    "white": (255, 255, 255), "maroon": (128, 0, 0), "red": (255, 0, 0),
    "purple": (128, 0, 128), "fuchsia": (255, 0, 255), "green": (0, 128, 0),
    "lime": (0, 255, 0), "olive": (128, 128, 0), "yellow": (255, 255, 0),
    "navy": (0, 0, 128), "blue": (0, 0, 255), "teal": (0, 128, 128), "aqua": (0, 255, 255),
}
COLOR_NAMES: tuple[str, ...] = tuple(WEB_COLORS)
_PALETTE = np.array(list(WEB_COLORS.values()), dtype=np.float32)  # (16, 3)


def nearest_color_index(rgb: np.ndarray) -> np.ndarray:
    """(N, 3) RGB values -> (N,) index into ``COLOR_NAMES`` of the nearest colour (Euclidean RGB)."""
    px = np.asarray(rgb, dtype=np.float32).reshape(-1, 3)
    # |p - c|^2 without the per-pixel constant |p|^2: (N, 16), no (N, 16, 3) temporary
    d = (_PALETTE ** 2).sum(axis=1)[None, :] - 2.0 * px @ _PALETTE.T
    return np.argmin(d, axis=1)  # argmin keeps the first of equal distances


def dominant_color(rgb: np.ndarray) -> str:
    """The most frequent nearest web colour over the pixels (ties: canonical order)."""
    idx = nearest_color_index(rgb)
    if idx.size == 0:
        raise ValueError("no pixels to take a colour from")
    counts = np.bincount(idx, minlength=len(COLOR_NAMES))
    return COLOR_NAMES[int(np.argmax(counts))]
