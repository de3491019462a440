"""Convex parts -> the shape graph: one primitive per part, its attributes, contact edges.

Paper Sec. III-B.2, SPEC step 7. Node ids are ``<shape><index>`` (rect0, ellipse1, circle2,
triangle3) with the index the part's position after sorting the parts by centroid u, then
centroid v, then area (largest first), so the same parts always get the same ids.

Its settings, each with its default, are :class:`ShapeGraphSettings` (the ``shape_graph``
graph builder plugin's ``Params``).
"""
from __future__ import annotations

from typing import Any

import numpy as np
from pydantic import ConfigDict, Field
from scipy.spatial import cKDTree
from shapely.geometry import Polygon

from ..artifacts import (ObjectMask, ObjectPoints, Observation, SelectedDecomposition, ShapeEdge,
                         ShapeGraph, ShapeNode)
from ..errors import InputError
from ..plugin import Params
from .colors import dominant_color
from .contacts import find_contact
from .metric import SupportFrame, measure_on_plane, support_frame
from .primitives import convex_outline, fit_primitive
from .raster import pixels_inside, polygon_mask

SHORT_NAMES = {"rectangle": "rect", "ellipse": "ellipse", "circle": "circle", "triangle": "triangle"}
MIN_PART_AREA_PX = 1.0  # a part whose outline covers less than a pixel is degenerate


class ShapeGraphSettings(Params):
    """Primitive fitting, metric attributes and contact edges of the shape graph."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    epsilon: float = Field(0.08, gt=0, le=1.0, description=(
        "polygon simplification tolerance, as a fraction of sqrt(part area); three points left -> triangle"))
    circle_threshold: float = Field(0.9, gt=0, le=1.0, description=(
        "circle when area / minimum-enclosing-circle area is at least this"))
    ellipse_margin: float = Field(0.0, ge=0, le=1.0, description=(
        "ellipse only when its IoU with the part beats the rectangle's by more than this"))
    contact_tolerance_px: float = Field(2.0, ge=0, description=(
        "parts whose outlines are at most this many pixels apart are connected by an edge"))
    extent_trim: float = Field(0.02, ge=0, lt=0.5, description=(
        "quantile trimmed at each end when measuring a part's length / width from its points"))
    min_points: int = Field(10, ge=1, description=(
        "fewest valid 3D points a part needs for its cm attributes"))
    contact_neighbors: int = Field(5, ge=1, description=(
        "object points (nearest in the image) whose median depth places a contact end in 3D"))


def build_shape_graph(observation: Observation, mask: ObjectMask, object_points: ObjectPoints,
                      parts: SelectedDecomposition, p: ShapeGraphSettings) -> ShapeGraph:
    """The shape graph of the selected decomposition (see the module docstring)."""
    h, w = observation.height, observation.width
    notes: list[str] = []
    candidates: list[tuple[tuple[float, float, float], int, Any, np.ndarray]] = []
    for i, part in enumerate(parts.parts):
        try:
            fit = fit_primitive(part.polygon_px, epsilon=p.epsilon, circle_threshold=p.circle_threshold,
                                ellipse_margin=p.ellipse_margin)
        except ValueError as exc:
            notes.append(f"skipped part {i} of the decomposition: {exc}")
            continue
        hull = convex_outline(part.polygon_px)
        area, (cu, cv) = _area_centroid(hull)
        if area < MIN_PART_AREA_PX:
            notes.append(f"skipped part {i} of the decomposition: its outline covers {area:.2f} px^2, "
                         f"less than a pixel")
            continue
        candidates.append(((round(cu, 6), round(cv, 6), -round(area, 6)), i, fit, hull))
    if not candidates:
        raise InputError(f"none of the {parts.n_parts} parts of the decomposition has an area; "
                         "check the mask and decomposition pictures")
    candidates.sort(key=lambda c: (c[0], c[1]))

    pts, pix = object_points.valid()
    frame = support_frame(object_points.support_plane)
    nodes: list[ShapeNode] = []
    for index, (key, _, fit, hull) in enumerate(candidates):
        region = polygon_mask(hull, h, w)
        inside = region & mask.mask
        colour_px = observation.rgb[inside] if inside.any() else observation.rgb[region]
        if colour_px.size == 0:
            u = min(max(int(round(key[0])), 0), w - 1)
            v = min(max(int(round(key[1])), 0), h - 1)
            colour_px = observation.rgb[v:v + 1, u]
        metric = _metric(pts[pixels_inside(pix, region)], observation, frame, int(inside.sum()), p)
        nodes.append(ShapeNode(
            id=f"{SHORT_NAMES[fit.shape]}{index}", shape=fit.shape,
            polygon_px=[(round(float(a), 2), round(float(b), 2)) for a, b in hull],
            primitive=fit.params, centroid_px=(round(key[0], 2), round(key[1], 2)),
            area_px=round(-key[2], 2), aspect_ratio=round(float(fit.aspect_ratio), 4),
            angle_deg=round(float(fit.angle_deg), 2) % 180.0, color=dominant_color(colour_px), **metric))
    edges = _edges(nodes, pts, pix, observation, p)
    return ShapeGraph(nodes=nodes, edges=edges, object_attributes=list(observation.object_attributes),
                      metric=any(n.length_cm is not None for n in nodes), notes=notes)


def _metric(part_pts: np.ndarray, observation: Observation, frame: SupportFrame, n_pixels: int,
            p: ShapeGraphSettings) -> dict[str, float | None]:
    """Length, width (robust extents on the support plane) and area (pixel footprints) in cm."""
    if len(part_pts) < p.min_points:
        return {}
    m = measure_on_plane(part_pts, observation.intrinsics, frame, trim=p.extent_trim)
    area_m2 = float(m.footprints.mean()) * max(n_pixels, len(part_pts))
    return {"length_cm": round(m.extents.length * 100.0, 2), "width_cm": round(m.extents.width * 100.0, 2),
            "area_cm2": round(area_m2 * 1e4, 2)}


def _edges(nodes: list[ShapeNode], pts: np.ndarray, pix: np.ndarray, observation: Observation,
           p: ShapeGraphSettings) -> list[ShapeEdge]:
    """An edge per pair of touching parts; its length in cm from the depth at the contact's ends."""
    tree = cKDTree(pix.astype(np.float64)) if len(pix) else None
    k = min(p.contact_neighbors, len(pix))
    reach = p.contact_tolerance_px + 3.0
    edges: list[ShapeEdge] = []
    for i, a in enumerate(nodes):
        for b in nodes[i + 1:]:
            contact = find_contact(a.polygon_px, b.polygon_px, p.contact_tolerance_px)
            if contact is None:
                continue
            length_cm = None
            if tree is not None and k > 0:
                ends = []
                for end in contact.ends:
                    dist, idx = tree.query(end, k=k)
                    dist, idx = np.atleast_1d(dist), np.atleast_1d(idx)
                    if dist.min() > reach:
                        break
                    z = float(np.median(pts[idx, 2]))
                    ends.append(observation.intrinsics.deproject(np.array(end[0]), np.array(end[1]),
                                                                 np.array(z)))
                if len(ends) == 2:
                    length_cm = round(float(np.linalg.norm(ends[1] - ends[0])) * 100.0, 2)
            edges.append(ShapeEdge(a=a.id, b=b.id, length_px=round(contact.length_px, 2),
                                   length_cm=length_cm))
    return edges


def _area_centroid(hull: np.ndarray) -> tuple[float, tuple[float, float]]:
    poly = Polygon(hull)
    c = poly.centroid
    return float(poly.area), (float(c.x), float(c.y))
