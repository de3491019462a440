"""The ``depth_plane`` segmentation's settings, each with its default (the ``depth_plane``
segmenter plugin's ``Params``): the support plane, the surface cues, the regions, how they
grow into the object, the edge growth and the checks on the mask.

Their own module because :mod:`.depth_segment` and what it calls (:mod:`.seams`,
:mod:`.flat_seed`) all read them, and :mod:`.depth_segment` imports :mod:`.seams`.
"""
from __future__ import annotations

from pydantic import ConfigDict, Field

from ..plugin import Params


class DepthPlaneSettings(Params):
    """Support-plane removal, the colour/depth-coherent regions and the rules that join them
    into the object, the edge growth and the mask checks (``use_given_mask``, ``seed_radius_px``
    and ``min_area_px`` also apply to a mask given with the observation)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    use_given_mask: bool = Field(True, description="use the observation's given mask (method 'given') "
                                 "instead of segmenting")
    plane_threshold_m: float = Field(0.008, gt=0, description="RANSAC inlier distance to the support plane, m")
    min_plane_fraction: float = Field(0.05, ge=0, le=1, description="least share of the frame's valid pixels "
                                      "on a plane for it to count as a candidate support surface")
    max_planes: int = Field(4, ge=1, description="planes fitted in turn (table, floor, a chair's seat...); "
                            "the support plane is the one under the in-points")
    support_window_m: float = Field(0.25, gt=0, description="the support plane is judged on the pixels "
                                    "within this distance (at the in-points' depth) of the in-points")
    min_support_share: float = Field(0.1, ge=0, le=1, description="least share of the valid pixels in that "
                                     "window on a plane for it to be the support plane")
    max_object_height_m: float = Field(0.5, gt=0, description="a plane more than this below an in-point "
                                       "does not support it (the floor under a table)")
    min_height_m: float = Field(0.01, ge=0, description="pixels higher than this above the plane are object candidates")
    depth_step_m: float = Field(0.015, gt=0, description="height jump between neighbours that separates surfaces, m")
    depth_noise_per_m2: float = Field(0.004, ge=0, description="the depth step that separates surfaces grows "
                                      "by this times depth^2 (m per m^2: a stereo camera's noise)")
    surface_cues: bool = Field(True, description="regions also end at concave creases (objects touching, "
                               "one on another) and at surfaces seen edge-on (flying pixels)")
    normal_span_px: int = Field(4, ge=1, description="normals from the points within this many px (PCA over "
                                "the square); creases judged between points twice this far apart")
    other_colour_concavity: float = Field(0.1, ge=0, description="a region of another colour joins only "
                                          "across a seam whose median local convexity is above minus this "
                                          "(a label on a can: flat or convex; two objects touching: concave)")
    crease_tol: float = Field(0.7, gt=0, description="a concave crease: (n_a - n_b) . (p_a - p_b) / |p_a - p_b| "
                              "below minus this (LCCP's local convexity; -1 is about a right angle; "
                              "a RealSense at 1 m ripples by a few mm, which reads as about -0.4)")
    crease_cuts_regions: bool = Field(False, description="pixels on a concave crease are in no region "
                                      "(off: creases only veto joins; on a RealSense beyond ~0.8 m the "
                                      "depth ripples enough to cut thin parts)")
    edge_on_cuts_regions: bool = Field(False, description="pixels on surfaces seen edge-on (grazing_cos) are "
                                       "in no region")
    grazing_cos: float = Field(0.15, ge=0, lt=1, description="surfaces whose normal is within acos(this) of "
                               "perpendicular to the line of sight are flying pixels")
    split_on_colour: bool = Field(True, description="colour edges also split regions; regions then join "
                                  "again where they continue each other smoothly (no depth step, no "
                                  "concave crease: max_concave_share), whatever their colours")
    max_concave_share: float = Field(0.2, gt=0, le=1, description="regions never join across a seam where at "
                                     "least this share of the pixel pairs facing each other meet at a "
                                     "concave crease (crease_tol)")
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
    max_part_concave_share: float = Field(1.0, gt=0, le=1, description="a region of another colour never "
                                          "joins by continuing the surface across a seam where at least this "
                                          "share of the facing pixel pairs meets at a concave crease: two "
                                          "convex objects touching crease along all their contact, a part "
                                          "growing out of its object (a drill's grip) along some of it (1: off, the default: "
                                          "0.6 with min_continuous_share 0.2 separates two touching mugs "
                                          "in a real frame but also cuts a rendered drill's grip off its body)")
    min_continuous_share: float = Field(0.0, ge=0, le=1, description="a region of another colour joins by "
                                        "continuing the surface only where at least this share of the pixel "
                                        "pairs facing each other across the seam has no depth step (one in "
                                        "front of another touches it along a few flying pixels only; 0: off, the default)")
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
    fringe_min_height_m: float = Field(0.004, ge=0, description="the edge growth takes no pixel with depth "
                                       "closer than this to the support plane (the table around the object)")
    bleed_contact: float = Field(0.3, gt=0, le=1, description="a region of another colour whose edge lies "
                                 "along the background (table, floor) for at least this share and matches "
                                 "it in colour there is background under bled depth, never joined")
    bleed_width_px: int = Field(12, ge=0, description="regions at most this thick can be background under "
                                "bled depth (a stereo camera's fattening of foreground edges)")
    edge_refine_px: int = Field(0, ge=0, description="the outline is redrawn on colour (GrabCut) within this "
                                "many px of the depth mask's edge: a stereo camera's depth bleeds past "
                                "foreground edges and has none on dark rims (0: off, the default: on the "
                                "real frames 8 px raises mean IoU 0.662 -> 0.682 but also the masks leaking "
                                "> 5 % onto neighbours 5 -> 7 of 33 and costs the knife 0.96 -> 0.83)")
    min_valid_depth_fraction: float = Field(0.05, ge=0, le=1, description="below this share of valid depth "
                                            "pixels, segment on colour only")
    min_area_px: int = Field(50, ge=1, description="a smaller mask is an error")
    min_object_area_cm2: float = Field(3.0, ge=0, description="a mask smaller than this on the object's "
                                       "surface (px x (z/fx) x (z/fy) at its median depth) carries a "
                                       "warning: a speck or an edge, not an object a gripper could take")
    max_area_fraction: float = Field(0.6, gt=0, le=1, description="a mask covering more of the image is an "
                                     "error (leaked into the background)")
