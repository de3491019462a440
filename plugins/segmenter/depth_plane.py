"""segmenter=depth_plane: weight-free default. Removes the support plane (RANSAC on depth),
keeps the colour/depth-coherent regions holding the in-points and the regions that continue
them (same colour, or another colour joined without a depth edge), refines the edges on colour."""
from __future__ import annotations

from typing import Any, ClassVar

from shapegrasp.artifacts import ObjectMask, Observation, SupportPlane
from shapegrasp.perception.depth_plane_settings import DepthPlaneSettings
from shapegrasp.perception.depth_segment import segment_by_depth_plane
from shapegrasp.perception.given_mask import given_mask
from shapegrasp.registry import register
from shapegrasp.stage_kinds import Segmenter


@register("depth_plane")
class DepthPlaneSegmenter(Segmenter):
    """Support-plane removal + the regions holding the in-points, grown over their neighbours:
    same-colour regions without a depth step, and regions of any colour that continue the
    object's surface: a seam without a depth edge that spreads along the table over at least
    ``min_seam_ratio`` of the thinner side's thickness, tops within ``depth_step_m`` (the rule
    and why: :func:`shapegrasp.perception.seams.grow_object`). With no valid depth it falls
    back to colour-only region growing and says so in the mask notes. A mask given with the
    observation (scene.mask or a simulator) is used as is when ``use_given_mask`` is true.

    When it segments, it has fitted the support plane on the whole frame and passes it on
    (``support_plane``), so the point cloud stage does not fit it again."""

    outputs: ClassVar[dict[str, type]] = {"mask": ObjectMask, "support_plane": SupportPlane}

    class Params(DepthPlaneSettings):
        # each parameter and its default: the library's settings class (a subclass with no field of
        # its own, so the schema keeps its title)
        pass

    params: Params

    def run(self, observation: Observation) -> dict[str, Any]:
        p = self.params
        if p.use_given_mask and observation.given_mask is not None:
            mask = given_mask(observation, radius=p.seed_radius_px, min_area_px=p.min_area_px)
            return {"mask": mask, "support_plane": SupportPlane.left_to_point_cloud(
                "the given mask was used, so the segmenter did not fit the plane")}
        res = segment_by_depth_plane(observation.rgb, observation.depth, observation.intrinsics,
                                     list(observation.in_points), p, seed=self.context.seed)
        plane = res.plane
        support = SupportPlane(coefficients=plane.as_list() if plane is not None else None,
                               inlier_fraction=round(plane.inlier_fraction, 4) if plane is not None else None,
                               fitted_by="segmenter depth_plane (RANSAC planes, the one under the in-points)")
        return {"mask": ObjectMask(mask=res.mask, method=res.method, notes=res.notes), "support_plane": support}
