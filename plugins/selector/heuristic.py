"""The paper's selection heuristic h(C2D, C3D) (Sec. III-B.1)."""
from __future__ import annotations

from pydantic import Field

from shapegrasp.artifacts import Decomposition, ObjectPoints, SelectedDecomposition
from shapegrasp.errors import StageError
from shapegrasp.registry import register
from shapegrasp.stage_kinds import DecompositionSelector


@register("heuristic")
class HeuristicSelector(DecompositionSelector):
    """C* = C3D when the 3D decomposition is available, has at most ``omega`` parts and
    the depth confidence is at least ``alpha``; otherwise C2D. The reason says which
    condition decided."""

    class Params(DecompositionSelector.Params):
        omega: int = Field(10, ge=1, description="most parts a 3D decomposition may have to be chosen")
        alpha: float = Field(0.85, ge=0, le=1, description="least depth confidence for choosing 3D")

    def run(self, parts_2d: Decomposition | None, parts_3d: Decomposition | None,
            object_points: ObjectPoints) -> SelectedDecomposition:
        p = self.params
        candidates = {d.source: d.summary() for d in (parts_2d, parts_3d) if d is not None}
        conf = float(object_points.depth_confidence)
        against: list[str] = []
        if parts_3d is None:
            against.append("no 3D decomposer ran")
        elif not parts_3d.available:
            against.append(f"3D unavailable: {parts_3d.reason}")
        else:
            if parts_3d.n_parts > p.omega:
                against.append(f"3D had {parts_3d.n_parts} parts > omega={p.omega}")
            if conf < p.alpha:
                against.append(f"depth confidence {conf:.2f} < alpha={p.alpha:g}")
        if not against:
            chosen = parts_3d
            reason = (f"3D: {parts_3d.n_parts} parts <= omega={p.omega} and depth confidence "
                      f"{conf:.2f} >= alpha={p.alpha:g}")
        else:
            if parts_2d is None or not parts_2d.available:
                why = "no 2D decomposer ran" if parts_2d is None else f"2D unavailable: {parts_2d.reason}"
                raise StageError(f"the heuristic rejects 3D ({'; '.join(against)}) but {why}; "
                                 f"run both decomposers (decomp=both or decomp=heuristic) or force one (decomp=2d / decomp=3d)")
            chosen = parts_2d
            reason = "2D: " + "; ".join(against)
        return SelectedDecomposition(source=chosen.source, parts=list(chosen.parts), gamma=chosen.gamma,
                                     reason=reason, candidates=candidates)
