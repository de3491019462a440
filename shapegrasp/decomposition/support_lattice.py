"""The voxel lattice of the 3D decomposer, laid on the support plane.

z runs along the plane's normal (towards the camera), so heights do not depend on how the
camera looks at the table; x and y follow the object's footprint on the plane. CoACD
searches axis-aligned cutting planes, so the axes matter:

* ``rect``: the sides of the footprint's minimum-area rectangle (a box's edges fall on
  cell boundaries, no staircase for CoACD to read as concavity);
* ``area``: the principal axes of the footprint *area*, every covered cell counted once (a
  mug's body-to-handle direction, a hammer's handle); not of all points, because from an
  oblique view the visible side walls weight two of a box's edges and tilt the axis;
* ``pca``: the principal axes of all points (the earlier height field's choice);
* ``auto``: ``rect`` when the footprint fills at least ``rect_fill`` of its minimum-area
  rectangle, else ``area`` (a handle lying diagonally in a rectangle-aligned lattice cannot
  be cut off by one axis-aligned plane).

The lattice is snapped to the footprint's bounding box along those axes, with a one-cell margin.
"""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np


@dataclass
class SupportFrame:
    """Camera-frame point X <-> lattice coordinates q (one unit = ``voxel`` metres):
    X = origin + (q * voxel) @ axes, with the rows of ``axes`` e1, e2, n (n towards the camera)."""

    origin: np.ndarray  # camera-frame point of lattice (0, 0, 0), on the plane
    axes: np.ndarray  # (3, 3)
    voxel: float
    shape: tuple[int, int, int]  # (nx, ny, nz)
    notes: list[str]

    def to_camera(self, q: np.ndarray) -> np.ndarray:
        return self.origin + (np.asarray(q, dtype=np.float64) * self.voxel) @ self.axes

    def to_lattice(self, points: np.ndarray) -> np.ndarray:
        return ((np.asarray(points, dtype=np.float64) - self.origin) @ self.axes.T) / self.voxel

    def voxel_centres(self) -> np.ndarray:
        """(nx, ny, nz, 3) camera-frame centres of every voxel of the lattice."""
        nx, ny, nz = self.shape
        i, j, k = np.meshgrid(np.arange(nx) + 0.5, np.arange(ny) + 0.5, np.arange(nz) + 0.5, indexing="ij")
        return self.to_camera(np.stack([i, j, k], axis=-1))


def plane_normal(points: np.ndarray, plane: list[float] | None) -> tuple[np.ndarray, float, str]:
    """Unit normal n (the camera at the origin on its positive side) and offset d, so that
    height = n . X + d; without a usable plane, the camera axis from the farthest points."""
    if plane is not None:
        n = np.asarray(plane[:3], dtype=np.float64)
        norm = float(np.linalg.norm(n))
        if norm > 0 and np.isfinite(norm) and np.isfinite(plane[3]):
            n, d = n / norm, float(plane[3]) / norm
            if d < 0:
                n, d = -n, -d
            return n, d, ""
    z_ref = float(np.quantile(points[:, 2], 0.995))
    return np.array([0.0, 0.0, -1.0]), z_ref, "no support plane: heights along the camera axis from the farthest point"


