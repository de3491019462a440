"""Fitting the open hand to what is around the grasp: where the fingers land, what they close on.

A top-down grasp is planned on one part (a node of the shape graph), but the fingers come
down beside the part before they close, and they close on whatever object material lies
between them. The hand (the Jaco's KG-3, opened fully before a grasp) has one thumb
opposite two fingers. In the support plane, with ``u`` the closing direction (from the two
fingers towards the thumb) and ``v`` along the part's axis, both from the grasp centre:

- the thumb's pad sweeps ``|v| <= finger_width / 2`` on the + side, the two fingers' pads
  ``| |v| - finger_spread / 2 | <= finger_width / 2`` on the - side (between them is a gap
  a narrow piece can pass through), down to ``reach`` below the part's top (on a low part,
  to just above the table);
- each pad comes down in its landing zone, from ``max_opening / 2`` to ``max_opening / 2 +
  finger_thickness + clearance`` out from the centre: object material there (within the
  pad's band, higher than the fingertips reach) is landed on, not grasped;
- closing, each side's pads stop at the outermost material of their band: the grasp holds
  the *span* from the fingers' contact to the thumb's, and it is centred on that span so
  both sides meet the object together.

So the span grows from the part's own width until both sides can land: by material that
continues the part beyond its node (the rest of a round body the decomposition cut into
slices), or that a pad would land on (a second handle right beside the first); the centre
moves to the middle of what is held. A closing direction works when that span fits the
aperture. The pads should press on the part itself (or parts of the same name), not on
other parts: where they would, the hand is slid along the part, then turned, to find a
place where they do not (a hammer's head gripped with the handle passing between the two
fingers), and the thumb's side is then part of the grasp (``Fit.either_side`` False).

Along the part's axis the pads' footprint (``2 * half_footprint`` long) stays inside a
part that is long enough, ``end_margin`` from its ends, as near the object's centre of
mass as that allows: the object then hangs with the least torque about the grasp (a
hammer held far from its head pivots out of the hand) and the pads do not spill over the
part's end onto what is attached there (a bottle's cork).

Everything here works on in-plane samples of the object's top surface (:class:`Samples`).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .finger_contacts import Hand, Samples, Span, span_along

__all__ = ["Fit", "Hand", "Samples", "Span", "fit_hand", "place_along_axis", "span_along"]


@dataclass
class Fit:
    """Where and how the hand grasps: in-plane centre, closing direction (from the two fingers
    towards the thumb) and axis, the span held, the part's own extent along the closing line."""

    centre: np.ndarray  # (2,)
    closing: np.ndarray  # (2,) unit
    axis: np.ndarray  # (2,) unit, closing rotated +90 degrees
    span: float  # width of the material between the fingers when they close
    part_lo: float  # the part's own extent along ``closing``, from ``centre``
    part_hi: float
    either_side: bool = True  # the thumb may go on either side (``closing``'s sign does not matter)
    foreign: float = 0.0  # share of the contacts on other parts (0..2)
    turned_deg: float = 0.0  # closing direction turned from the part's minor axis
    moved_m: float = 0.0  # how far the centre moved from the part's centre
    notes: list[str] = field(default_factory=list)

    @property
    def part_width(self) -> float:
        return self.part_hi - self.part_lo


def _rot(v: np.ndarray, deg: float) -> np.ndarray:
    a = np.radians(deg)
    c, s = np.cos(a), np.sin(a)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


def place_along_axis(centre: np.ndarray, axis: np.ndarray, part: np.ndarray, samples: Samples,
                     hand: Hand, trim: float) -> tuple[float, tuple[float, float], str | None]:
    """Where along the part's ``axis`` the grasp centre goes: (its offset from ``centre``, the
    range of offsets the hand may slide over to find room for the fingers, a note or None).

    On a part long enough for the pads' footprint (``end_margin`` inside both ends) the centre
    goes as near the object's centre of mass as that allows, and may slide while the footprint
    stays inside; on a shorter part it stays where it is, and may slide while the thumb's pad
    stays on the part. ``part``: (M, 2) the part's in-plane samples. The centre of mass is that
    of the volume under the object's top surface (each sample's area times its height)."""
    if len(part) < 2 or len(samples.coords) == 0:
        return 0.0, (0.0, 0.0), None
    along = (part - centre) @ axis
    lo, hi = (float(x) for x in np.quantile(along, [trim, 1.0 - trim]))
    keep = hand.half_footprint + hand.end_margin
    if hi - lo < 2.0 * keep:
        half = hand.finger_width / 2.0
        rng = (min(0.0, lo + half), max(0.0, hi - half)) if hi - lo > 2 * half else (0.0, 0.0)
        return 0.0, rng, None
    w = samples.areas * np.maximum(samples.heights, 0.0)
    com = float(((samples.coords - centre) @ axis * w).sum() / w.sum()) if w.sum() > 0 else 0.0
    t = float(np.clip(com, lo + keep, hi - keep))
    note = None
    if abs(t) >= 1e-3:
        note = (f"moved {abs(t) * 100:.1f} cm along the part towards the object's centre of mass "
                f"(the pads' {2 * hand.half_footprint * 100:.0f} cm footprint kept "
                f"{hand.end_margin * 100:.1f} cm inside the part's ends)")
    return t, (lo + keep, hi - keep), note


