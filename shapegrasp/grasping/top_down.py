"""Top-down grasp at a part's centre, fingers closing across its principal axis (Paper Sec. III-D).

For the best-ranked node: every object pixel in the node's outline, placed on the support
plane (its measured 3D point, or for a pixel without depth its camera ray cut by the plane
lifted to the nearest measured pixel's height) -> robust centre and principal axis on the
support plane -> a top-down grasp (approach along -n, into the table) whose fingers close
across the axis, with the opening checked against the gripper. With ``fit_hand`` the open
hand is then fitted to the whole object around the part (:mod:`shapegrasp.grasping.hand_fit`):
the grasp is centred on all the material the fingers close on, slid along the part or turned
until the fingers have room to come down (the GraspPose's closing axis then also says on
which side the thumb goes: x points from the two fingers towards the thumb), and on a long
part the pads' footprint stays inside it, near the object's centre of mass; ``width_m`` is
then the held span plus the margin. When the node cannot be grasped (too wide, too few
points, no room for the fingers) the next of the ranking is tried (``fallback_to_next``).

Its settings, each with its default, are :class:`TopDownSettings` (the ``centroid_pca``
grasp planner plugin's ``Params``; in :mod:`.top_down_settings`, which :mod:`.part_samples` reads too).
"""
from __future__ import annotations

from dataclasses import dataclass, field
import numpy as np

from ..artifacts import GraspPose, ObjectMask, ObjectPoints, Observation, PartReasoning, ShapeGraph, ShapeNode
from ..errors import StageError
from ..plugin import RobotSpec
from ..shapes.metric import SupportFrame, measure_on_plane, support_frame, weighted_median
from ..shapes.plane_rays import nearest_measured, ray_plane_points
from ..shapes.primitives import image_angle
from ..shapes.raster import pixels_inside, polygon_mask
from .hand_fit import Hand, Samples, fit_hand
from .part_samples import object_samples, pixels_without_points
from .top_down_settings import TopDownSettings

__all__ = ["TopDownSettings", "plan_top_down_grasp"]


@dataclass
class _Candidate:
    node: ShapeNode
    position: np.ndarray
    rotation: np.ndarray
    major: np.ndarray  # principal axis, camera frame
    part_width: float
    part_length: float
    n_points: int  # valid 3D points inside the part
    n_pixels: int  # object pixels inside the part (with or without depth)
    n_used: int  # in-plane samples the geometry came from
    depth_note: str
    coords: np.ndarray | None = None  # (M, 2) the part's in-plane samples
    centre2: np.ndarray | None = None  # (2,) in-plane centre
    minor2: np.ndarray | None = None  # (2,) in-plane closing direction (the part's minor axis)
    major2: np.ndarray | None = None  # (2,) in-plane principal axis
    top: float = 0.0  # the part's top height above the support plane
    span: float | None = None  # the material between the fingers (the hand fit), else the part's width
    fit_notes: list[str] = field(default_factory=list)
    # the part's own extent along the closing direction, from the grasp centre (None: +-width/2)
    part_interval: tuple[float, float] | None = None


