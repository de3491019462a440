"""Grasp planner `centroid_pca`: top-down grasp at the part's centre, closing across its principal axis
(Paper Sec. III-D, SPEC step 9; the geometry: :mod:`shapegrasp.grasping.top_down`)."""
from __future__ import annotations

from pydantic import Field

from shapegrasp.artifacts import GraspPose, ObjectMask, ObjectPoints, Observation, PartReasoning, ShapeGraph
from shapegrasp.grasping.top_down import plan_top_down_grasp
from shapegrasp.registry import register
from shapegrasp.stage_kinds import GraspPlanner

@register("centroid_pca")
class CentroidPCAPlanner(GraspPlanner):
    """Top-down grasp on the highest-scoring node, from the node's own 3D points.

    Position: the median of the part's points in the support plane (over the points within
    ``top_band_cm`` of the part's top, so the sides a slanted camera sees do not pull it
    aside), lifted to the part's top height (the ``top_quantile`` of the points' heights
    above the plane): the grasp centre sits on the top surface, and the executor decides
    how far below it to close. Without a support plane the image plane stands in for it
    (approach along the optical axis). Axis: the principal component of all the part's
    points projected on the plane; the gripper's x axis (closing) runs across it, its z axis
    (approach) into the table, y = z x x. Opening = robust part width across the axis +
    ``robot.grasp_margin_cm``. A part wider than ``robot.gripper_max_width_cm`` is not
    feasible; with ``fallback_to_next`` the next node of the ranking is tried, and every
    node passed over is listed in ``tried`` with its reason.

    Hand fit (``fit_hand``): the fingers of the open hand come down beside the part and close
    on whatever object material lies between them, so the grasp is fitted to the whole object
    (its points and, with ``use_all_pixels``, its pixels without depth): centred on all the
    material the pads close on (a round body cut into slices is gripped round the whole body;
    a second handle a finger would land on is held too), slid along the part or turned when
    a pad would come down on material higher than the fingertips reach (``finger_reach_cm``)
    or press on another part, with the thumb's side chosen (the two fingers' pads have a gap
    between them a narrow piece can pass through; the closing axis x points from the two
    fingers towards the thumb); on a part longer than the pads' footprint the footprint stays
    ``pad_end_margin_cm`` inside it, as near the object's centre of mass as that allows. A node
    no closing direction fits is not feasible (see ``tried``). The opening is then the held
    span + the margin. See :mod:`shapegrasp.grasping.hand_fit`.

    Missing depth (stereo holes on glossy, metal, glass parts): with ``use_all_pixels`` and a
    support plane, the in-plane samples are ALL the part's object pixels (node outline x
    object mask; without a mask, the outline's object points plus its pixels without
    depth), not only those with depth: a pixel with a valid point contributes that point,
    one without gets the height of the nearest measured pixel of the part and the point
    where its camera ray meets the support plane lifted to that height. The top height
    still comes from the valid points, and a part needs ``min_points`` of them.
    """

    inputs = {**GraspPlanner.inputs, "mask": ObjectMask}
    optional_inputs = frozenset({"mask"})

    class Params(GraspPlanner.Params):
        fallback_to_next: bool = Field(True, description=(
            "when the best node cannot be grasped (too wide, no 3D points), try the next in the ranking"))
        min_points: int = Field(10, ge=1, description="fewest valid 3D points a node needs to be grasped")
        top_quantile: float = Field(0.9, gt=0, le=1.0, description=(
            "quantile of the part's point heights above the plane taken as its top surface"))
        top_band_cm: float = Field(1.5, ge=0, description=(
            "points this close below the top (cm) give the in-plane centre; 0 = use all points"))
        extent_trim: float = Field(0.02, ge=0, lt=0.5, description=(
            "quantile trimmed at each end when measuring the part's width across its axis"))
        max_alternatives: int = Field(2, ge=0, le=10, description=(
            "also plan feasible grasps on this many next nodes of the ranking (GraspPose.alternatives), "
            "for an executor that retries after a failed lift (executor.retries)"))
        fit_hand: bool = Field(True, description=(
            "fit the open hand to the object around the part: centre the grasp on all the material the "
            "fingers close on, check that they have room to land (else turn the closing direction or "
            "try the next node), keep the pads' footprint inside a long part, near the centre of mass "
            "(shapegrasp/grasping/hand_fit.py)"))
        landing_clearance_cm: float = Field(0.3, ge=0, description=(
            "free space an open finger needs beyond its outer face to come down beside the part"))
        finger_reach_cm: float = Field(3.5, gt=0, description=(
            "how far below the part's top the open fingertips come down: material lower than that "
            "beside the part is passed over (the jaco_sim executor's 2 cm grasp depth plus the 1.5 cm "
            "the pads reach below the pinch point)"))
        pad_end_margin_cm: float = Field(0.5, ge=0, description=(
            "on a part longer than the pads' footprint, the footprint stays this far inside its ends"))
        avoid_neighbours: bool = Field(True, description=(
            "keep the fingers off other things on the table: depth outside the object's mask that stands "
            "above the plane where a finger would come down or close makes that closing direction "
            "infeasible (the hand fit then turns or slides, else the next node is tried)"))
        neighbour_min_height_cm: float = Field(1.0, ge=0, description=(
            "depth outside the mask at least this high above the support plane counts as a neighbour"))
        neighbour_margin_px: int = Field(4, ge=0, description=(
            "pixels around the object's mask left out of the neighbours (stereo depth smears at edges)"))
        use_all_pixels: bool = Field(True, description=(
            "take the in-plane geometry from all the part's pixels (those without depth placed on the "
            "support plane at the nearest measured height), not only those with valid depth"))

    def run(self, observation: Observation, graph: ShapeGraph, reasoning: PartReasoning,
            object_points: ObjectPoints, mask: ObjectMask | None = None) -> GraspPose:
        return plan_top_down_grasp(observation, graph, reasoning, object_points, mask, self.context.robot,
                                   self.params)
