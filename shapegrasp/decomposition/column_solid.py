"""The object's solid on the support-plane lattice, from what one view shows.

A voxel is solid when it lies under the **column top** seen above its cell (the object
rests on the plane and is solid under its visible top) and inside the **silhouette
cone** (nothing of the object projects outside the mask, whatever the depth says).

One completion makes hollow or half-seen objects decomposable: **basins** of the top map
(cells lower than a closed rim around them: an open cup's inside, seen or hidden behind
its near rim, dropout pits in a top face) are filled up to the rim, voxel by voxel, only
while the voxel stays inside the silhouette cone, so a through-hole the table is seen
through (a finger loop lying flat) stays open. The convex parts wanted are solids, not
shells: a cup is a body, not a ring of slices.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass

import cv2
import numpy as np
from scipy import ndimage

from .support_lattice import SupportFrame


def column_tops(frame: SupportFrame, points: np.ndarray, heights: np.ndarray, quantile: float = 0.97,
                sparse_fraction: float = 0.1) -> np.ndarray:
    """(nx, ny) int column heights in voxels (0 = no points): the ``quantile`` of each cell's
    point heights (clipped to [0, 99.5th percentile], so lone flying pixels make no spikes);
    cells with fewer than ``sparse_fraction`` of the median count dropped; 3x3 median over
    the occupied cells; quantised about the median top so the widest plateau does not
    flicker between two levels. A high quantile, not the median: a cell seen only through a
    vertical wall (common on the camera side of an oblique view) would sit below the top."""
    nx, ny, _ = frame.shape
    q = frame.to_lattice(points)
    i = np.clip(np.floor(q[:, 0]).astype(np.int64), 0, nx - 1)
    j = np.clip(np.floor(q[:, 1]).astype(np.int64), 0, ny - 1)
    h = np.maximum(heights, 0.0)
    h = np.minimum(h, np.quantile(h, 0.995))
    cell = i * ny + j
    order = np.lexsort((h, cell))
    cells, start, count = np.unique(cell[order], return_index=True, return_counts=True)
    top_h = h[order][start + np.floor(quantile * (count - 1)).astype(np.int64)]
    sparse = count < sparse_fraction * np.median(count)
    top = np.full(nx * ny, np.nan)
    top[cells[~sparse]] = top_h[~sparse]
    top = _nanmedian3(top.reshape(nx, ny))
    occ = np.isfinite(top)
    levels = np.zeros((nx, ny), np.int64)
    if occ.any():
        ref = float(np.median(top[occ]))
        ref_level = max(int(np.rint(ref / frame.voxel)), 1)
        levels[occ] = np.maximum(np.rint((top[occ] - ref) / frame.voxel).astype(np.int64) + ref_level, 1)
    return np.minimum(levels, frame.shape[2])


def _nanmedian3(top: np.ndarray) -> np.ndarray:
    """3x3 median over the occupied cells only (NaN = empty stays empty)."""
    padded = np.pad(top, 1, constant_values=np.nan)
    nx, ny = top.shape
    stack = np.stack([padded[a:a + nx, b:b + ny] for a in range(3) for b in range(3)])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN windows
        med = np.nanmedian(stack, axis=0)
    return np.where(np.isfinite(top), med, np.nan)


def silhouette_free(frame: SupportFrame, mask: np.ndarray, fx: float, fy: float, cx: float, cy: float) -> np.ndarray:
    """(nx, ny, nz) bool: voxels certainly empty because they project inside the image but
    farther from the mask than their projected half-diagonal (0.87 voxel x f / z)."""
    c = frame.voxel_centres()
    z = c[..., 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        u, v = fx * c[..., 0] / z + cx, fy * c[..., 1] / z + cy
        r = 0.87 * frame.voxel * max(fx, fy) / z
    h, w = mask.shape
    dist_out = cv2.distanceTransform((~np.asarray(mask, bool)).astype(np.uint8), cv2.DIST_L2, 3)
    ui, vi = np.rint(u), np.rint(v)
    in_image = (z > 0) & (ui >= 0) & (ui < w) & (vi >= 0) & (vi < h)
    ui = np.clip(np.nan_to_num(ui), 0, w - 1).astype(np.int64)
    vi = np.clip(np.nan_to_num(vi), 0, h - 1).astype(np.int64)
    return in_image & (dist_out[vi, ui] > r)


def fill_basins(levels: np.ndarray) -> np.ndarray:
    """Grey-level hole filling of the top map (reconstruction by erosion, 4-connected
    flow): each cell raised to the lowest rim level water would cross to leave the grid."""
    pad = np.pad(levels, 1)
    marker = np.full_like(pad, pad.max())
    marker[0, :] = marker[-1, :] = marker[:, 0] = marker[:, -1] = 0
    cross = ndimage.generate_binary_structure(2, 1)
    for _ in range(4 * sum(pad.shape)):
        new = np.maximum(pad, ndimage.grey_erosion(marker, footprint=cross))
        if np.array_equal(new, marker):
            break
        marker = new
    return marker[1:-1, 1:-1]


def raise_within(levels: np.ndarray, target: np.ndarray, allowed: np.ndarray) -> np.ndarray:
    """Raise each column from ``levels`` towards ``target``, stopping at its first voxel
    that is not ``allowed`` (nx, ny, nz)."""
    nz = allowed.shape[2]
    k = np.arange(nz)[None, None, :]
    blocked = (k >= levels[..., None]) & (k < target[..., None]) & ~allowed
    first_block = np.where(blocked.any(axis=2), np.argmax(blocked, axis=2), nz)
    return np.maximum(levels, np.minimum(target, first_block))


def largest_components(occ: np.ndarray, keep_fraction: float = 0.1) -> np.ndarray:
    """The 6-connected components with at least ``keep_fraction`` of the largest one's voxels."""
    lab, n = ndimage.label(occ)
    if n <= 1:
        return occ
    sizes = np.bincount(lab.ravel())[1:]
    return np.isin(lab, np.nonzero(sizes >= keep_fraction * sizes.max())[0] + 1)


@dataclass
class SolidStats:
    """What the solid builder did (for the decomposition's reason and the tests)."""

    n_voxels: int
    n_columns: int
    basin_voxels: int  # voxels the basin fill added
    trimmed_voxels: int  # voxels under a column top removed by the silhouette trim


def build_solid(frame: SupportFrame, points: np.ndarray, heights: np.ndarray, mask: np.ndarray,
                fx: float, fy: float, cx: float, cy: float, *, top_quantile: float = 0.97,
                basins: bool = True, silhouette_trim: bool = True) -> tuple[np.ndarray, SolidStats]:
    """(nx, ny, nz) bool occupancy: column tops, raised through basins inside the silhouette
    cone, minus the silhouette-free voxels (``silhouette_trim``: the table seen under an
    overhang such as a saucepan's handle), then the components of meaningful size."""
    levels = column_tops(frame, points, heights, top_quantile)
    free = silhouette_free(frame, mask, fx, fy, cx, cy)
    seen = levels
    if basins:
        levels = raise_within(levels, np.minimum(fill_basins(levels), frame.shape[2]), ~free)
    k = np.arange(frame.shape[2])[None, None, :]
    below = k < levels[..., None]
    occ = below & ~free if silhouette_trim else below
    occ = largest_components(occ)
    stats = SolidStats(n_voxels=int(occ.sum()), n_columns=int(occ.any(axis=2).sum()),
                       basin_voxels=int((levels - seen).sum()), trimmed_voxels=int((below & free).sum())
                       if silhouette_trim else 0)
    return occ, stats