def fit_hand(centre: np.ndarray, minor: np.ndarray, major: np.ndarray, part_width: float, part: np.ndarray,
             samples: Samples, hand: Hand, top: float, trim: float, own: np.ndarray | None = None,
             turn_steps_deg: tuple[float, ...] = (15, -15, 30, -30, 45, -45, 60, -60, 75, -75, 90),
             slide_step: float = 0.005) -> Fit | str:
    """The grasp on a part with centre ``centre``, minor axis ``minor`` (the closing direction the
    part asks for) and width ``part_width`` along it, fitted to the object around it: a
    :class:`Fit`, or why no closing direction works. ``own``: see :func:`span_along`.

    Across the part's minor axis at the planned place along the part (:func:`place_along_axis`)
    when the fingers can land there and press on the part only; else the best of that place,
    the places the hand can slide to along the part (``slide_step`` apart) and the closing
    directions turned by ``turn_steps_deg``: fewest contacts on other parts first, then not
    turned, then the least slide, then the least turn."""
    notes: list[str] = []
    t0, (rlo, rhi), why_moved = place_along_axis(centre, major, part, samples, hand, trim)
    if why_moved:
        notes.append(why_moved)
    shift = float(t0 * (major @ minor))
    interval = (-part_width / 2.0 - shift, part_width / 2.0 - shift)
    c0 = centre + t0 * major
    first = span_along(c0, minor, part, samples, hand, top, trim, part_interval=interval, own=own)
    if not isinstance(first, str) and round(first.foreign, 1) == 0:
        return _fit(c0, minor, first, 0.0, centre, notes)
    options: list[tuple[tuple, np.ndarray, np.ndarray, Span, float, float]] = []
    if not isinstance(first, str):
        options.append(((round(first.foreign, 1), 0, 0.0, 0.0), c0, minor, first, 0.0, 0.0))
    steps = np.arange(rlo, rhi + 1e-9, slide_step) if rhi > rlo else np.zeros(0)
    for t in steps:
        if abs(t - t0) <= slide_step / 2:
            continue
        c = centre + t * major
        r = span_along(c, minor, part, samples, hand, top, trim, part_interval=interval, own=own)
        if not isinstance(r, str):
            options.append(((round(r.foreign, 1), 0, abs(t - t0), 0.0), c, minor, r, float(t - t0), 0.0))
    for deg in turn_steps_deg:
        u = _rot(minor, deg)
        r = span_along(c0, u, part, samples, hand, top, trim, own=own)
        if not isinstance(r, str):
            options.append(((round(r.foreign, 1), 1, 0.0, r.span + 0.01 * abs(deg) / 90.0), c0, u, r, 0.0, deg))
    if not options:
        return f"along the part's minor axis {first}, and no other closing direction leaves the fingers room"
    _, c, u, r, slid, deg = min(options, key=lambda o: o[0])
    at_first = first if isinstance(first, str) else (
        f"the pads would press on another part ({first.foreign / 2 * 100:.0f} % of the contacts)")
    if slid:
        notes.append(f"slid {abs(slid) * 100:.1f} cm along the part to where the fingers can come down "
                     f"on it: at the planned place {at_first}")
    if deg:
        notes.append(f"closing direction turned {deg:+.0f} deg from the part's minor axis: along it {at_first}")
    if r.foreign > 0.05:
        notes.append(f"{r.foreign / 2 * 100:.0f} % of the pads' contacts are on other parts: no place along "
                     "the part avoids them")
    return _fit(c, u, r, deg, centre, notes)


def _fit(c0: np.ndarray, u: np.ndarray, r: Span, deg: float, centre: np.ndarray, notes: list[str]) -> Fit:
    c = c0 + r.offset * u
    if abs(r.offset) >= 0.001:
        notes.append(f"centred on the {r.span * 100:.1f} cm of material between the fingers "
                     f"({abs(r.offset) * 100:.1f} cm along the closing direction)")
    lo, hi = r.part_lo, r.part_hi
    if not r.thumb_positive:
        u, lo, hi = -u, -hi, -lo  # the closing direction points from the two fingers towards the thumb
    if not r.either_side:
        notes.append("the thumb must come down on the side the closing direction points to (the two "
                     "fingers' pads, with the gap between them, land differently)")
    return Fit(centre=c, closing=u, axis=np.array([-u[1], u[0]]), span=r.span, part_lo=lo, part_hi=hi,
               either_side=r.either_side, foreign=r.foreign, turned_deg=deg,
               moved_m=float(np.linalg.norm(c - centre)), notes=notes)
