"""One 6-DoF grasp candidate checked against the observed scene: the open hand's volumes, what
lies between the fingers, where the pads land, and whether the arm can come from there.

Gripper frame (as :class:`~shapegrasp.artifacts.GraspPose`): z = approach (into the object), x =
closing (from the two fingers towards the thumb), y = z x x; origin at the pinch point, which
lies ``grasp_depth`` past the planned surface point along z (the executor's grasp depth). The
KG-3 hand is modelled as boxes and a cylinder: the thumb's finger on +x (``finger_width`` wide
along y, centred), the two fingers on -x (centred at y = +-``finger_spread``/2), each
``finger_thickness`` thick, from the palm face ``palm_gap`` behind the pinch point to
``pad_reach`` beyond it; the palm and wrist a cylinder of ``palm_radius`` behind the palm face.
On the way in the hand travels ``pregrasp`` along z, so its volumes are swept that far back.

A candidate collides when at least ``min_hits`` observed points (object or neighbours) lie in
the swept finger boxes (grown by ``clearance`` outwards, along y and z, not into the opening) or
the swept palm, or when a finger or the palm
would go below the support plane. Between the fingers (the closing box: ``max_opening`` wide,
the pads' band along y, from ``pad_band`` outside the planned surface point to ``pad_reach``
beyond the pinch point along z) the points give the span
the fingers close on; each pad closes until it meets the material in its own band (the thumb
and at least one finger must meet some, at least half of each pad's contacts on the chosen
part), and where the thumb's single pad lands the outline must
be nearly square to the closing direction (a pad meeting a box's corner diagonally slips; the
two fingers opposite may meet a round body aslant, as a tripod grip does).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .scene_cloud import NEIGHBOUR, OBJECT, SceneCloud


@dataclass(frozen=True)
class HandGeometry:
    """The open hand's dimensions (m); see the module docstring."""

    max_opening: float
    margin: float
    finger_width: float
    finger_thickness: float
    finger_spread: float
    grasp_depth: float  # these three: the six_dof planner's settings (SixDofSettings), set there only
    pregrasp: float
    clearance: float
    pad_reach: float = 0.015
    pad_band: float = 0.005
    palm_gap: float = 0.07
    palm_radius: float = 0.045
    palm_length: float = 0.12
    table_clearance: float = 0.0015
    min_hits: int = 3
    contact_band: float = 0.006
    max_pad_slant_deg: float = 35.0


@dataclass
class Check:
    """What one candidate pose meets (see :func:`check_candidate`)."""

    raised: float = 0.0  # how far the pinch point was drawn back to keep the fingertips off the table (m)
    centre_shift: float = 0.0  # how far along x the grasp was moved to centre it on the span (m)
    span: float = 0.0  # material between the fingers along x (m)
    part_lo: float = 0.0  # the chosen part's extent along x from the centred pinch point (m)
    part_hi: float = 0.0
    n_between: int = 0
    hits_fingers: int = 0
    hits_palm: int = 0
    below_table_m: float = 0.0
    pad_slant_deg: float = 0.0  # how slanted the surface a pad meets is (see _pad_slant)
    pads_on_part: float = 0.0  # share of the pads' contact points on the chosen part (mean of both sides)
    pads_on_avoided: float = 0.0  # largest share of one side's contact points on an avoided part
    pads_on_neighbour: float = 0.0  # largest share of one side's contact points off the object
    failures: list[str] = field(default_factory=list)


def to_gripper(points: np.ndarray, pinch: np.ndarray, rot: np.ndarray) -> np.ndarray:
    """Camera-frame points in the gripper frame (origin at the pinch point)."""
    return (points - pinch) @ rot


def _finger_boxes(g: HandGeometry, opening: float, z_lo: float, z_hi: float, grow: float) -> list[np.ndarray]:
    """(lo, hi) corners (2, 3) of the thumb's and the two fingers' boxes in the gripper frame."""
    half = opening / 2.0
    hw = g.finger_width / 2.0 + grow
    # grown outwards and along y and z, not inwards: what lies inside the opening is what the pads hold
    boxes = [np.array([[half, -hw, z_lo], [half + g.finger_thickness + grow, hw, z_hi]])]
    for y in (g.finger_spread / 2.0, -g.finger_spread / 2.0):
        boxes.append(np.array([[-half - g.finger_thickness - grow, y - hw, z_lo], [-half, y + hw, z_hi]]))
    return boxes


