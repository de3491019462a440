"""segmenter=depth_plane: weight-free default. Removes the support plane (RANSAC on depth),
keeps the colour/depth-coherent regions holding the in-points and the regions that continue
them (same colour, or another colour joined without a depth edge), refines the edges on colour."""
from __future__ import annotations

from typing import Any, ClassVar

from pydantic import Field

from shapegrasp.artifacts import ObjectMask, Observation, SupportPlane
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

    class Params(Segmenter.Params):
        use_given_mask: bool = Field(True, description="use the observation's given mask (method 'given') "
                                     "instead of segmenting")
        plane_threshold_m: float = Field(0.008, gt=0, description="RANSAC inlier distance to the support plane, m")
        min_plane_fraction: float = Field(0.3, ge=0, le=1, description="least share of valid pixels on the "
                                          "plane for it to count as the support surface")
        min_height_m: float = Field(0.01, ge=0, description="pixels higher than this above the plane are object candidates")
        depth_step_m: float = Field(0.015, gt=0, description="height jump between neighbours that separates surfaces, m")
        colour_tol: float = Field(10.0, gt=0, description="colour difference that separates regions "
                                  "(lightness x colour_l_weight, chromaticity x 150)")
        colour_l_weight: float = Field(0.5, ge=0, description="weight of lightness in colour differences "
                                       "(<1 tolerates shading)")
        join_other_colours: bool = Field(True, description="also keep regions of another colour that continue the "
                                         "object's surface without a depth edge (a drill's black grip between "
                                         "its orange body and battery)")
        min_seam_ratio: float = Field(0.6, ge=0, description="a region of another colour joins when its seam "
                                      "with the object, without a depth edge, spreads along the table over at "
                                      "least this share of the thinner side's thickness (largest inscribed "
                                      "circle), and both stand about as high (tops within depth_step_m); "
                                      "objects touching at a corner or along an edge stay out")
        edge_band_px: int = Field(4, ge=1, description="regions this close across the edge band between them touch")
        flat_max_plane_share: float = Field(0.5, gt=0, le=1, description="an in-point on the plane (a flat "
                                            "object: a blade, a sheet) takes its colour region, unless that "
                                            "reaches the image border or holds more than this share of the "
                                            "plane's pixels (then it is the table)")
        small_segment_px: int = Field(12, ge=0, description="regions with at most this many core pixels are specks")
        max_hole_px: int = Field(40, ge=0, description="enclosed holes up to this area are always filled")
        seed_radius_px: int = Field(6, ge=0, description="an in-point off every region snaps to one within this radius")
        grow_invalid_iters: int = Field(4, ge=0, description="px the mask may grow over edges / no-depth pixels "
                                        "coloured like the object")
        min_valid_depth_fraction: float = Field(0.05, ge=0, le=1, description="below this share of valid depth "
                                                "pixels, segment on colour only")
        min_area_px: int = Field(50, ge=1, description="a smaller mask is an error")
        max_area_fraction: float = Field(0.6, gt=0, le=1, description="a mask covering more of the image is an "
                                         "error (leaked into the background)")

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
                               fitted_by="segmenter depth_plane (RANSAC on the whole frame)")
        return {"mask": ObjectMask(mask=res.mask, method=res.method, notes=res.notes), "support_plane": support}
