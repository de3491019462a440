"""Where a top-down grasp's geometry comes from: the object's pixels placed on the support plane.

A pixel with a valid 3D point is that point; one without (dropout on glossy or dark parts)
is its camera ray cut by the support plane lifted to the nearest measured pixel's height.
"""
from __future__ import annotations

import numpy as np

from ..artifacts import ObjectMask, ObjectPoints, Observation, ShapeGraph
from ..errors import InputError
from ..shapes.metric import SupportFrame, pixel_footprints
from ..shapes.plane_rays import nearest_measured, ray_plane_points
from ..shapes.raster import polygon_mask
from .finger_contacts import Samples
from .top_down_settings import TopDownSettings


def object_samples(observation: Observation, object_points: ObjectPoints, frame: SupportFrame,
                    mask: ObjectMask | None, graph: ShapeGraph, p: TopDownSettings) -> Samples | None:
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
    region = node_of >= 0
    if mask is not None and mask.mask.shape == region.shape:
        region |= np.asarray(mask.mask, bool)
    if p.use_all_pixels:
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
    coords = frame.coords(pts)
    n_coords, n_heights = (neighbour_samples(observation, frame, region, coords, p) if p.avoid_neighbours
                           else (None, None))
    return Samples(coords=coords, heights=heights, areas=areas, cell=float(np.sqrt(np.median(areas))),
                   node=nodes, neighbour_coords=n_coords, neighbour_heights=n_heights)


def neighbour_samples(observation: Observation, frame: SupportFrame, region: np.ndarray, coords: np.ndarray,
                      p: TopDownSettings, max_samples: int = 20000) -> tuple[np.ndarray, np.ndarray]:
    """In-plane coordinates (M, 2) and heights (M,) of what else stands on the table within reach of
    the hand around the object: pixels with valid depth outside the object's region (grown by
    ``p.neighbour_margin_px`` so the object's own edge pixels, where stereo depth smears, are not
    counted) at least ``p.neighbour_min_height_cm`` above the support plane, in blobs wider than
    a smear line (a morphological opening), within the object's in-plane box grown by 12 cm."""
    import cv2

    depth = np.asarray(observation.depth, dtype=np.float64)
    with np.errstate(invalid="ignore"):
        valid = np.isfinite(depth) & (depth > 0)
        if observation.confidence is not None and observation.confidence_threshold is not None:
            valid &= np.asarray(observation.confidence) >= observation.confidence_threshold
    k = 2 * int(p.neighbour_margin_px) + 1
    grown = cv2.dilate(region.astype(np.uint8), np.ones((k, k), np.uint8)) > 0
    v, u = np.nonzero(valid & ~grown)
    empty = (np.zeros((0, 2)), np.zeros(0))
    if len(u) == 0:
        return empty
    pts = observation.intrinsics.deproject(u, v, depth[v, u])
    hts = frame.heights(pts)
    above = hts >= p.neighbour_min_height_cm / 100.0
    blob = np.zeros(depth.shape, np.uint8)
    blob[v[above], u[above]] = 1
    blob = cv2.morphologyEx(blob, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8)) > 0
    keep = above & blob[v, u]
    xy, hts = frame.coords(pts[keep]), hts[keep]
    lo, hi = coords.min(axis=0) - 0.12, coords.max(axis=0) + 0.12
    near = np.all((xy >= lo) & (xy <= hi), axis=1)
    xy, hts = xy[near], hts[near]
    if len(xy) > max_samples:
        idx = np.linspace(0, len(xy) - 1, max_samples).astype(np.int64)
        xy, hts = xy[idx], hts[idx]
    return xy, hts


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