def plan_top_down_grasp(observation: Observation, graph: ShapeGraph, reasoning: PartReasoning,
                        object_points: ObjectPoints, mask: ObjectMask | None, robot: RobotSpec,
                        p: TopDownSettings) -> GraspPose:
    """The grasp on the best graspable node of ``reasoning.ranking`` (see the module docstring)."""
    if not reasoning.ranking:
        raise StageError("the reasoner ranked no nodes; nothing to grasp")
    unknown = [n for n in reasoning.ranking if n not in graph.node_ids]
    if unknown:
        raise StageError(f"the ranking names node(s) {unknown} that are not in the graph "
                         f"({', '.join(graph.node_ids)})")
    max_w = robot.gripper_max_width_cm / 100.0
    margin = robot.grasp_margin_cm / 100.0
    frame = support_frame(object_points.support_plane)
    hand = _hand(p, robot, max_w)
    samples = object_samples(observation, object_points, frame, mask, graph, p) if hand is not None else None
    order = reasoning.ranking if p.fallback_to_next else reasoning.ranking[:1]
    tried: list[dict] = []
    first_too_wide: _Candidate | None = None
    first_reason = ""
    for node_id in order:
        node = graph.node(node_id)
        label = reasoning.labels.get(node_id) or node.label
        cand, reason = _graspable(node, observation, object_points, frame, mask, p, max_w, hand, samples,
                                  _same_part(graph, reasoning, node_id, samples))
        if cand is None:
            if not p.fallback_to_next:
                raise StageError(f"node {node_id} ({label or node.shape}) has {reason}; "
                                 "check the depth there, or set planner.fallback_to_next=true")
            tried.append({"node_id": node_id, "label": label, "reason": reason})
            continue
        if reason is not None:
            if first_too_wide is None:
                first_too_wide, first_reason = cand, reason
            if p.fallback_to_next:
                tried.append({"node_id": node_id, "label": label, "reason": reason,
                              "part_width_m": round(cand.part_width, 4)})
                continue
            return _pose(cand, label, observation, margin, max_w, feasible=False,
                              tried=tried, notes=[f"not feasible: {reason}"])
        notes = []
        if tried:
            notes.append(f"fell back from {reasoning.ranking[0]} to {node_id} "
                         f"(rank {reasoning.ranking.index(node_id) + 1}); see 'tried'")
        pose = _pose(cand, label, observation, margin, max_w, feasible=True, tried=tried, notes=notes)
        pose.alternatives = _alternatives(order[order.index(node_id) + 1:], graph, reasoning, observation,
                                          object_points, frame, mask, p, margin, max_w, hand, samples)
        return pose
    if first_too_wide is None:
        raise StageError(f"none of the nodes {order} has {p.min_points} or more valid 3D "
                         "points; check the depth image and the point cloud (planner=none stops after the part selection)")
    cand = first_too_wide
    label = reasoning.labels.get(cand.node.id) or cand.node.label
    return _pose(cand, label, observation, margin, max_w, feasible=False,
                 tried=[t for t in tried if t["node_id"] != cand.node.id],
                 notes=[f"not feasible: no ranked node can be grasped by the {robot.gripper_max_width_cm:.1f} cm "
                        f"gripper; returning the best-ranked measurable node {cand.node.id}, where {first_reason}"])


def _alternatives(rest: list[str], graph: ShapeGraph, reasoning: PartReasoning, observation: Observation,
                  object_points: ObjectPoints, frame: SupportFrame, mask: ObjectMask | None, p: TopDownSettings,
                  margin: float, max_w: float, hand: Hand | None, samples: Samples | None) -> list[GraspPose]:
    """Feasible grasps on the next nodes of the ranking, best first (at most ``p.max_alternatives``):
    what a closed-loop executor tries after a failed lift."""
    out: list[GraspPose] = []
    for node_id in rest:
        if len(out) >= p.max_alternatives:
            break
        node = graph.node(node_id)
        cand, reason = _graspable(node, observation, object_points, frame, mask, p, max_w, hand, samples,
                                  _same_part(graph, reasoning, node_id, samples))
        if cand is None or reason is not None:
            continue
        out.append(_pose(cand, reasoning.labels.get(node_id) or node.label, observation, margin, max_w,
                         feasible=True, tried=[], notes=[f"alternative: rank {reasoning.ranking.index(node_id) + 1}"]))
    return out


def _hand(p: TopDownSettings, robot: RobotSpec, max_w: float) -> Hand | None:
    """The hand's footprint from the robot's finger geometry and the planner's landing rules
    (None: ``fit_hand`` is off)."""
    if not p.fit_hand:
        return None
    return Hand(max_opening=max_w, finger_width=robot.finger_width_cm / 100.0,
                finger_thickness=robot.finger_thickness_cm / 100.0, finger_spread=robot.finger_spread_cm / 100.0,
                clearance=p.landing_clearance_cm / 100.0, reach=p.finger_reach_cm / 100.0,
                end_margin=p.pad_end_margin_cm / 100.0)


