"""A picture of a 3D scene without a GPU or a display: an orthographic virtual camera, a z-buffer,
coloured points splatted as small squares and flat-shaded convex polygons (boxes' faces, a patch).

Used by :mod:`shapegrasp.scene3d` for ``scene3d.png``. Numpy and OpenCV only: a frame of ~50k
points renders in a few tens of milliseconds (matplotlib's 3D axes took ~0.7 s with the import).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

BACKGROUND = (250, 250, 250)


@dataclass(frozen=True)
class View:
    """An orthographic camera: ``right``/``up`` span the image, ``forward`` points into the scene
    (depth grows along it); ``scale`` pixels per metre, ``origin`` the (u, v) of the point 0."""

    right: np.ndarray
    up: np.ndarray
    forward: np.ndarray
    scale: float
    origin: np.ndarray
    size: tuple[int, int]  # (width, height) in pixels

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(N, 2) pixel coordinates (u right, v down) and (N,) depths of (N, 3) points."""
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        uv = np.stack([p @ self.right, -(p @ self.up)], axis=1) * self.scale + self.origin
        return uv, p @ self.forward


def oblique_view(up_world: np.ndarray, towards_viewer: np.ndarray, extent_points: np.ndarray,
                 size: tuple[int, int], *, elevation_deg: float = 45.0, azimuth_deg: float = 25.0,
                 top_margin: int = 40, margin: int = 16) -> View:
    """A view from ``elevation_deg`` above the plane normal to ``up_world``, turned ``azimuth_deg``
    about it from the horizontal direction of ``towards_viewer`` (from the scene towards the eye), scaled and
    shifted so ``extent_points`` fill the image below a ``top_margin`` strip (for the title)."""
    up_w = np.asarray(up_world, dtype=np.float64)
    up_w = up_w / np.linalg.norm(up_w)
    h = np.asarray(towards_viewer, dtype=np.float64)
    h = h - (h @ up_w) * up_w
    if np.linalg.norm(h) < 1e-3:  # towards_viewer along up_world: another horizontal direction
        ref = np.array([1.0, 0.0, 0.0]) if abs(up_w[0]) < 0.9 else np.array([0.0, 0.0, 1.0])
        h = ref - (ref @ up_w) * up_w
    h = h / np.linalg.norm(h)
    az = np.radians(azimuth_deg)
    h = np.cos(az) * h + np.sin(az) * np.cross(up_w, h)
    el = np.radians(elevation_deg)
    eye = np.cos(el) * h + np.sin(el) * up_w  # from the scene towards the eye
    forward = -eye
    up = up_w - (up_w @ eye) * eye
    up /= np.linalg.norm(up)
    right = np.cross(forward, up)
    p = np.asarray(extent_points, dtype=np.float64).reshape(-1, 3)
    a, b = p @ right, -(p @ up)
    w, hgt = size
    span_u, span_v = max(float(np.ptp(a)), 1e-6), max(float(np.ptp(b)), 1e-6)
    scale = min((w - 2 * margin) / span_u, (hgt - top_margin - margin) / span_v)
    origin = np.array([(w - span_u * scale) / 2.0 - a.min() * scale,
                       top_margin + (hgt - top_margin - margin - span_v * scale) / 2.0 - b.min() * scale])
    return View(right=right, up=up, forward=forward, scale=float(scale), origin=origin, size=(int(w), int(hgt)))


