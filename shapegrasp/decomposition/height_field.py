"""Object points -> a watertight voxel-column mesh standing on the support plane.

The points are expressed in a frame with its z axis along the support plane's normal
(towards the camera) and its x axis along the footprint's principal axis, and gridded at
``voxel`` metres. Each grid cell becomes a column of
voxels from the plane up to the median height of its points; the mesh is the boundary of
that voxel set, with vertices on the integer lattice (shared, so the mesh is closed).
Diagonal-only contacts between columns (which would make edges shared by four faces)
are removed by raising the lower cell of each such 2x2 window first.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from scipy import ndimage


@dataclass
class HeightFieldMesh:
    """Voxel mesh in lattice units (one unit = ``voxel`` metres) and its camera-frame pose."""

    vertices: np.ndarray  # (V, 3) lattice coordinates, float64
    faces: np.ndarray  # (F, 3) int32
    voxel: float
    origin: np.ndarray  # camera-frame point of lattice (0, 0, 0)
    axes: np.ndarray  # (3, 3) rows e1, e2, n: camera-frame directions of lattice x, y, z
    levels: np.ndarray  # (nx, ny) int: column heights in voxels (0 = empty)
    notes: list[str]

    def to_camera(self, lattice: np.ndarray) -> np.ndarray:
        return self.origin + (np.asarray(lattice, dtype=np.float64) * self.voxel) @ self.axes


def support_frame(points: np.ndarray, plane: list[float] | None) -> tuple[np.ndarray, float, str]:
    """Unit normal n (towards the camera) and offset d with height = n . p + d."""
    if plane is not None:
        n = np.asarray(plane[:3], dtype=np.float64)
        norm = np.linalg.norm(n)
        if norm > 0 and np.isfinite(norm):
            n, d = n / norm, float(plane[3]) / norm
            if d < 0:  # the camera (origin) must be on the positive side
                n, d = -n, -d
            return n, d, "support plane"
    z_ref = float(np.max(points[:, 2]))
    return np.array([0.0, 0.0, -1.0]), z_ref, "camera axis (no support plane): base at the farthest point"


def height_field_mesh(points: np.ndarray, plane: list[float] | None, voxel: float = 0.0,
                      grid_cells: int = 40, max_grid_cells: int = 160) -> HeightFieldMesh:
    """Build the voxel-column mesh. ``voxel`` <= 0 picks longest footprint side / grid_cells."""
    points = np.asarray(points, dtype=np.float64)
    n, d, frame_note = support_frame(points, plane)
    ref = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = ref - ref.dot(n) * n
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(n, e1)
    # grid along the footprint's principal axes: CoACD cuts along the mesh's axes
    ab = np.stack([points @ e1, points @ e2], axis=1)
    _, vecs = np.linalg.eigh(np.cov(ab.T))
    major = vecs[:, -1]
    e1, e2 = major[0] * e1 + major[1] * e2, -major[1] * e1 + major[0] * e2
    if np.cross(e1, e2).dot(n) < 0:
        e2 = -e2
    axes = np.stack([e1, e2, n])
    a, b = points @ e1, points @ e2
    h = np.maximum(points @ n + d, 0.0)
    # flying pixels far above the object would make lone spikes: cap at a high quantile
    h = np.minimum(h, np.quantile(h, 0.995))
    notes = [] if frame_note == "support plane" else [f"heights along the {frame_note}"]
    extent = max(float(np.ptp(a)), float(np.ptp(b)), 1e-6)
    if voxel <= 0:
        voxel = extent / grid_cells * (1 + 1e-6)  # the farthest point stays in cell grid_cells - 1
    if extent / voxel > max_grid_cells:
        notes.append(f"voxel {voxel:.4f} m coarsened to {extent / max_grid_cells:.4f} m "
                     f"(at most {max_grid_cells} cells per side)")
        voxel = extent / max_grid_cells
    ia = np.floor((a - a.min()) / voxel).astype(np.int64)
    ib = np.floor((b - b.min()) / voxel).astype(np.int64)
    nx, ny = int(ia.max()) + 1, int(ib.max()) + 1
    cell = ia * ny + ib
    order = np.lexsort((h, cell))
    cells, start, count = np.unique(cell[order], return_index=True, return_counts=True)
    top_h = h[order][start + (9 * (count - 1)) // 10]  # 90th percentile: the top, not side faces
    # cells a sliver of the footprint reaches (a few points at the edge) would notch the outline
    sparse = count < 0.1 * np.median(count)
    top = np.full(nx * ny, np.nan)
    top[cells[~sparse]] = top_h[~sparse]
    top = _median3(top.reshape(nx, ny))
    levels = np.zeros((nx, ny), dtype=np.int64)
    occ = np.isfinite(top)
    # quantise about the median top height, so the widest plateau sits mid-level and depth
    # noise does not flip its cells between two levels
    ref = float(np.median(top[occ]))
    ref_level = max(int(np.rint(ref / voxel)), 1)
    levels[occ] = np.maximum(np.rint((top[occ] - ref) / voxel).astype(np.int64) + ref_level, 1)
    levels, verts, faces = column_mesh(_fill_gaps(levels))
    origin = a.min() * e1 + b.min() * e2 - d * n
    return HeightFieldMesh(verts, faces, float(voxel), origin, axes, levels, notes)


def column_mesh(levels: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(levels, vertices, faces): the closed surface of voxel columns ``levels[i, j]`` high,
    after removing diagonal-only contacts (which raises some cells)."""
    levels = _remove_diagonal_contacts(np.asarray(levels, dtype=np.int64))
    verts, faces = _column_surface(levels)
    return levels, verts, faces


