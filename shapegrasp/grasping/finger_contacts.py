"""The hand and the object in the support plane, and where the hand's pads meet material when
it closes along one direction (:func:`span_along`).

The model (the pads' bands, their landing zones, the span held) is described in
:mod:`shapegrasp.grasping.hand_fit`, which fits the hand with these pieces.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..shapes.metric import robust_extent


@dataclass(frozen=True)
class Hand:
    """What of the hand a top-down grasp must leave room for (metres)."""

    max_opening: float  # the widest the hand opens (between the pads)
    finger_width: float = 0.02  # a pad's width, along the part's axis
    finger_thickness: float = 0.016  # a finger's thickness, along the closing direction
    finger_spread: float = 0.05  # the two fingers' centres apart along the axis (the thumb midway)
    clearance: float = 0.003  # free space a landing finger needs beyond its outer face
    reach: float = 0.035  # how far below the part's top the open fingertips come down
    end_margin: float = 0.005  # the pads' footprint stays this far inside the part's ends

    @property
    def half_footprint(self) -> float:
        """Half the length along the part's axis that the pads cover."""
        return self.finger_spread / 2.0 + self.finger_width / 2.0


@dataclass(frozen=True)
class Samples:
    """The object's top surface, sampled: in-plane coordinates, heights, footprint areas and the
    graph node each sample's pixel lies in (-1: none)."""

    coords: np.ndarray  # (N, 2)
    heights: np.ndarray  # (N,)
    areas: np.ndarray  # (N,)
    cell: float  # typical sample spacing, m
    node: np.ndarray | None = None  # (N,) int
    # other things standing on the table near the object (neighbours, not in its mask): in-plane
    # coordinates (M, 2) and heights (M,); the fingers must not come down or close on them
    neighbour_coords: np.ndarray | None = None
    neighbour_heights: np.ndarray | None = None


@dataclass(frozen=True)
class Span:
    """The hand closed along one direction at one place: the centre's offset along the closing
    direction, the span held, the part's own interval (from the new centre), the thumb's side,
    and the share of the two sides' contacts that fall on other parts (0..2)."""

    offset: float
    span: float
    part_lo: float
    part_hi: float
    thumb_positive: bool
    either_side: bool = True  # the thumb may go on either side (the hold is the same)
    foreign: float = 0.0


def _runs(values: np.ndarray, bin_m: float, bridge: int = 2) -> list[tuple[float, float]]:
    """Occupied intervals of 1D samples: bins of ``bin_m`` holding a sample, gaps of up to
    ``bridge`` empty bins closed (depth holes), as (lo, hi) in metres."""
    if len(values) == 0:
        return []
    k = np.floor(values / bin_m).astype(np.int64)
    k0 = int(k.min())
    occ = np.flatnonzero(np.bincount(k - k0))
    runs, start, prev = [], occ[0], occ[0]
    for i in occ[1:]:
        if i - prev > bridge + 1:
            runs.append((start, prev))
            start = i
        prev = i
    runs.append((start, prev))
    return [((a + k0) * bin_m, (b + k0 + 1) * bin_m) for a, b in runs]


def _side_band(v: np.ndarray, hand: Hand, thumb: bool) -> np.ndarray:
    """Which samples (``v``: along the part's axis, from the centre) the thumb / the two fingers
    sweep (the pads' own width: the hand is placed along the axis by the part's outline)."""
    half = hand.finger_width / 2.0
    if thumb:
        return np.abs(v) <= half
    return np.abs(np.abs(v) - hand.finger_spread / 2.0) <= half


