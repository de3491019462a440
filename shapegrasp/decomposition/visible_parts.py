"""Which image pixels each 3D part covers: every object point goes to a part (the part
hull it lies in or is nearest to, or the part of the support-plane column it stands in),
and a part's image polygon is the hull of its points' pixels.

Projecting whole hulls would give a part that lies under another (CoACD may cut a step
horizontally: a base slab plus a block on it) the footprint of both; assigning the
visible points gives each part the region where the camera actually sees it.
"""
from __future__ import annotations

import math

import cv2
import numpy as np
from scipy import ndimage
from scipy.spatial import ConvexHull, QhullError
from shapely.geometry import MultiPoint, Polygon

from .part_polygons import largest_piece


def subsample_grid(pixels: np.ndarray, max_points: int) -> tuple[np.ndarray, int]:
    """Indices of the points on a regular pixel lattice of stride s, so at most ~max_points."""
    s = max(1, math.ceil(math.sqrt(len(pixels) / max(max_points, 1))))
    if s == 1:
        return np.arange(len(pixels)), 1
    keep = (pixels[:, 0] % s == 0) & (pixels[:, 1] % s == 0)
    return np.nonzero(keep)[0], s


def hull_distance(points: np.ndarray, hull_vertices: np.ndarray) -> np.ndarray:
    """Signed distance-like value of points to a convex hull (<= 0 inside): max over faces."""
    try:
        eq = ConvexHull(hull_vertices).equations  # (F, 4): unit outward normal, offset
    except (QhullError, ValueError):
        return np.full(len(points), np.inf)
    return (points @ eq[:, :3].T + eq[:, 3]).max(axis=1)


def assign_points(points: np.ndarray, hulls: list[np.ndarray]) -> np.ndarray:
    """Index of the hull each point lies in (the nearest one by the face-plane distance)."""
    dist = np.stack([hull_distance(points, h) for h in hulls], axis=1)
    return np.argmin(dist, axis=1)


def main_region(pixels: np.ndarray, stride: int) -> np.ndarray:
    """The pixels of the largest 8-connected region on the stride lattice, after closing
    small gaps (scattered invalid depth) and a 3x3 opening: thin bands of stray points (a
    part's hull grazing its neighbour's side) would otherwise stretch the convex hull
    across the neighbour."""
    pad = 3
    g = pixels // stride
    g = g - g.min(axis=0) + pad
    img = np.zeros((int(g[:, 1].max()) + 1 + pad, int(g[:, 0].max()) + 1 + pad), dtype=bool)
    img[g[:, 1], g[:, 0]] = True
    img = ndimage.binary_closing(img, structure=np.ones((5, 5)))
    opened = ndimage.binary_opening(img, structure=np.ones((3, 3)))
    if opened.any():
        img = opened
    lab, n = ndimage.label(img, structure=np.ones((3, 3)))
    if n > 1:
        img = lab == (np.argmax(np.bincount(lab.ravel())[1:]) + 1)
    return pixels[img[g[:, 1], g[:, 0]]]


def visible_polygons(hulls: list[np.ndarray], points: np.ndarray, pixels: np.ndarray, shape,
                     stride: int = 1) -> list[Polygon | None]:
    """Per hull: the region of the pixels whose points lie in it (see ``labelled_polygons``)."""
    return labelled_polygons(assign_points(points, hulls), len(hulls), pixels, shape, stride)


def labelled_polygons(labels: np.ndarray, n_parts: int, pixels: np.ndarray, shape,
                      stride: int = 1) -> list[Polygon | None]:
    """Per part 0..n_parts-1: the convex hull of the main region of the pixels labelled with
    it, grown by stride/2 (the subsampling), clipped to ``shape``; None when no pixel is."""
    out: list[Polygon | None] = []
    for k in range(n_parts):
        mine = pixels[labels == k]
        if len(mine) >= 3:
            mine = main_region(mine, stride)
        uv = mine.astype(np.float64)
        if len(uv) < 3:
            out.append(None)
            continue
        ring = cv2.convexHull(uv.astype(np.float32)).reshape(-1, 2)
        hull = Polygon(ring) if len(ring) >= 3 else MultiPoint([tuple(p) for p in ring]).convex_hull
        if stride > 1 or not isinstance(hull, Polygon) or hull.area <= 0:
            hull = hull.buffer(max(stride / 2, 0.5), join_style="mitre")
        out.append(largest_piece(hull.intersection(shape)))
    return out
