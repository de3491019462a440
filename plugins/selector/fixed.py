"""Force one decomposition branch (``decomp=2d`` / ``decomp=3d``)."""
from __future__ import annotations

from typing import Literal

from pydantic import Field

from shapegrasp.artifacts import Decomposition, ObjectPoints, SelectedDecomposition
from shapegrasp.errors import StageError
from shapegrasp.registry import register
from shapegrasp.stage_kinds import DecompositionSelector


@register("fixed")
class FixedSelector(DecompositionSelector):
    """C* = the decomposition named by ``source``; fails clearly when that branch did not
    run or could not produce parts (e.g. ``decomp=3d`` on a frame without valid depth)."""

    class Params(DecompositionSelector.Params):
        source: Literal["2d", "3d"] = Field("2d", description="which decomposition to use: 2d or 3d")

    def run(self, parts_2d: Decomposition | None, parts_3d: Decomposition | None,
            object_points: ObjectPoints) -> SelectedDecomposition:
        src = self.params.source
        chosen = parts_2d if src == "2d" else parts_3d
        candidates = {d.source: d.summary() for d in (parts_2d, parts_3d) if d is not None}
        other = "3d" if src == "2d" else "2d"
        if chosen is None:
            raise StageError(f"selector.source={src} but no {src.upper()} decomposer ran; "
                             f"use decomp={src} (which configures it) or selector.source={other}")
        if not chosen.available:
            raise StageError(f"decomp={src} was forced but the {src.upper()} decomposition is unavailable: "
                             f"{chosen.reason}; use decomp={other} or decomp=both")
        return SelectedDecomposition(source=src, parts=list(chosen.parts), gamma=chosen.gamma,
                                     reason=f"forced by selector.source={src}", candidates=candidates)