class Footprint:
    """The points' footprint on the plane, rasterised at ``cells`` cells along its longer
    side (each covered cell counts once, however many points fall in it), and the convex
    hull of the points themselves (for exact extents)."""

    def __init__(self, ab: np.ndarray, cells: int = 100) -> None:
        self.c0 = ab.mean(axis=0)
        rel = ab - self.c0
        self.hull = cv2.convexHull(rel.astype(np.float32)).reshape(-1, 2).astype(np.float64)
        lo = rel.min(axis=0)
        self.step = max(float((rel.max(axis=0) - lo).max()) / cells, 1e-9)
        ij = np.floor((rel - lo) / self.step).astype(np.int64)
        img = np.zeros(ij.max(axis=0) + 1, bool)
        img[ij[:, 0], ij[:, 1]] = True
        ci, cj = np.nonzero(img)
        self.cells = lo + (np.stack([ci, cj], 1) + 0.5) * self.step  # covered cell centres
        self.area = len(ci) * self.step ** 2

    def along(self, d: np.ndarray) -> tuple[np.ndarray, np.ndarray, float, float]:
        """(centre (absolute), d, long side, short side): the hull's bounding box along unit d."""
        p = np.array([-d[1], d[0]])
        x, y = self.hull @ d, self.hull @ p
        centre = self.c0 + d * 0.5 * (x.min() + x.max()) + p * 0.5 * (y.min() + y.max())
        return centre, d, float(np.ptp(x)), float(np.ptp(y))

    def rect(self) -> tuple[np.ndarray, np.ndarray, float, float]:
        """The minimum-area rectangle of the hull, as ``along`` returns it (long side first)."""
        (rc, (w, h), ang) = cv2.minAreaRect((self.hull * 1000.0).astype(np.float32))  # mm: float32-safe
        t = np.radians(ang)
        d = np.array([np.cos(t), np.sin(t)])
        if w < h:
            d, w, h = np.array([-d[1], d[0]]), h, w
        return self.c0 + np.asarray(rc) / 1000.0, d, w / 1000.0, h / 1000.0

    def area_axis(self) -> np.ndarray:
        c = self.cells - self.cells.mean(axis=0)
        return np.linalg.eigh(c.T @ c)[1][:, -1]


def footprint_axes(ab: np.ndarray, how: str, rect_fill: float) -> tuple[np.ndarray, np.ndarray, float, float]:
    """(centre, long axis, long side, short side) of the footprint ``ab`` (N, 2) by rule ``how``."""
    f = Footprint(ab)
    if how == "pca":
        return f.along(np.linalg.eigh(np.cov((ab - f.c0).T))[1][:, -1])
    if how == "area":
        return f.along(f.area_axis())
    rect = f.rect()
    if how == "rect" or f.area >= rect_fill * rect[2] * rect[3]:
        return rect
    return f.along(f.area_axis())


def build_lattice(points: np.ndarray, plane: list[float] | None, *, axes: str = "auto", rect_fill: float = 0.85,
                  grid_cells: int = 32, voxel_m: float = 0.0, min_voxel_m: float = 0.0015, max_cells: int = 160,
                  margin_cells: int = 1, height_quantile: float = 0.995) -> tuple[SupportFrame, np.ndarray]:
    """The lattice over the points' footprint and the points' heights above the plane (m).
    The voxel is ``voxel_m``, or (0) the footprint's long side / ``grid_cells`` but at least
    ``min_voxel_m``; it is coarsened so that no side has more than ``max_cells`` cells."""
    n, d, note = plane_normal(points, plane)
    notes = [note] if note else []
    ref = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u1 = ref - ref.dot(n) * n
    u1 /= np.linalg.norm(u1)
    u2 = np.cross(n, u1)
    ab = np.stack([points @ u1, points @ u2], axis=1)
    centre, major, long_m, short_m = footprint_axes(ab, axes, rect_fill)
    e1 = major[0] * u1 + major[1] * u2
    e2 = np.cross(n, e1)
    c3 = centre[0] * u1 + centre[1] * u2
    voxel = voxel_m if voxel_m > 0 else max(long_m / grid_cells, min_voxel_m)
    voxel = max(voxel, 1e-6)
    if long_m / voxel > max_cells:
        notes.append(f"voxel {voxel:.4f} m coarsened to {long_m / max_cells:.4f} m (at most {max_cells} cells per side)")
        voxel = long_m / max_cells
    na = max(int(np.ceil(long_m / voxel - 1e-6)), 1)
    nb = max(int(np.ceil(short_m / voxel - 1e-6)), 1)
    lo_a = float(c3 @ e1) - (0.5 * na + margin_cells) * voxel
    lo_b = float(c3 @ e2) - (0.5 * nb + margin_cells) * voxel
    h = points @ n + d
    top = float(np.quantile(np.maximum(h, 0.0), height_quantile))
    shape = (na + 2 * margin_cells, nb + 2 * margin_cells, int(np.ceil(top / voxel)) + 2)
    origin = lo_a * e1 + lo_b * e2 - d * n
    return SupportFrame(origin, np.stack([e1, e2, n]), float(voxel), shape, notes), h
