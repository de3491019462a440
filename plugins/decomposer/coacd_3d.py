"""3D convex decomposition: the object's solid on the support plane, built from one view
(top-down or oblique), split by CoACD, each part mapped back to the image region where it is seen."""
from __future__ import annotations

from typing import Literal

from pydantic import Field

from shapegrasp.artifacts import Decomposition, ObjectMask, ObjectPoints, Observation
from shapegrasp.decomposition.pictures import write_parts_picture
from shapegrasp.decomposition.point_decomposition import decompose_points
from shapegrasp.decomposition.settings import CoacdSearchParams
from shapegrasp.registry import register
from shapegrasp.stage_kinds import Decomposer3D


@register("coacd_3d")
class Coacd3D(Decomposer3D):
    """C3D: complete the mask's missing depth from the farther surface, lay a voxel lattice
    on the support plane (camera axis when there is none) along the footprint's axes, build
    the solid from the column tops with basins filled inside the silhouette cone, and mesh it
    as a closed 2-manifold. A solid already convex enough is one part with no CoACD run (the
    convexity gate); otherwise CoACD runs down a coarse threshold schedule, its parts become
    sets of support-plane columns merged while their union stays convex, and each part gets
    the pixels whose points stand in its columns (``part_outline``), clipped to the mask;
    ``vertices_m`` keeps its 3D hull. Too few valid points gives ``available=False`` with the
    reason (:func:`shapegrasp.decomposition.point_decomposition.decompose_points`). Writes parts_3d.png."""

    class Params(CoacdSearchParams):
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

    last_timings: dict[str, float]  # seconds per step of the last run (read by the benchmark)

    def run(self, observation: Observation, mask: ObjectMask, object_points: ObjectPoints) -> Decomposition:
        p = self.params
        folder = self.context.cache_dir / "decomposition" if p.cache else None
        points, pixels = object_points.valid()
        result, self.last_timings = decompose_points(
            mask.for_image(observation.width, observation.height), points, pixels, object_points.support_plane,
            observation.intrinsics, p, folder)
        if result.available:
            gamma = "convexity gate" if result.gamma is None else f"gamma {result.gamma:g}"
            write_parts_picture(self.picture_path("parts_3d.png"), observation.rgb, result.parts,
                                f"3D: {result.n_parts} parts, {gamma}")
        return result