def _same_part(graph: ShapeGraph, reasoning: PartReasoning, node_id: str, samples: Samples | None
               ) -> np.ndarray | None:
    """(N,) which object samples belong to the node or to a node of the same name (or to no
    node): where the pads may press; None without samples."""
    if samples is None or samples.node is None:
        return None
    label = reasoning.labels.get(node_id) or graph.node(node_id).label
    same = [i for i, n in enumerate(graph.nodes)
            if n.id == node_id or (label and (reasoning.labels.get(n.id) or n.label) == label)]
    return (samples.node < 0) | np.isin(samples.node, same)


def _graspable(node: ShapeNode, observation: Observation, object_points: ObjectPoints, frame: SupportFrame,
               mask: ObjectMask | None, p: TopDownSettings, max_w: float, hand: Hand | None, samples: Samples | None,
               own: np.ndarray | None = None) -> tuple[_Candidate | None, str | None]:
    """(the measured and hand-fitted grasp on a node, why it is not feasible or None); no
    candidate when the node has too few 3D points. ``own``: which samples are of the node's part
    (see ``hand_fit.span_along``)."""
    cand = _candidate(node, observation, object_points, frame, mask, p)
    if cand is None:
        return None, f"fewer than {p.min_points} valid 3D points inside the part"
    if cand.part_width > max_w:
        return cand, f"part is {cand.part_width * 100:.1f} cm wide, the gripper opens {max_w * 100:.1f} cm"
    if hand is None or samples is None:
        return cand, None
    fit = fit_hand(cand.centre2, cand.minor2, cand.major2, cand.part_width, cand.coords, samples, hand,
                   cand.top, p.extent_trim, own=own)
    if isinstance(fit, str):
        return cand, fit
    cand.position = frame.lift(fit.centre, cand.top)
    closing = fit.closing[0] * frame.e1 + fit.closing[1] * frame.e2
    lo, hi = fit.part_lo, fit.part_hi
    if fit.either_side and (closing[0] < -1e-9 or (abs(closing[0]) <= 1e-9 and closing[1] < 0)):
        closing, lo, hi = -closing, -hi, -lo  # deterministic sign: closing axis points to +x (image right)
    approach = cand.rotation[:, 2]
    cand.rotation = np.column_stack([closing, np.cross(approach, closing), approach])
    cand.major = fit.axis[0] * frame.e1 + fit.axis[1] * frame.e2
    cand.part_width, cand.span, cand.fit_notes = fit.part_width, fit.span, fit.notes
    cand.part_interval = (lo, hi)
    return cand, None