def _in_box(local: np.ndarray, box: np.ndarray) -> np.ndarray:
    return np.all((local >= box[0]) & (local <= box[1]), axis=1)


def hand_points(g: HandGeometry, opening: float) -> np.ndarray:
    """Corners of the finger boxes and points round the palm's near rim (gripper frame), at the grasp."""
    corners = []
    for box in _finger_boxes(g, opening, -g.palm_gap, g.pad_reach, 0.0):
        for ix in (0, 1):
            for iy in (0, 1):
                for iz in (0, 1):
                    corners.append([box[ix, 0], box[iy, 1], box[iz, 2]])
    t = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    rim = np.stack([g.palm_radius * np.cos(t), g.palm_radius * np.sin(t), np.full_like(t, -g.palm_gap)], axis=1)
    return np.concatenate([np.asarray(corners), rim])


def check_candidate(scene: SceneCloud, local_idx: np.ndarray, position: np.ndarray, rot: np.ndarray,
                    g: HandGeometry, own: np.ndarray, avoided: np.ndarray, *, centre: bool = True,
                    opening: float | None = None) -> Check:
    """Check the grasp at ``position`` (surface point, camera frame) with rotation ``rot`` (columns
    x, y, z). ``local_idx``: the scene points worth looking at (near the part); ``own`` / ``avoided``:
    which labels count as the chosen part / as parts the pads must not press. With ``centre`` the
    pinch point is moved along x to the middle of the span. ``opening``: a fixed opening (else the
    span + margin)."""
    out = Check()
    pts, lab = scene.points[local_idx], scene.labels[local_idx]
    pinch = np.asarray(position, dtype=np.float64) + rot[:, 2] * g.grasp_depth
    # like the executor: a hand coming down stops where its fingertips would touch the table
    low = g.table_clearance - scene.frame.heights(pinch + hand_points(g, g.max_opening) @ rot.T).min()
    down = -float(rot[:, 2] @ scene.frame.n)
    if low > 0 and down > 0.3:
        out.raised = min(low / down, g.grasp_depth)
        pinch = pinch - rot[:, 2] * out.raised
    local = to_gripper(pts, pinch, rot)
    band_y = g.finger_spread / 2.0 + g.finger_width / 2.0
    z_lo = -g.grasp_depth + out.raised - g.pad_band  # from just outside the planned surface point

    def between_fingers(loc: np.ndarray) -> np.ndarray:
        return ((np.abs(loc[:, 0]) <= g.max_opening / 2.0) & (np.abs(loc[:, 1]) <= band_y)
                & (loc[:, 2] >= min(z_lo, -g.pad_band)) & (loc[:, 2] <= g.pad_reach))

    between = between_fingers(local)
    if centre and between.sum() >= g.min_hits:
        xs = local[between, 0]
        shift = 0.5 * (float(np.quantile(xs, 0.02)) + float(np.quantile(xs, 0.98)))
        out.centre_shift = shift
        pinch = pinch + rot[:, 0] * shift
        local = local - np.array([shift, 0.0, 0.0])
        between = between_fingers(local)
    out.n_between = int(between.sum())
    if out.n_between < g.min_hits:
        out.failures.append("nothing between the fingers")
        return out
    xs, ls = local[between, 0], lab[between]
    lo, hi = float(np.quantile(xs, 0.02)), float(np.quantile(xs, 0.98))
    out.span = hi - lo
    part = np.isin(ls, own)
    if part.any():
        out.part_lo, out.part_hi = float(xs[part].min()), float(xs[part].max())
    width = opening if opening is not None else min(out.span + g.margin, g.max_opening)
    if out.span > g.max_opening - 1e-4:
        out.failures.append(f"{out.span * 100:.1f} cm between the fingers, the gripper opens "
                            f"{g.max_opening * 100:.1f} cm")
    # where the pads land: each pad closes until it meets the material in its own band along y (the
    # thumb centred, the two fingers at +-spread/2); the thumb and at least one finger must meet some
    ys, pts_b = local[between, 1], local[between]
    hw = g.finger_width / 2.0
    pads = [("thumb", np.abs(ys) <= hw, np.max)] + [
        ("finger", np.abs(ys - yc) <= hw, np.min) for yc in (g.finger_spread / 2.0, -g.finger_spread / 2.0)]
    shares, slants, touching = [], [], {"thumb": False, "finger": False}
    for name, band, pick in pads:
        if band.sum() < g.min_hits:
            continue
        x_end = float(pick(xs[band]))
        ends = band & (np.abs(xs - x_end) <= g.contact_band)
        side_lab = ls[ends]
        touching[name] = True
        shares.append((float(np.isin(side_lab, own).mean()), float(np.isin(side_lab, avoided).mean()),
                       float((side_lab == NEIGHBOUR).mean())))
        if name == "thumb":  # the two fingers may meet a round body aslant, as a tripod does
            slants.append(_pad_slant(pts_b[band], pick, 0.0))
    if shares and min(sh[0] for sh in shares) < 0.5:
        out.failures.append("a pad would land off the chosen part (less than half of its contacts on it)")
    for name, ok in touching.items():
        if not ok:
            out.failures.append(f"the {name}{'' if name == 'thumb' else 's'}' pad{'' if name == 'thumb' else 's'} "
                                "would close on nothing (the material lies outside the pad's band)")
    if not shares:
        return out
    out.pad_slant_deg = slant = max(slants, default=0.0)
    if slant > g.max_pad_slant_deg:
        out.failures.append(f"a pad meets a surface slanted {slant:.0f} degrees to it (an edge or a corner): "
                            "it would slip")
    out.pads_on_part = float(np.mean([s[0] for s in shares]))
    out.pads_on_avoided = float(max(s[1] for s in shares))
    out.pads_on_neighbour = float(max(s[2] for s in shares))
    if out.pads_on_avoided > 0.25:
        out.failures.append(f"a pad would press on an avoided part ({out.pads_on_avoided:.0%} of its contacts)")
    if out.pads_on_neighbour > 0.25:
        out.failures.append(f"a pad would press on a neighbouring object ({out.pads_on_neighbour:.0%} of its contacts)")
    # the open hand's volumes, swept along the approach from the pre-grasp
    z_back = -g.palm_gap - g.pregrasp
    hit_f = np.zeros(len(local), bool)
    for box in _finger_boxes(g, width, z_back, g.pad_reach, g.clearance):
        hit_f |= _in_box(local, box)
    r = np.hypot(local[:, 0], local[:, 1])
    hit_p = (r <= g.palm_radius) & (local[:, 2] <= -g.palm_gap) & (local[:, 2] >= z_back - g.palm_length)
    out.hits_fingers, out.hits_palm = int(hit_f.sum()), int(hit_p.sum())
    if out.hits_fingers >= g.min_hits or out.hits_palm >= g.min_hits:
        what = sorted({_what(x) for x in lab[hit_f | hit_p]})
        out.failures.append(f"the approach collides with the observed {' and '.join(what)} "
                            f"({out.hits_fingers} points in the fingers' path, {out.hits_palm} in the palm's)")
    heights = scene.frame.heights(pinch + hand_points(g, width) @ rot.T)
    out.below_table_m = float(max(0.0, g.table_clearance - heights.min()))
    if out.below_table_m > 0.004:
        out.failures.append(f"the hand would go {out.below_table_m * 100:.1f} cm into the table")
    return out


def _pad_slant(band: np.ndarray, pick, y_mid: float, half: float = 0.008, bins: int = 4) -> float:
    """How far (degrees) the material's outline where a pad lands turns away from square to the
    closing direction: the slope of the farthest point's x (``pick``: max for the thumb, min for
    the fingers) against y in ``bins`` strips across ``y_mid`` +- ``half`` (0: a face square to the
    closing direction, 45: a box's corner met diagonally); 0 when fewer than 3 strips hold points."""
    edges = np.linspace(y_mid - half, y_mid + half, bins + 1)
    ys, xs = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (band[:, 1] >= lo) & (band[:, 1] < hi)
        if sel.any():
            ys.append(0.5 * (lo + hi))
            xs.append(float(pick(band[sel, 0])))
    if len(ys) < 3:
        return 0.0
    return float(np.degrees(np.arctan(abs(np.polyfit(ys, xs, 1)[0]))))


def _what(label: int) -> str:
    return "neighbouring object" if label == NEIGHBOUR else "object"


__all__ = ["Check", "HandGeometry", "check_candidate", "hand_points", "to_gripper", "OBJECT"]
