"""An in-point on a flat object lying on the table (a knife's blade, a sheet): it is within
``min_height_m`` of the support plane, so depth cannot tell it from the table, but its colour
can. The settings ``s`` are :class:`.depth_plane_settings.DepthPlaneSettings`."""
from __future__ import annotations

import cv2
import numpy as np

from .depth_plane_settings import DepthPlaneSettings
from .regions import colour_distance


def flat_region(u: int, v: int, lab: np.ndarray, valid: np.ndarray, height: np.ndarray, on_plane: np.ndarray,
                depth_edge: np.ndarray, s: DepthPlaneSettings) -> tuple[np.ndarray | None, str]:
    """The region of the in-point's colour around (u, v): 4-connected pixels with valid depth,
    not below the plane, off depth edges, whose colour is within ``colour_tol`` of the median
    colour around the in-point. Returns (region, "") or (None, why it is the support surface)
    when the region reaches the image border or holds more than ``flat_max_plane_share`` of the
    plane's pixels: then the in-point is on the table (or a cloth on it), not on an object."""
    h, w = valid.shape
    r = 2
    colour = np.median(lab[max(v - r, 0):v + r + 1, max(u - r, 0):u + r + 1].reshape(-1, 3), axis=0)
    with np.errstate(invalid="ignore"):
        allowed = valid & (height >= -s.min_height_m) & ~depth_edge
    allowed &= colour_distance(lab, colour[None, None, :], s.colour_l_weight) < s.colour_tol
    if not allowed[v, u]:
        return None, "is on the support plane (background), not on an object"
    _, comp, stats, _ = cv2.connectedComponentsWithStats(allowed.astype(np.uint8), connectivity=4)
    k = int(comp[v, u])
    x0, y0, bw, bh, _ = stats[k]
    region = comp == k
    share = (region & on_plane).sum() / max(int(on_plane.sum()), 1)
    if x0 == 0 or y0 == 0 or x0 + bw == w or y0 + bh == h or share > s.flat_max_plane_share:
        return None, "is on the support plane (background), not on an object"
    return region, ""
