"""Grasp planner `centroid_pca`: top-down grasp at the part's centre, closing across its principal axis
(Paper Sec. III-D, SPEC step 9; the geometry: :mod:`shapegrasp.grasping.top_down`)."""
from __future__ import annotations

from shapegrasp.artifacts import GraspPose, ObjectMask, ObjectPoints, Observation, PartReasoning, ShapeGraph
from shapegrasp.grasping.top_down import TopDownSettings, plan_top_down_grasp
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

    Params = TopDownSettings  # each parameter and its default: the library's settings class
    params: TopDownSettings

    def run(self, observation: Observation, graph: ShapeGraph, reasoning: PartReasoning,
            object_points: ObjectPoints, mask: ObjectMask | None = None) -> GraspPose:
        return plan_top_down_grasp(observation, graph, reasoning, object_points, mask, self.context.robot,
                                   self.params)