def span_along(centre: np.ndarray, closing: np.ndarray, part: np.ndarray, samples: Samples, hand: Hand,
               top: float, trim: float, part_interval: tuple[float, float] | None = None,
               own: np.ndarray | None = None) -> Span | str:
    """The open hand centred near ``centre`` closing along ``closing`` (see the module docstring):
    a :class:`Span`, or why the hand cannot close there.

    ``part_interval`` (lo, hi) along ``closing`` relative to ``centre``: the part's own extent
    (default: its samples' robust extent about ``centre``). ``own``: (N,) which samples are of
    the part (or parts of its name); the others are other parts' (default: all the part's).
    Of the thumb's two possible sides the one whose contacts fall less on other parts, then the
    narrower hold, then the + side, is taken."""
    axis = np.array([-closing[1], closing[0]])
    if part_interval is None:
        w = robust_extent(part @ closing - centre @ closing, trim, samples.cell)
        part_interval = (-w / 2.0, w / 2.0)
    plo, phi = part_interval
    high = samples.heights >= max(top - hand.reach, 0.002)
    rel = samples.coords[high] - centre
    u, v = rel @ closing, rel @ axis
    other = np.zeros(len(u), bool) if own is None else ~np.asarray(own, bool)[high]
    bin_m = max(samples.cell, 0.001)
    tol = 2.0 * bin_m  # the part's own samples reach a little past its trimmed extent
    bands = {thumb: _side_band(v, hand, thumb) for thumb in (True, False)}
    runs = {thumb: _runs(u[sel], bin_m) for thumb, sel in bands.items()}
    found: list[Span] = []
    why = ""
    for thumb_positive in (True, False):
        r = _close(plo, phi, runs[thumb_positive], runs[not thumb_positive], hand, tol)
        if isinstance(r, str):
            why = why or r
            continue
        c, lo, hi = r
        blocked = _neighbour_in_the_way(samples, centre, closing, axis, c, lo, hi, hand, top, thumb_positive)
        if blocked:
            why = why or blocked
            continue
        plus, minus = bands[thumb_positive], bands[not thumb_positive]
        foreign = (_share(other, plus & (u >= hi - 2 * tol) & (u <= hi + tol))
                   + _share(other, minus & (u <= lo + 2 * tol) & (u >= lo - tol)))
        found.append(Span(offset=c, span=hi - lo, part_lo=plo - c, part_hi=phi - c,
                          thumb_positive=thumb_positive, foreign=foreign))
    if not found:
        return why
    same = len(found) == 2 and abs(found[0].span - found[1].span) <= 1e-3 \
        and abs(found[0].offset - found[1].offset) <= 1e-3 and abs(found[0].foreign - found[1].foreign) < 0.05
    best = min(found, key=lambda x: (round(x.foreign, 1), x.span + (0.0 if x.thumb_positive else 1e-3)))
    return Span(best.offset, best.span, best.part_lo, best.part_hi, best.thumb_positive, either_side=same,
                foreign=best.foreign)


def _neighbour_in_the_way(samples: Samples, centre: np.ndarray, closing: np.ndarray, axis: np.ndarray, c: float,
                          lo: float, hi: float, hand: Hand, top: float, thumb_positive: bool,
                          min_samples: int = 3) -> str:
    """Why a neighbouring object stops the hand holding [lo, hi] (centred at ``c`` along
    ``closing``), or "": its material higher than the open fingertips come down, in a pad's band,
    between where the pads land (out to the far edge of their landing zone) and the held span."""
    if samples.neighbour_coords is None or len(samples.neighbour_coords) == 0:
        return ""
    rel = samples.neighbour_coords - centre
    u, v = rel @ closing, rel @ axis
    high = samples.neighbour_heights >= max(top - hand.reach, 0.002)
    out = hand.max_opening / 2.0 + hand.finger_thickness + hand.clearance
    plus = _side_band(v, hand, thumb_positive) & (u > hi) & (u <= c + out)
    minus = _side_band(v, hand, not thumb_positive) & (u < lo) & (u >= c - out)
    hit = high & (plus | minus)
    if int(hit.sum()) < min_samples:
        return ""
    return (f"a neighbouring object ({samples.neighbour_heights[hit].max() * 100:.1f} cm high) stands where "
            "the fingers come down")


def _share(flags: np.ndarray, sel: np.ndarray) -> float:
    n = int(sel.sum())
    return float(flags[sel].sum()) / n if n else 0.0


def _close(lo: float, hi: float, plus: list[tuple[float, float]], minus: list[tuple[float, float]],
           hand: Hand, tol: float) -> tuple[float, float, float] | str:
    """(centre, lo, hi) of what the hand holds, grown from the part's [lo, hi]: the pad(s) on the
    + side meet the outermost of the ``plus`` material (their band's) out to the far edge of their
    landing zone, those on the - side the ``minus`` material, and the centre follows; or why
    the hand cannot close there."""
    out = hand.max_opening / 2.0 + hand.finger_thickness + hand.clearance
    for _ in range(len(plus) + len(minus) + 2):
        c = (lo + hi) / 2.0
        if hi - lo > hand.max_opening:
            return (f"the material between the fingers would be {(hi - lo) * 100:.1f} cm wide "
                    f"(the gripper opens {hand.max_opening * 100:.1f} cm)")
        new_hi = max([hi] + [b for a, b in plus if b > hi + tol and a < c + out])
        new_lo = min([lo] + [a for a, b in minus if a < lo - tol and b > c - out])
        if new_hi == hi and new_lo == lo:
            return c, lo, hi
        lo, hi = new_lo, new_hi
    return "the fingers find no free place to land"
