"""The top-down grasp's settings, each with its default (the ``centroid_pca`` grasp planner
plugin's ``Params``; the ``six_dof`` planner's extend them, see :mod:`.six_dof`).

Their own module because both :mod:`.top_down` and the object sampling it uses
(:mod:`.part_samples`) read them.
"""
from __future__ import annotations

from pydantic import ConfigDict, Field

from ..plugin import Params


class TopDownSettings(Params):
    """Node fallback, part measurement, the hand fit and the neighbours it keeps the fingers off."""

    model_config = ConfigDict(extra="forbid", frozen=True)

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
