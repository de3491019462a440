"""The scene as the camera observed it, for scoring 6-DoF grasps: every valid depth pixel as a
point (camera frame), thinned to one point per voxel, each labelled by what it is.

Labels: ``k >= 0`` a point of the object inside graph node ``k`` (its first outline holding
the pixel), ``OBJECT`` an object point in no node's outline, ``NEIGHBOUR`` anything else
standing at least ``table_band_m`` above the support plane (other objects on the table); the
depth outside the object lower than that (the table, the floor beyond it) is left out: the table
is checked as the support plane, not as points. The
object's own points come from the point cloud stage; the rest from the depth image outside
the object's mask, grown by ``edge_margin_px`` (depth smears at an object's edge). Nothing
comes from a simulator's ground truth. A scipy KD-tree over the points answers "what lies
near this grasp".
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..artifacts import ObjectMask, ObjectPoints, Observation, ShapeGraph
from ..shapes.metric import SupportFrame
from ..shapes.raster import polygon_mask

OBJECT, NEIGHBOUR = -1, -2


@dataclass
class SceneCloud:
    """Observed points (N, 3, camera frame), their labels (N,) and heights above the plane (N,)."""

    points: np.ndarray
    labels: np.ndarray
    heights: np.ndarray
    frame: SupportFrame
    tree: Any  # scipy.spatial.cKDTree over ``points``

    def near(self, centre: np.ndarray, radius: float) -> np.ndarray:
        """Indices of the points within ``radius`` of ``centre``."""
        return np.asarray(self.tree.query_ball_point(np.asarray(centre, dtype=np.float64), radius), dtype=np.int64)


def _thin(points: np.ndarray, labels: np.ndarray, voxel: float) -> tuple[np.ndarray, np.ndarray]:
    """One point per ``voxel`` cube and label (object points are not merged with their neighbours')."""
    if voxel <= 0 or len(points) == 0:
        return points, labels
    keys = np.concatenate([np.floor(points / voxel).astype(np.int64), labels[:, None].astype(np.int64)], axis=1)
    _, first = np.unique(keys, axis=0, return_index=True)
    first.sort()
    return points[first], labels[first]


def observed_scene(observation: Observation, object_points: ObjectPoints, mask: ObjectMask | None,
                   graph: ShapeGraph, frame: SupportFrame, *, voxel_m: float = 0.004, edge_margin_px: int = 4,
                   table_band_m: float = 0.008) -> SceneCloud:
    """The labelled, thinned scene cloud (see the module docstring)."""
    import cv2
    from scipy.spatial import cKDTree

    h, w = observation.height, observation.width
    node_of = np.full((h, w), OBJECT, np.int32)
    for i in range(len(graph.nodes) - 1, -1, -1):  # the first node's outline wins where outlines overlap
        node_of[polygon_mask(graph.nodes[i].polygon_px, h, w)] = i
    obj_pts, obj_pix = object_points.valid()
    obj_pix = np.asarray(obj_pix, dtype=np.int64)
    inside = (obj_pix[:, 0] >= 0) & (obj_pix[:, 0] < w) & (obj_pix[:, 1] >= 0) & (obj_pix[:, 1] < h)
    obj_lab = np.full(len(obj_pts), OBJECT, np.int32)
    obj_lab[inside] = node_of[obj_pix[inside, 1], obj_pix[inside, 0]]
    region = np.zeros((h, w), bool)
    region[obj_pix[inside, 1], obj_pix[inside, 0]] = True
    if mask is not None and mask.mask.shape == (h, w):
        region |= np.asarray(mask.mask, bool)
    k = 2 * int(edge_margin_px) + 1
    grown = cv2.dilate(region.astype(np.uint8), np.ones((k, k), np.uint8)) > 0
    depth = np.asarray(observation.depth, dtype=np.float64)
    with np.errstate(invalid="ignore"):
        valid = np.isfinite(depth) & (depth > 0)
        if observation.confidence is not None and observation.confidence_threshold is not None:
            valid &= np.asarray(observation.confidence) >= observation.confidence_threshold
    v, u = np.nonzero(valid & ~grown)
    rest = observation.intrinsics.deproject(u, v, depth[v, u])
    points = np.concatenate([obj_pts, rest]) if len(rest) else obj_pts
    labels = np.concatenate([obj_lab, np.full(len(rest), NEIGHBOUR, np.int32)])
    points, labels = _thin(points, labels, voxel_m)
    heights = frame.heights(points)
    keep = (labels != NEIGHBOUR) | (heights >= table_band_m)  # the table is the plane, not points
    points, labels, heights = points[keep], labels[keep], heights[keep]
    return SceneCloud(points=points, labels=labels, heights=heights, frame=frame, tree=cKDTree(points))
