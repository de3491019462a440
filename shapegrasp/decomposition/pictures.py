"""Picture of a decomposition: each part filled in its own colour, outlined and numbered."""
from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from ..artifacts import ConvexPart

# Distinct colours (RGB), cycled when there are more parts.
PALETTE = [(230, 25, 75), (60, 180, 75), (0, 130, 200), (245, 130, 48), (145, 30, 180),
           (70, 240, 240), (240, 50, 230), (210, 245, 60), (250, 190, 212), (0, 128, 128),
           (170, 110, 40), (128, 0, 0), (170, 255, 195), (128, 128, 0), (0, 0, 128)]


def draw_parts(rgb: np.ndarray, parts: list[ConvexPart], title: str = "") -> np.ndarray:
    """The RGB image with the parts drawn over it (returns a new RGB uint8 image)."""
    img = np.ascontiguousarray(rgb, dtype=np.uint8).copy()
    fill = img.copy()
    polys = [np.round(np.asarray(p.polygon_px)).astype(np.int32) for p in parts]
    for i, poly in enumerate(polys):
        cv2.fillPoly(fill, [poly], PALETTE[i % len(PALETTE)])
    img = cv2.addWeighted(fill, 0.45, img, 0.55, 0)
    scale = max(0.45, min(img.shape[:2]) / 600)
    thick = max(1, int(round(scale * 2)))
    for i, poly in enumerate(polys):
        cv2.polylines(img, [poly], True, PALETTE[i % len(PALETTE)], thick, cv2.LINE_AA)
    for i, poly in enumerate(polys):
        m = cv2.moments(poly.astype(np.float32))
        if m["m00"] > 0:
            c = (int(m["m10"] / m["m00"]), int(m["m01"] / m["m00"]))
        else:
            c = tuple(int(x) for x in poly.mean(axis=0))
        _label(img, str(i), c, scale, thick)
    if title:
        _label(img, title, (6, int(24 * scale) + 4), max(0.4, scale * 0.8), thick)
    return img


def _label(img: np.ndarray, text: str, org: tuple[int, int], scale: float, thick: int) -> None:
    """White text with a one-pixel black halo (same glyph widths, so it stays legible)."""
    x, y = org
    for dx, dy in ((-1, -1), (-1, 1), (1, -1), (1, 1), (0, -1), (0, 1), (-1, 0), (1, 0)):
        cv2.putText(img, text, (x + dx, y + dy), cv2.FONT_HERSHEY_SIMPLEX, scale, (0, 0, 0), thick, cv2.LINE_AA)
    cv2.putText(img, text, (x, y), cv2.FONT_HERSHEY_SIMPLEX, scale, (255, 255, 255), thick, cv2.LINE_AA)


def write_parts_picture(path: Path | None, rgb: np.ndarray, parts: list[ConvexPart], title: str = "") -> None:
    """Write the picture to ``path`` (PNG); nothing when ``path`` is None."""
    if path is None:
        return
    img = draw_parts(rgb, parts, title)
    cv2.imwrite(str(path), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