class Canvas:
    """An RGB image with a depth buffer; nearer (smaller depth) wins."""

    def __init__(self, view: View) -> None:
        w, h = view.size
        self.view = view
        self.rgb = np.empty((h, w, 3), np.uint8)
        self.rgb[:] = BACKGROUND
        self.depth = np.full((h, w), np.inf)

    def _write(self, u: np.ndarray, v: np.ndarray, z: np.ndarray, colors: np.ndarray) -> None:
        """Per pixel keep the nearest of the candidates (u, v, z, colour) if nearer than the buffer."""
        h, w = self.depth.shape
        ok = (u >= 0) & (u < w) & (v >= 0) & (v < h) & np.isfinite(z)
        u, v, z, colors = u[ok], v[ok], z[ok], colors[ok]
        flat = v * w + u
        order = np.lexsort((z, flat))  # by pixel, nearest first
        flat, z, colors = flat[order], z[order], colors[order]
        first = np.ones(len(flat), bool)
        first[1:] = flat[1:] != flat[:-1]
        flat, z, colors = flat[first], z[first], colors[first]
        nearer = z < self.depth.reshape(-1)[flat]
        flat, z, colors = flat[nearer], z[nearer], colors[nearer]
        self.depth.reshape(-1)[flat] = z
        self.rgb.reshape(-1, 3)[flat] = colors

    def points(self, points: np.ndarray, colors: np.ndarray, radius_px: int = 1) -> None:
        """Splat points as (2 r + 1)-pixel squares in their (N, 3) uint8 colours."""
        uv, z = self.view.project(points)
        ui, vi = np.round(uv[:, 0]).astype(np.int64), np.round(uv[:, 1]).astype(np.int64)
        offs = [(du, dv) for du in range(-radius_px, radius_px + 1) for dv in range(-radius_px, radius_px + 1)]
        self._write(np.concatenate([ui + du for du, _ in offs]), np.concatenate([vi + dv for _, dv in offs]),
                    np.tile(z, len(offs)), np.tile(np.asarray(colors, np.uint8), (len(offs), 1)))

    def polygon(self, corners: np.ndarray, color: Sequence[int], *, shade: bool = True) -> None:
        """A flat convex polygon (K, 3) in ``color``, darker the more it turns away from the view."""
        import cv2

        c3 = np.asarray(corners, dtype=np.float64).reshape(-1, 3)
        uv, z = self.view.project(c3)
        col = np.asarray(color, dtype=np.float64)
        if shade:
            normal = np.cross(c3[1] - c3[0], c3[2] - c3[0])
            nn = float(np.linalg.norm(normal))
            facing = abs(float(normal @ self.view.forward)) / nn if nn > 0 else 1.0
            col = col * (0.55 + 0.45 * facing)
        h, w = self.depth.shape
        lo = np.clip(np.floor(uv.min(axis=0)).astype(int) - 1, 0, [w - 1, h - 1])
        hi = np.clip(np.ceil(uv.max(axis=0)).astype(int) + 1, 0, [w - 1, h - 1])
        if np.any(hi < lo):
            return
        roi = np.zeros((hi[1] - lo[1] + 1, hi[0] - lo[0] + 1), np.uint8)
        cv2.fillConvexPoly(roi, np.round((uv - lo) * 16).astype(np.int32), 1, cv2.LINE_8, shift=4)
        vv, uu = np.nonzero(roi)
        if len(uu) == 0:
            return
        # depth is affine in (u, v) over a flat polygon under an orthographic view
        a = np.c_[uv, np.ones(len(uv))]
        coef = np.linalg.lstsq(a, z, rcond=None)[0]
        u_px, v_px = uu + lo[0], vv + lo[1]
        zz = coef[0] * u_px + coef[1] * v_px + coef[2]
        self._write(u_px, v_px, zz, np.tile(np.clip(col, 0, 255).astype(np.uint8), (len(uu), 1)))

    def edges(self, segments: np.ndarray, color: Sequence[int], bias_m: float = 0.002) -> None:
        """Draw the visible parts of (K, 2, 3) segments one pixel wide (those not behind what the
        buffer holds by more than ``bias_m``); the buffer keeps its depths."""
        seg = np.asarray(segments, dtype=np.float64).reshape(-1, 2, 3)
        h, w = self.depth.shape
        for a, b in seg:
            uv, _ = self.view.project(np.stack([a, b]))
            n = int(np.ceil(np.linalg.norm(uv[1] - uv[0]) * 2)) + 2
            t = np.linspace(0.0, 1.0, n)[:, None]
            uv, z = self.view.project(a + t * (b - a))
            u, v = np.round(uv[:, 0]).astype(np.int64), np.round(uv[:, 1]).astype(np.int64)
            ok = (u >= 0) & (u < w) & (v >= 0) & (v < h)
            u, v, z = u[ok], v[ok], z[ok]
            seen = z <= self.depth[v, u] + bias_m
            self.rgb[v[seen], u[seen]] = color

    def box(self, corners: np.ndarray, color: Sequence[int]) -> None:
        """The six faces of a box given by its 8 corners, corner i at the low (bit 0) or high (bit 1)
        end of the box's x, y and z edges by the bits 2, 1 and 0 of i."""
        c = np.asarray(corners, dtype=np.float64).reshape(8, 3)
        for face in ((0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)):
            self.polygon(c[list(face)], color)
        pairs = [(i, i ^ bit) for i in range(8) for bit in (1, 2, 4) if not i & bit]
        self.edges(np.stack([c[[i, j]] for i, j in pairs]), tuple(int(x * 0.45) for x in color))
