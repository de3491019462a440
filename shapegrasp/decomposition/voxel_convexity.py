"""How convex a set of solid voxels is, judged on the voxel solid itself.

For a vertex set V with convex hull H, against one occupancy grid:

* *fill*: solid voxels with their centre in H / all voxels with their centre in H;
* *depth*: the largest distance (Euclidean, in voxels) from an empty voxel in H to the
  solid, divided by the object's longest extent in voxels: the scale CoACD's concavity
  threshold is read at, since its mesh is normalised by that extent.

V is *convex enough* when fill >= ``min_fill`` and depth <= ``max_depth``. Applied to the
whole solid this is the gate that skips CoACD (a box on a table is one part whatever the
staircase of its voxel edges); applied to the union of two parts it is the merge test.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage
from scipy.spatial import ConvexHull, QhullError


class VoxelJudge:
    """Fill and gap depth of any convex hull (lattice coordinates) against ``occ``."""

    def __init__(self, occ: np.ndarray, extent: float) -> None:
        self.occ = np.asarray(occ, bool)
        self.extent = max(float(extent), 1e-9)
        self.centres = np.stack(np.meshgrid(*[np.arange(n) + 0.5 for n in self.occ.shape], indexing="ij"), -1)
        self.dist = ndimage.distance_transform_edt(~self.occ)  # voxels to the solid

    def measure(self, vertices: np.ndarray) -> tuple[float, float]:
        """(fill, depth) of the convex hull of ``vertices``; (1, 0) for a flat or empty hull."""
        vertices = np.asarray(vertices, dtype=np.float64)
        try:
            eq = ConvexHull(vertices).equations
        except (QhullError, ValueError):
            return 1.0, 0.0
        lo = np.maximum(np.floor(vertices.min(axis=0)).astype(int), 0)
        hi = np.minimum(np.ceil(vertices.max(axis=0)).astype(int), self.occ.shape)
        box = tuple(slice(a, b) for a, b in zip(lo, hi))
        centres = self.centres[box].reshape(-1, 3)
        if not len(centres):
            return 1.0, 0.0
        inside = (centres @ eq[:, :3].T + eq[:, 3]).max(axis=1) <= 1e-9
        n_in = int(inside.sum())
        if n_in == 0:
            return 1.0, 0.0
        solid = self.occ[box].reshape(-1)
        gap = inside & ~solid
        fill = float((inside & solid).sum()) / n_in
        depth = float(self.dist[box].reshape(-1)[gap].max()) / self.extent if gap.any() else 0.0
        return fill, depth

    def convex_enough(self, vertices: np.ndarray, min_fill: float, max_depth: float) -> tuple[bool, float, float]:
        """(convex enough, fill, depth)."""
        fill, depth = self.measure(vertices)
        return fill >= min_fill and depth <= max_depth, fill, depth
