"""Where a top-down grasp's geometry comes from: the object's pixels placed on the support plane.

A pixel with a valid 3D point is that point; one without (dropout on glossy or dark parts)
is its camera ray cut by the support plane lifted to the nearest measured pixel's height.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from ..artifacts import ObjectMask, ObjectPoints, Observation, ShapeGraph
from ..errors import InputError
from ..shapes.metric import SupportFrame, pixel_footprints
from ..shapes.plane_rays import nearest_measured, ray_plane_points
from ..shapes.raster import polygon_mask
from .finger_contacts import Samples


def object_samples(observation: Observation, object_points: ObjectPoints, frame: SupportFrame,
                    mask: ObjectMask | None, graph: ShapeGraph, p: Any) -> Samples | None:
    """The whole object's top surface as in-plane samples (its points, and with ``use_all_pixels``
    its pixels without depth at the nearest measured pixel's height), for the hand fit; None
    without a support plane (no heights to tell what the fingers come down on)."""
    pts, pix = object_points.valid()
    if len(pts) == 0 or not frame.from_plane:
        return None
    heights = frame.heights(pts)
    h, w = observation.height, observation.width
    node_of = np.full((h, w), -1, np.int32)  # the first node whose outline holds each pixel
    for i, node in enumerate(graph.nodes):
        node_of[polygon_mask(node.polygon_px, h, w) & (node_of < 0)] = i
    pix = np.asarray(pix, dtype=np.int64)
    if p.use_all_pixels:
        region = node_of >= 0
        if mask is not None and mask.mask.shape == region.shape:
            region |= np.asarray(mask.mask, bool)
        extra = pixels_without_points(region, object_points, observation, mask)
        if len(extra):
            h_extra = nearest_measured(extra, pix, heights)
            p_extra, ok = ray_plane_points(extra, observation.intrinsics, frame, h_extra)
            pts = np.concatenate([pts, p_extra[ok]])
            heights = np.concatenate([heights, h_extra[ok]])
            pix = np.concatenate([pix, extra[ok]])
    inside = (pix[:, 0] >= 0) & (pix[:, 0] < w) & (pix[:, 1] >= 0) & (pix[:, 1] < h)
    nodes = np.full(len(pix), -1, np.int32)
    nodes[inside] = node_of[pix[inside, 1], pix[inside, 0]]
    areas = pixel_footprints(pts, observation.intrinsics, frame.n)
    return Samples(coords=frame.coords(pts), heights=heights, areas=areas,
                   cell=float(np.sqrt(np.median(areas))), node=nodes)


def pixels_without_points(region: np.ndarray, object_points: ObjectPoints, observation: Observation,
                           mask: ObjectMask | None) -> np.ndarray:
    """(K, 2) u, v: the part's object pixels that have no object point.

    With the object mask: the outline's mask pixels. Without: the outline's pixels whose
    depth is missing (or below the confidence threshold), since a pixel with valid depth
    but no object point is background (the table inside a ring-shaped part's outline)."""
    h, w = region.shape
    has_point = np.zeros((h, w), bool)
    pix = np.asarray(object_points.pixels).reshape(-1, 2).astype(np.int64)
    ok = (pix[:, 0] >= 0) & (pix[:, 0] < w) & (pix[:, 1] >= 0) & (pix[:, 1] < h)
    has_point[pix[ok, 1], pix[ok, 0]] = True
    if mask is not None:
        if mask.mask.shape != (h, w):
            raise InputError(f"the object mask is {mask.mask.shape[1]}x{mask.mask.shape[0]} but the image is "
                             f"{w}x{h}; give a mask of the image's size")
        obj = mask.mask
    else:
        depth = observation.depth
        with np.errstate(invalid="ignore"):
            obj = ~np.isfinite(depth) | (depth <= 0)
            if observation.confidence is not None and observation.confidence_threshold is not None:
                obj |= np.asarray(observation.confidence) < observation.confidence_threshold
    v, u = np.nonzero(region & obj & ~has_point)
    return np.stack([u, v], axis=1).astype(np.int64)
