"""Background under bled depth: a stereo camera fattens foreground edges, so a thin band of
the table or floor next to an object reads the object's depth. Such a band is a region of its
own colour lying along the background and matching it there; it never joins the object."""
from __future__ import annotations

import cv2
import numpy as np

from .depth_plane_settings import DepthPlaneSettings
from .regions import colour_distance


def bled_onto_background(labels: np.ndarray, region: int, box: tuple[slice, slice], background: np.ndarray,
                         lab: np.ndarray, s: DepthPlaneSettings, l_weight: float) -> bool:
    """Region ``region`` (its bounding ``box`` in ``labels``) is at most ``bleed_width_px`` thick,
    at least ``bleed_contact`` of its edge lies along ``background`` (pixels on or below the
    support plane), and 70 % of that contact matches the background in colour (``lab``)."""
    rows, cols = box
    box = (slice(max(rows.start - 3, 0), rows.stop + 3), slice(max(cols.start - 3, 0), cols.stop + 3))
    reg = labels[box] == region
    if 2.0 * cv2.distanceTransform(np.pad(reg.astype(np.uint8), 1), cv2.DIST_L2, 3).max() > s.bleed_width_px:
        return False
    bg = background[box]
    edge = reg & ~(cv2.erode(reg.astype(np.uint8), np.ones((3, 3), np.uint8)) > 0)
    sub = lab[box]
    agree, contact = 0, 0
    for dv, du in ((0, 2), (0, -2), (2, 0), (-2, 0)):  # the pixel 2 px out, across the edge
        across = np.roll(np.roll(bg, -dv, axis=0), -du, axis=1) & edge
        if across.any():
            other = np.roll(np.roll(sub, -dv, axis=0), -du, axis=1)
            contact += int(across.sum())
            agree += int((colour_distance(sub[across], other[across], l_weight) < s.colour_tol).sum())
    return contact >= s.bleed_contact * edge.sum() and agree >= 0.7 * contact
