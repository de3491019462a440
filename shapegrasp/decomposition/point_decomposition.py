"""C3D: the object's solid on the support plane from one view, split into convex parts, each
part given the image region where the camera sees it. Holds for views from straight down
to about 30 degrees above the table.

1. Depth completion inside the mask from the farther surface (:mod:`.depth_completion`).
2. A voxel lattice on the support plane along the footprint's axes (:mod:`.support_lattice`).
3. The solid: high-quantile column tops, basins filled inside the silhouette cone,
   voxels outside the cone trimmed (:mod:`.column_solid`), made well-composed and meshed
   as a closed 2-manifold (:mod:`.voxel_mesh`).
4. The convexity gate (:mod:`.voxel_convexity`): a solid convex enough is one part, and
   CoACD does not run. Otherwise CoACD down the threshold schedule.
5. Parts are support-plane column sets, greedily merged while their union stays convex
   (:mod:`.column_parts`); each pixel goes to the part of the column its point stands in
   (``part_outline``), polygons clipped to the mask (:mod:`.visible_parts`).

Its settings are :class:`PointDecompositionSettings` (the ``coacd_3d`` decomposer plugin's
``Params``).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field
from scipy.spatial import ConvexHull

from ..artifacts import CameraIntrinsics, Decomposition
from .cached_coacd import CachedCoacd
from .column_parts import group_vertices, label_columns, merge_groups, point_groups, regroup
from .column_solid import SolidStats, build_solid
from .depth_completion import completed_points
from .mask_polygon import mask_to_polygon
from .part_polygons import Candidate, image_polygon
from .settings import CoacdSearchParams
from .support_lattice import SupportFrame, build_lattice
from .threshold_search import search_threshold
from .visible_parts import labelled_polygons, subsample_grid, visible_polygons
from .voxel_convexity import VoxelJudge
from .voxel_mesh import boundary_mesh, make_well_composed


class PointDecompositionSettings(CoacdSearchParams):
    """The 3D decomposition's settings: a coarser search schedule than the 2D branch's, and
    the completion, lattice, solid, convexity gate and part outline of the module docstring."""

    gamma_start: float = Field(0.2, gt=0, le=1, description="first CoACD concavity threshold tried")
    gamma_step: float = Field(0.05, gt=0, description=(
        "how much gamma is lowered per try (coarse: a split convex body is merged back by the voxel "
        "test, not by a finer schedule)"))
    gamma_floor: float = Field(0.05, gt=0, le=1, description=(
        "lowest gamma tried; below 0.05 CoACD cuts the voxel solid's noise (the 2D branch keeps 0.01)"))
    resolution: int = Field(1000, ge=100, description="CoACD surface samples for the concavity metric")
    depth_completion: Literal["far", "none"] = Field("far", description=(
        "far: each mask pixel without valid depth takes the farthest valid depth around it (dropout, "
        "occlusion bands, distrusted depth belong to the farther surface); none: measured points only"))
    lattice_axes: Literal["auto", "area", "rect", "pca"] = Field("auto", description=(
        "lattice x/y on the support plane: rect = the footprint's minimum-area rectangle, area = principal "
        "axes of the footprint area, pca = of all points, auto = rect when the footprint fills rect_fill "
        "of that rectangle, else area"))
    rect_fill: float = Field(0.85, gt=0, le=1, description=(
        "lattice_axes=auto takes the rectangle when the footprint covers at least this share of it"))
    voxel_size_m: float = Field(0.0, ge=0, description=(
        "voxel edge in metres; 0 = the footprint's longer side / grid_cells (at least min_voxel_m)"))
    grid_cells: int = Field(32, ge=4, description="cells along the footprint's longer side when voxel_size_m is 0")
    min_voxel_m: float = Field(0.0015, ge=0, description="smallest automatic voxel edge, m (depth noise scale)")
    max_grid_cells: int = Field(160, ge=8, description="the voxel is coarsened so no side has more cells")
    top_quantile: float = Field(0.97, gt=0, le=1, description=(
        "a column's top is this quantile of its points' heights (a cell seen only through a wall "
        "would sit below the top at a lower one)"))
    fill_basins: bool = Field(True, description=(
        "fill cavities of the top map enclosed by a rim (a cup's inside, dropout pits) up to the rim, "
        "only while the voxels stay inside the silhouette cone (a through-hole stays open)"))
    silhouette_trim: bool = Field(True, description=(
        "remove voxels that project outside the mask (e.g. under an overhanging handle)"))
    convexity_gate: bool = Field(True, description=(
        "a solid that is convex enough (convex_fill, convex_depth) is one part and CoACD does not run"))
    convex_fill: float = Field(0.92, gt=0, le=1, description=(
        "convex enough: at least this share of the hull's voxels is solid (the gate and the part merge)"))
    convex_depth: float = Field(0.06, ge=0, le=1, description=(
        "convex enough: no empty hull voxel farther from the solid than this fraction of the object's "
        "longest extent (the scale of gamma)"))
    merge_parts: bool = Field(True, description=(
        "greedily merge adjacent parts whose union is convex enough (undoes CoACD halving a convex body)"))
    min_group_fraction: float = Field(0.02, ge=0, lt=1, description=(
        "a part's connected column set smaller than this share of the columns joins its longest-bordering "
        "neighbour"))
    min_points: int = Field(50, ge=4, description="fewer valid object points than this: 3D unavailable")
    part_outline: Literal["columns", "visible", "projected"] = Field("columns", description=(
        "columns: a part's image polygon is the hull of the pixels whose points stand in its columns; "
        "visible: of the pixels whose points lie in its 3D hull; projected: its 3D hull projected through "
        "the intrinsics (a part under another then also covers the one on top)"))
    max_assign_points: int = Field(20000, ge=100, description=(
        "object points (on a regular pixel lattice) used to find which part each pixel sees"))


@dataclass
class VoxelSolid:
    """The 3D branch's solid: lattice frame, occupancy, its closed boundary mesh (lattice
    units), and the (completed) points it was built from."""

    frame: SupportFrame
    occ: np.ndarray  # (nx, ny, nz) bool, well-composed
    vertices: np.ndarray
    faces: np.ndarray
    points: np.ndarray  # (N, 3) camera frame: measured + completed
    pixels: np.ndarray  # (N, 2) int64 (u, v)
    stats: SolidStats


def voxel_solid(mask: np.ndarray, points: np.ndarray, pixels: np.ndarray, plane: list[float] | None,
                intrinsics: CameraIntrinsics, p: PointDecompositionSettings) -> VoxelSolid | str:
    """Steps 1-3 of the module docstring; a string says why no solid could be built."""
    fx, fy, cx, cy = intrinsics.fx, intrinsics.fy, intrinsics.cx, intrinsics.cy
    pixels = np.asarray(pixels).astype(np.int64)
    if p.depth_completion == "far":
        points, pixels, _ = completed_points(points, pixels, mask, fx, fy, cx, cy)
        if len(points) < p.min_points:
            return f"only {len(points)} of the valid 3D points lie inside the mask (need {p.min_points})"
    frame, heights = build_lattice(points, plane, axes=p.lattice_axes, rect_fill=p.rect_fill,
                                   grid_cells=p.grid_cells, voxel_m=p.voxel_size_m, min_voxel_m=p.min_voxel_m,
                                   max_cells=p.max_grid_cells)
    occ, stats = build_solid(frame, points, heights, mask, fx, fy, cx, cy, top_quantile=p.top_quantile,
                             basins=p.fill_basins, silhouette_trim=p.silhouette_trim)
    occ = make_well_composed(occ)
    verts, faces = boundary_mesh(occ)
    if not len(faces):
        return "the object's points give no solid above the support plane"
    return VoxelSolid(frame, occ, verts, faces, points, pixels, stats)


def _unavailable(why: str) -> tuple[Decomposition, dict[str, float]]:
    return Decomposition(source="3d", available=False, reason=why), {}


def decompose_points(mask: np.ndarray, points: np.ndarray, pixels: np.ndarray, plane: list[float] | None,
                     intrinsics: CameraIntrinsics, p: PointDecompositionSettings, cache_dir: Path | None
                     ) -> tuple[Decomposition, dict[str, float]]:
    """Mask + valid object points -> the 3D decomposition and seconds per step (module
    docstring). Too few points gives ``available=False`` with the reason instead of an error."""
    if len(points) < p.min_points:
        return _unavailable("no valid depth on the object" if len(points) == 0 else
                            f"only {len(points)} valid 3D points on the object (need {p.min_points})")
    t0 = time.perf_counter()
    shape = mask_to_polygon(mask, p.simplify_px, p.min_hole_fraction)  # the outline parts are clipped to
    solid = voxel_solid(mask, points, pixels, plane, intrinsics, p)
    if isinstance(solid, str):
        return _unavailable(solid)
    frame, occ, verts, faces, points, pixels = (solid.frame, solid.occ, solid.vertices, solid.faces,
                                                solid.points, solid.pixels)
    unit = float(np.max(verts.max(axis=0) - verts.min(axis=0)))
    judge = VoxelJudge(occ, unit)
    convex, fill, depth = judge.convex_enough(verts, p.convex_fill, p.convex_depth)
    t1 = time.perf_counter()
    coacd_fn = CachedCoacd(verts / unit, faces, p.coacd_options(), cache_dir)
    timing = {"mesh_s": t1 - t0, "coacd_s": 0.0, "projection_s": 0.0}
    sub, stride = subsample_grid(pixels, p.max_assign_points)
    sub_pts, sub_pix = points[sub], pixels[sub]
    min_cells = max(2, math.ceil(p.min_group_fraction * int(occ.any(axis=2).sum())))

    def parts_of(hulls: list[np.ndarray]) -> tuple[list[Candidate], int, int]:
        """CoACD hulls (lattice units) -> column groups -> merged -> image parts."""
        ta = time.perf_counter()
        groups = regroup(label_columns(occ, hulls), min_cells)
        n_merged = 0
        if p.merge_parts:
            groups, n_merged = merge_groups(occ, groups, judge, p.convex_fill, p.convex_depth)
        n_groups = int(groups.max()) + 1
        hulls_m = [frame.to_camera(group_vertices(occ, groups == g)) for g in range(n_groups)]
        if p.part_outline == "columns":
            polys = labelled_polygons(point_groups(frame, groups, sub_pts), n_groups, sub_pix, shape, stride)
        elif p.part_outline == "visible":
            polys = visible_polygons(hulls_m, sub_pts, sub_pix, shape, stride)
        else:
            polys = [image_polygon(intrinsics.project(c[c[:, 2] > 1e-6]), shape) for c in hulls_m]
        timing["projection_s"] += time.perf_counter() - ta
        return [Candidate(poly, cam) for poly, cam in zip(polys, hulls_m) if poly is not None], n_groups, n_merged

    def decompose(gamma: float):
        ta = time.perf_counter()
        hulls, hit = coacd_fn(gamma)
        timing["coacd_s"] += time.perf_counter() - ta
        cands, n_groups, n_merged = parts_of([h * unit for h in hulls])
        merged = f" after {n_merged} merge{'s' * (n_merged != 1)}" if n_merged else ""
        return cands, len(hulls), hit, f"{len(hulls)} CoACD parts -> {n_groups} column groups{merged}"

    def gate():
        if not (p.convexity_gate and convex):
            return None
        cands, _, _ = parts_of([verts[ConvexHull(verts).vertices]])
        return cands, (f"convexity gate: the solid fills {fill:.0%} of its hull, deepest gap {depth:.3f} of its "
                       f"extent (convex_fill={p.convex_fill:g}, convex_depth={p.convex_depth:g})")

    out = search_threshold(decompose, object_area=shape.area, shape=shape, gate=gate, **p.search_kwargs())
    words = f"solid of {int(occ.sum())} voxels of {frame.voxel * 1000:.1f} mm ({solid.stats.basin_voxels} basin-filled)"
    if out.gamma is not None:
        words += f", {fill:.0%} of its hull, deepest gap {depth:.3f} of its extent"
    notes = [words] + frame.notes
    return Decomposition(source="3d", parts=out.parts, gamma=out.gamma, trials=out.trials,
                         reason=out.reason + "; " + "; ".join(notes), cached=out.cached), timing
