"""3D parts as sets of support-plane columns.

CoACD cuts along axis planes, horizontal ones included: a knife lying flat (a blade one
voxel thick, a thicker handle on the same base) comes back as layers, a base slab under
everything plus the handle's upper half, and assigning pixels to hulls then gives a
handle's top face to one part and its sides to another. For an object resting on a table
the parts worth naming are what stands on which part of the table, so:

1. each occupied column goes to the CoACD hull that holds its top voxel's centre (or is
   nearest to it, by the largest face-plane distance);
2. equal labels form 4-connected groups; a group under ``min_cells`` columns is absorbed
   into the neighbour it shares the longest border with;
3. adjacent groups whose union is convex enough (:mod:`.voxel_convexity`) are merged,
   fullest union first (undoes CoACD halving a convex body, e.g. a mug through the
   handle's root);
4. each point takes the group of the column it stands in.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage
from scipy.spatial import ConvexHull, QhullError

from .support_lattice import SupportFrame
from .voxel_convexity import VoxelJudge

_CROSS = ndimage.generate_binary_structure(2, 1)


def column_extent(occ: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(occupied (nx, ny) bool, top (nx, ny): highest solid k, bottom (nx, ny): lowest; -1 empty)."""
    has = occ.any(axis=2)
    nz = occ.shape[2]
    top = np.where(has, nz - 1 - np.argmax(occ[:, :, ::-1], axis=2), -1)
    bottom = np.where(has, np.argmax(occ, axis=2), -1)
    return has, top, bottom


def label_columns(occ: np.ndarray, hulls: list[np.ndarray]) -> np.ndarray:
    """(nx, ny) int: the hull holding (or nearest to) each column's top voxel centre; -1 empty."""
    has, top, _ = column_extent(occ)
    i, j = np.nonzero(has)
    c = np.stack([i + 0.5, j + 0.5, top[i, j] + 0.5], axis=1)
    dist = np.full((len(c), len(hulls)), np.inf)
    for k, h in enumerate(hulls):
        try:
            eq = ConvexHull(h).equations
        except (QhullError, ValueError):
            continue
        dist[:, k] = (c @ eq[:, :3].T + eq[:, 3]).max(axis=1)
    labels = np.full(has.shape, -1, np.int64)
    labels[i, j] = np.argmin(dist, axis=1)
    return labels


def _renumber(groups: np.ndarray) -> np.ndarray:
    out = np.full(groups.shape, -1, np.int64)
    for n, g in enumerate(np.unique(groups[groups >= 0])):
        out[groups == g] = n
    return out


def _border(a: np.ndarray, b: np.ndarray) -> int:
    """Number of 4-neighbour cell pairs between the cell sets ``a`` and ``b``."""
    return int((a[:-1] & b[1:]).sum() + (b[:-1] & a[1:]).sum()
               + (a[:, :-1] & b[:, 1:]).sum() + (b[:, :-1] & a[:, 1:]).sum())


def regroup(labels: np.ndarray, min_cells: int) -> np.ndarray:
    """4-connected groups of equal labels, numbered 0..G-1; groups under ``min_cells`` are
    absorbed into the neighbour group they share the longest border with (an isolated one
    is left out: -1)."""
    out = np.full(labels.shape, -1, np.int64)
    g = 0
    for k in np.unique(labels[labels >= 0]):
        lab, n = ndimage.label(labels == k, structure=_CROSS)
        for c in range(1, n + 1):
            out[lab == c] = g
            g += 1
    while True:
        ids, sizes = np.unique(out[out >= 0], return_counts=True)
        if len(ids) <= 1 or sizes.min() >= min_cells:
            break
        s = ids[np.argmin(sizes)]
        mine = out == s
        best, best_n = -2, 0  # -2: touches no other group
        for o in ids:
            n = _border(mine, out == o) if o != s else 0
            if n > best_n:
                best, best_n = o, n
        out[mine] = best
    out[out == -2] = -1
    return _renumber(out)


def group_vertices(occ: np.ndarray, cells: np.ndarray) -> np.ndarray:
    """Hull vertices (lattice coordinates) of the voxel columns of the cells ``cells``
    (nx, ny) bool, each column a box from its lowest to its highest solid voxel."""
    has, top, bottom = column_extent(occ)
    i, j = np.nonzero(cells & has)
    lo, hi = bottom[i, j].astype(float), top[i, j] + 1.0
    pts = np.concatenate([np.stack([i + di, j + dj, z], axis=1)
                          for di in (0, 1) for dj in (0, 1) for z in (lo, hi)]).astype(float)
    try:
        return pts[ConvexHull(pts).vertices]
    except (QhullError, ValueError):
        return pts


def merge_groups(occ: np.ndarray, groups: np.ndarray, judge: VoxelJudge, min_fill: float,
                 max_depth: float) -> tuple[np.ndarray, int]:
    """Greedily merge the adjacent pair of groups whose union is convex enough and fullest,
    until no pair is. Returns (groups renumbered, number of merges)."""
    groups = groups.copy()
    merges = 0
    while True:
        ids = [int(g) for g in np.unique(groups[groups >= 0])]
        if len(ids) < 2:
            break
        verts = {g: group_vertices(occ, groups == g) for g in ids}
        best = None
        for n, a in enumerate(ids):
            near = ndimage.binary_dilation(groups == a, structure=_CROSS)
            for b in ids[n + 1:]:
                if not (near & (groups == b)).any():
                    continue
                ok, fill, _ = judge.convex_enough(np.concatenate([verts[a], verts[b]]), min_fill, max_depth)
                if ok and (best is None or fill > best[0]):
                    best = (fill, a, b)
        if best is None:
            break
        groups[groups == best[2]] = best[1]
        merges += 1
    return _renumber(groups), merges


def point_groups(frame: SupportFrame, groups: np.ndarray, points: np.ndarray) -> np.ndarray:
    """The group of the column each camera-frame point stands in (the nearest labelled column
    for points over empty or off-lattice cells)."""
    q = frame.to_lattice(points)
    nx, ny = groups.shape
    i = np.clip(np.floor(q[:, 0]).astype(np.int64), 0, nx - 1)
    j = np.clip(np.floor(q[:, 1]).astype(np.int64), 0, ny - 1)
    empty = groups < 0
    if empty.all():
        return np.zeros(len(points), np.int64)
    if empty.any():
        _, (ii, jj) = ndimage.distance_transform_edt(empty, return_indices=True)
        groups = groups[ii, jj]
    return groups[i, j]
