"""3D convex decomposition: the object's solid on the support plane, built from one view
(top-down or oblique), split by CoACD, each part mapped back to the image region where it is seen."""
from __future__ import annotations

from shapegrasp.artifacts import Decomposition, ObjectMask, ObjectPoints, Observation
from shapegrasp.decomposition.point_decomposition import PointDecompositionSettings, decompose_points
from shapegrasp.picture_parts import decomposition_picture, write_picture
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

    Params = PointDecompositionSettings  # each parameter and its default: the library's settings class
    params: PointDecompositionSettings

    last_timings: dict[str, float]  # seconds per step of the last run (read by the benchmark)

    def run(self, observation: Observation, mask: ObjectMask, object_points: ObjectPoints) -> Decomposition:
        p = self.params
        folder = self.context.cache_dir / "decomposition" if p.cache else None
        points, pixels = object_points.valid()
        result, self.last_timings = decompose_points(
            mask.for_image(observation.width, observation.height), points, pixels, object_points.support_plane,
            observation.intrinsics, p, folder)
        if result.available:
            path = self.picture_path("parts_3d.png")  # labelled "3D part i": the run names the nodes later
            if path is not None:
                write_picture(path, decomposition_picture(observation, result))
        return result