def _median3(top: np.ndarray) -> np.ndarray:
    """3x3 median over the occupied cells (NaN = empty stays empty): removes per-cell depth
    noise, which would otherwise pit a flat top with one-voxel holes, and keeps steps."""
    padded = np.pad(top, 1, constant_values=np.nan)
    nx, ny = top.shape
    stack = np.stack([padded[i:i + nx, j:j + ny] for i in range(3) for j in range(3)])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN windows
        med = np.nanmedian(stack, axis=0)
    return np.where(np.isfinite(top), med, np.nan)


def _fill_gaps(levels: np.ndarray) -> np.ndarray:
    """Close one-cell gaps (cells no point fell in) with the neighbours' median level."""
    occ = levels > 0
    closed = ndimage.binary_closing(np.pad(occ, 1), structure=np.ones((3, 3)))[1:-1, 1:-1]
    new = closed & ~occ
    if new.any():
        med = ndimage.median_filter(np.where(occ, levels, 0), size=3)
        levels = levels.copy()
        levels[new] = np.maximum(med[new], 1)
    return levels


def _remove_diagonal_contacts(levels: np.ndarray) -> np.ndarray:
    lv = np.pad(levels, 1)
    for _ in range(4 * max(lv.shape)):
        a, b = lv[:-1, :-1], lv[1:, 1:]  # one diagonal of each 2x2 window
        c, e = lv[1:, :-1], lv[:-1, 1:]  # the other
        changed = False
        for (p, q, r, s, roff, soff) in ((a, b, c, e, (1, 0), (0, 1)), (c, e, a, b, (0, 0), (1, 1))):
            bad = np.minimum(p, q) > np.maximum(r, s)
            if not bad.any():
                continue
            changed = True
            i, j = np.nonzero(bad)
            target = np.minimum(p, q)[i, j]
            raise_r = r[i, j] >= s[i, j]  # raise the higher of the two low cells
            ri = np.where(raise_r, i + roff[0], i + soff[0])
            rj = np.where(raise_r, j + roff[1], j + soff[1])
            np.maximum.at(lv, (ri, rj), target)
        if not changed:
            break
    return lv[1:-1, 1:-1]


def _column_surface(levels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Boundary quads of the voxel set {(i, j, k): k < levels[i, j]}, outward, as triangles."""
    nz = int(levels.max())
    occ = np.zeros((levels.shape[0] + 2, levels.shape[1] + 2, nz + 2), dtype=bool)
    occ[1:-1, 1:-1, 1:-1] = np.arange(nz)[None, None, :] < levels[:, :, None]
    quads = []
    unit = np.array([[0, 0], [1, 0], [1, 1], [0, 1]])
    for ax in range(3):
        ax1, ax2 = (ax + 1) % 3, (ax + 2) % 3
        diff = occ.astype(np.int8) - np.roll(occ, -1, axis=ax).astype(np.int8)
        for sign in (1, -1):  # +1: solid then empty along +ax (face normal +ax)
            idx = np.argwhere(diff == sign)
            if not len(idx):
                continue
            corners = np.repeat(idx[:, None, :], 4, axis=1).astype(np.int64)
            corners[:, :, ax] += 1
            corners[:, :, ax1] += unit[:, 0]
            corners[:, :, ax2] += unit[:, 1]
            quads.append(corners if sign == 1 else corners[:, ::-1])
    q = np.concatenate(quads) - 1  # undo the padding offset
    flat = q.reshape(-1, 3)
    verts, inverse = np.unique(flat, axis=0, return_inverse=True)
    qi = inverse.reshape(-1, 4)
    faces = np.concatenate([qi[:, [0, 1, 2]], qi[:, [0, 2, 3]]]).astype(np.int32)
    return verts.astype(np.float64), faces

