"""Where camera rays enter and leave simple solids: analytic depth for rendered test and
benchmark frames (a box, a vertical cylinder), no renderer needed.

Rays are ``o + t d`` with ``o`` and ``d`` of shape (..., 3); each function returns the entry
and exit parameters ``(t0, t1)`` (a ray misses where ``t0 > t1``)."""
from __future__ import annotations

import numpy as np


def box_interval(o: np.ndarray, d: np.ndarray, lo, hi) -> tuple[np.ndarray, np.ndarray]:
    """Entry and exit of the axis-aligned box [lo, hi]."""
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = (np.asarray(lo) - o) / d, (np.asarray(hi) - o) / d
    return np.nanmax(np.minimum(t1, t2), axis=-1), np.nanmin(np.maximum(t1, t2), axis=-1)


def cylinder_interval(o: np.ndarray, d: np.ndarray, x: float, y: float, r: float, z0: float, z1: float
                      ) -> tuple[np.ndarray, np.ndarray]:
    """Entry and exit of the vertical cylinder of radius ``r`` about (x, y), ``z0 <= z <= z1``."""
    px, py = o[..., 0] - x, o[..., 1] - y
    a = d[..., 0] ** 2 + d[..., 1] ** 2
    b = px * d[..., 0] + py * d[..., 1]
    disc = b * b - a * (px * px + py * py - r * r)
    root = np.sqrt(np.maximum(disc, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        ta, tb = (-b - root) / a, (-b + root) / a
        za, zb = (z0 - o[..., 2]) / d[..., 2], (z1 - o[..., 2]) / d[..., 2]
    t0, t1 = np.maximum(ta, np.minimum(za, zb)), np.minimum(tb, np.maximum(za, zb))
    return np.where(disc > 0, t0, np.inf), np.where(disc > 0, t1, -np.inf)