def _candidate(node: ShapeNode, observation: Observation, object_points: ObjectPoints,
               frame: SupportFrame, mask: ObjectMask | None, p: TopDownSettings) -> _Candidate | None:
    pts, pix = object_points.valid()
    if len(pts) == 0:
        return None
    region = polygon_mask(node.polygon_px, observation.height, observation.width)
    sel = pixels_inside(pix, region)
    pts, pix = pts[sel], pix[sel]
    n_valid = int(len(pts))
    if n_valid < p.min_points:
        return None
    heights = frame.heights(pts)
    top = float(np.quantile(heights, p.top_quantile))
    extra = pixels_without_points(region, object_points, observation, mask)
    n_pixels, how = n_valid + len(extra), "no part pixel lacked depth"
    if len(extra) and not frame.from_plane:
        how = "geometry from the valid points only (no support plane to place the others on)"
    elif len(extra) and not p.use_all_pixels:
        how = "geometry from the valid points only (planner.use_all_pixels=false)"
    elif len(extra):
        # a hole's height: that of the nearest measured pixel of the part (its top on a flat top)
        h_extra = nearest_measured(extra, pix, heights)
        p_extra, ok = ray_plane_points(extra, observation.intrinsics, frame, h_extra)
        pts = np.concatenate([pts, p_extra[ok]])
        heights = np.concatenate([heights, h_extra[ok]])
        how = f"the other {int(ok.sum())} placed on the support plane at the nearest measured pixel's height"
    band = p.top_band_cm / 100.0
    near_top = heights >= top - band if band > 0 else np.ones(len(pts), bool)
    if near_top.sum() < p.min_points:
        near_top = np.ones(len(pts), bool)
    m = measure_on_plane(pts, observation.intrinsics, frame, trim=p.extent_trim)
    # weighted by each pixel's footprint: a slanted view samples the far side more sparsely
    centre2 = weighted_median(m.coords[near_top], m.footprints[near_top])
    ext = m.extents
    position = frame.lift(centre2, top)
    major = ext.major[0] * frame.e1 + ext.major[1] * frame.e2
    closing = ext.minor[0] * frame.e1 + ext.minor[1] * frame.e2
    approach = -frame.n
    if closing[0] < -1e-9 or (abs(closing[0]) <= 1e-9 and closing[1] < 0):
        closing = -closing  # deterministic sign: closing axis points to +x (image right)
    y_axis = np.cross(approach, closing)
    rot = np.column_stack([closing, y_axis, approach])
    return _Candidate(node=node, position=position, rotation=rot, major=major,
                      part_width=ext.width, part_length=ext.length, n_points=n_valid,
                      n_pixels=n_pixels, n_used=int(len(pts)),
                      depth_note=(f"{n_valid} of the part's {n_pixels} pixels "
                                  f"({100.0 * n_valid / max(n_pixels, 1):.0f} %) had valid depth; {how}"),
                      coords=m.coords, centre2=np.asarray(centre2, dtype=np.float64), minor2=ext.minor,
                      major2=ext.major, top=top)


def _pose(cand: _Candidate, label: str | None, observation: Observation, margin: float,
          max_w: float, *, feasible: bool, tried: list[dict], notes: list[str]) -> GraspPose:
    held = cand.part_width if cand.span is None else cand.span
    width = held + margin
    if feasible and width > max_w:
        what = "the part" if cand.span is None else "the material between the fingers"
        notes = notes + [f"opening capped at the gripper's {max_w * 100:.1f} cm: {what} "
                         f"({held * 100:.1f} cm) leaves less than the "
                         f"{margin * 100:.1f} cm margin"]
        width = max_w
    intr = observation.intrinsics
    pixel = intr.project(cand.position[None])[0]
    tip = intr.project((cand.position + cand.major * 0.01)[None])[0]
    yaw = image_angle(*(tip - pixel))
    pos_w = rot_w = None
    if observation.camera_to_world is not None:
        t = np.asarray(observation.camera_to_world, dtype=np.float64)
        pos_w = tuple(float(x) for x in t[:3, :3] @ cand.position + t[:3, 3])
        rot_w = (t[:3, :3] @ cand.rotation).tolist()
    notes = notes + [cand.depth_note, f"{cand.n_points} points; part {cand.part_length * 100:.1f} cm long, "
                                 f"{cand.part_width * 100:.1f} cm wide"] + cand.fit_notes
    if cand.span is not None and abs(cand.span - cand.part_width) > 0.002:
        notes.append(f"the fingers close on {cand.span * 100:.1f} cm of material (the part and what "
                     "continues it or lies beside it between the fingers)")
    # where the closing line through the centre crosses the part's own outline
    lo, hi = cand.part_interval or (-cand.part_width / 2.0, cand.part_width / 2.0)
    contacts = [tuple(float(x) for x in cand.position + t * cand.rotation[:, 0]) for t in (lo, hi)]
    return GraspPose(node_id=cand.node.id, label=label, pixel=(float(pixel[0]), float(pixel[1])),
                     position_camera_m=tuple(float(x) for x in cand.position),
                     rotation_camera=cand.rotation.tolist(), yaw_deg=round(yaw, 3), width_m=float(width),
                     part_width_m=float(cand.part_width), feasible=feasible, position_world_m=pos_w,
                     rotation_world=rot_w, tried=tried, notes=notes, finger_contacts_camera_m=contacts)
