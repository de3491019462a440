"""The concavity-threshold search shared by the 2D and 3D decomposers (SPEC step 5).

Start at ``gamma_start`` and lower by ``step`` (the last try is ``floor`` itself) until
CoACD gives at least ``min_parts`` parts of meaningful size (``min_part_fraction`` of the
object's area). Every gamma tried is recorded. Parts below the meaningful size are merged
into the neighbour they touch most, or dropped when isolated (see ``fold_small_parts``).

A decomposer may pass a ``gate``: called before the loop, it returns parts made without
CoACD (the 3D decomposer's convexity gate: a convex solid is one part) with a note, or
None to search as usual. A gated result is recorded as one trial with ``gamma`` None.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Optional

from ..artifacts import ConvexPart, ThresholdTrial
from ..errors import ConfigError
from .part_polygons import Candidate, fold_small_parts, to_convex_parts


@dataclass
class SearchOutcome:
    parts: list[ConvexPart]
    gamma: float | None  # None: the gate answered, no CoACD run
    trials: list[ThresholdTrial]
    reason: str
    cached: bool  # every CoACD result came from the cache
    n_raw: int = 0


def gamma_schedule(start: float, step: float, floor: float) -> list[float]:
    """start, start - step, ... while above floor, then floor itself."""
    if not (0 < floor <= start) or step <= 0:
        raise ConfigError(f"threshold search needs 0 < floor <= gamma_start and step > 0 "
                          f"(got gamma_start={start}, step={step}, floor={floor})")
    out: list[float] = []
    i = 0
    while True:
        g = round(start - i * step, 6)
        if g <= floor + 1e-9:
            break
        out.append(g)
        i += 1
    out.append(round(floor, 6))
    return out


Gate = Callable[[], Optional[tuple[list[Candidate], str]]]


def search_threshold(decompose: Callable[[float], tuple], *, object_area: float, shape, gamma_start: float,
                     step: float, floor: float, min_parts: int, min_part_fraction: float,
                     gate: Gate | None = None) -> SearchOutcome:
    """Run ``decompose(gamma) -> (candidates, n_coacd_parts, from_cache[, note])`` down the
    schedule, unless ``gate()`` answers first (see the module's docstring)."""
    schedule = gamma_schedule(gamma_start, step, floor)
    limit = min_part_fraction * object_area
    gated = gate() if gate is not None else None
    if gated is not None:
        return _gated(*gated, object_area=object_area, shape=shape, min_part_fraction=min_part_fraction)
    trials: list[ThresholdTrial] = []
    all_cached = True
    pct = f"{min_part_fraction:.0%}"
    for gamma in schedule:
        cands, n_raw, hit, *note = decompose(gamma)
        all_cached &= hit
        n_meaningful = sum(c.polygon.area >= limit for c in cands)
        trials.append(ThresholdTrial(gamma=gamma, n_parts=n_raw, n_meaningful=n_meaningful,
                                     note=note[0] if note else ""))
        if n_meaningful >= min_parts:
            break
    kept, tail = _fold(cands, object_area, min_part_fraction, shape)
    if n_meaningful >= min_parts:
        reason = f"gamma {gamma:g} gave {len(kept)} parts of at least {pct} of the object's area{tail}"
    else:
        reason = (f"no gamma from {gamma_start:g} down to the floor {floor:g} gave {min_parts} parts of at "
                  f"least {pct} of the object's area; kept {len(kept)} part{'s' * (len(kept) != 1)} at "
                  f"gamma {gamma:g}{tail}")
    return SearchOutcome(to_convex_parts(kept), gamma, trials, reason, all_cached, n_raw)


def _gated(cands: list[Candidate], note: str, *, object_area: float, shape,
           min_part_fraction: float) -> SearchOutcome:
    limit = min_part_fraction * object_area
    n_meaningful = sum(c.polygon.area >= limit for c in cands)
    kept, tail = _fold(cands, object_area, min_part_fraction, shape)
    trial = ThresholdTrial(gamma=None, n_parts=len(cands), n_meaningful=n_meaningful, note=note)
    reason = f"{note}: {len(kept)} part{'s' * (len(kept) != 1)}, no CoACD run{tail}"
    return SearchOutcome(to_convex_parts(kept), None, [trial], reason, False, len(cands))


def _fold(cands: list[Candidate], object_area: float, min_part_fraction: float, shape) -> tuple[list[Candidate], str]:
    """The parts after folding in the small ones, and the words for what was folded."""
    kept, merged, dropped = fold_small_parts(cands, object_area, min_part_fraction, shape)
    extra = []
    if merged:
        extra.append(f"{merged} smaller part{'s' * (merged > 1)} merged into a neighbour")
    if dropped:
        extra.append(f"{dropped} isolated fragment{'s' * (dropped > 1)} dropped")
    return kept, f" ({'; '.join(extra)})" if extra else ""
