"""Polygon -> thin, watertight slab mesh (the 2D decomposer's CoACD input)."""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
import shapely
import shapely.affinity
from shapely.geometry import MultiPolygon, Polygon

from ..errors import StageError


@dataclass
class SlabMesh:
    """A slab in normalised units: ``pixel = rotation @ vertex_xy * scale + offset``."""

    vertices: np.ndarray  # (V, 3) float64
    faces: np.ndarray  # (F, 3) int32, outward-facing, watertight
    scale: float
    offset: np.ndarray  # (2,)
    rotation: np.ndarray  # (2, 2): slab axes -> image axes
    thickness: float

    def to_pixels(self, xy: np.ndarray) -> np.ndarray:
        return (np.asarray(xy, dtype=np.float64)[:, :2] * self.scale) @ self.rotation.T + self.offset


def principal_angle(shape: Polygon | MultiPolygon) -> float:
    """Angle (radians, in the image's u-v axes) of the largest polygon's long principal axis."""
    polys = list(shape.geoms) if isinstance(shape, MultiPolygon) else [shape]
    ring = np.asarray(max(polys, key=lambda p: p.area).exterior.coords, dtype=np.float32)
    m = cv2.moments(ring)
    return 0.5 * float(np.arctan2(2 * m["mu11"], m["mu20"] - m["mu02"]))


def slab_mesh(shape: Polygon | MultiPolygon, thickness: float = 0.05, align: bool = True) -> SlabMesh:
    """Extrude a (multi)polygon with holes into a slab ``thickness`` thick.

    The polygon is first turned so its long principal axis lies along x (``align``; CoACD
    cuts along the mesh's axes, so a tilted hammer would otherwise be cut askew), then
    centred and scaled so its longer bounding-box side is 1. Top and bottom are one
    constrained-Delaunay triangulation of the polygon each, the walls two triangles per
    boundary edge: the mesh has as many vertices as the polygon has corners, twice.
    """
    theta = principal_angle(shape) if align else 0.0
    c, s = np.cos(theta), np.sin(theta)
    rotation = np.array([[c, -s], [s, c]])
    # turned by -theta about the origin: image axis theta -> slab x
    turned = shapely.affinity.affine_transform(shape, [c, s, -s, c, 0.0, 0.0])
    minx, miny, maxx, maxy = turned.bounds
    scale = max(maxx - minx, maxy - miny)
    if not scale > 0:
        raise StageError("cannot build a slab mesh from a polygon of zero size")
    centre = np.array([(minx + maxx) / 2, (miny + maxy) / 2])
    offset = rotation @ centre
    polys = list(turned.geoms) if isinstance(turned, MultiPolygon) else [turned]
    verts: list[np.ndarray] = []
    faces: list[np.ndarray] = []
    base = 0
    for poly in polys:
        p = shapely.affinity.affine_transform(
            poly, [1 / scale, 0, 0, 1 / scale, -centre[0] / scale, -centre[1] / scale])
        v, f = _extrude(shapely.geometry.polygon.orient(p, 1.0), thickness)
        verts.append(v)
        faces.append(f + base)
        base += len(v)
    return SlabMesh(np.concatenate(verts), np.concatenate(faces).astype(np.int32), float(scale), offset,
                    rotation, float(thickness))


def _extrude(poly: Polygon, thickness: float) -> tuple[np.ndarray, np.ndarray]:
    rings = [np.asarray(poly.exterior.coords)[:-1]] + [np.asarray(r.coords)[:-1] for r in poly.interiors]
    pts = np.concatenate(rings)
    index = {(float(x), float(y)): i for i, (x, y) in enumerate(pts)}
    tris = shapely.constrained_delaunay_triangles(poly)
    cap = []
    for tri in tris.geoms:
        c = np.asarray(tri.exterior.coords)[:3]
        try:
            ids = [index[(float(x), float(y))] for x, y in c]
        except KeyError:
            raise StageError("polygon triangulation added a vertex; cannot build a watertight slab") from None
        cross = (c[1, 0] - c[0, 0]) * (c[2, 1] - c[0, 1]) - (c[1, 1] - c[0, 1]) * (c[2, 0] - c[0, 0])
        cap.append(ids if cross > 0 else ids[::-1])
    cap_arr = np.asarray(cap, dtype=np.int64)
    n = len(pts)
    vertices = np.concatenate([np.c_[pts, np.zeros(n)], np.c_[pts, np.full(n, thickness)]])
    faces = [cap_arr + n, cap_arr[:, ::-1]]  # top faces +z, bottom faces -z
    start = 0
    for ring in rings:
        # exterior is CCW and holes CW, so (i -> j) with material on the left: the wall
        # triangles (i, j, j') and (i, j', i') face away from the material.
        i = np.arange(len(ring)) + start
        j = np.roll(i, -1)
        faces.append(np.c_[i, j, j + n])
        faces.append(np.c_[i, j + n, i + n])
        start += len(ring)
    return vertices, np.concatenate(faces)
