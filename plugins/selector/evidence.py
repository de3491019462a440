"""A selector that also weighs evidence the paper's rule ignores (``selector=evidence``)."""
from __future__ import annotations

from pydantic import Field

from shapegrasp.artifacts import Decomposition, ObjectPoints, SelectedDecomposition
from shapegrasp.decomposition.layout_evidence import EvidenceSettings, compare_layouts
from shapegrasp.registry import register
from shapegrasp_plugins.selector.heuristic import HeuristicSelector


@register("evidence")
class EvidenceSelector(HeuristicSelector):
    """The paper's rule first (``heuristic``: C3D needs at most ``omega`` parts and depth
    confidence at least ``alpha``, else C2D), unchanged. When it picks C3D and a 2D layout is
    there to compare with, both layouts are scored
    (:func:`shapegrasp.decomposition.layout_evidence.compare_layouts`): a part is *suspect*
    when no part of the other layout matches it (IoU >= ``match_iou``) and it is a sliver
    (``sliver_aspect``) or, in 3D, its footprint runs along the camera's line of sight
    (``los_*``); a layout with ``count_gap`` more parts than the other while they agree
    poorly (``min_agreement``) counts one more. C2D is taken instead when 3D has more
    suspects than 2D, i.e. when the 3D layout looks like a viewing artefact the mask's
    outline does not show; and (``distrust_unsplit_3d``) when 3D is one part only because its
    search found no split while 2D has several. The reason gives the evidence; ``candidates``
    holds it in full."""

    class Params(HeuristicSelector.Params):
        match_iou: float = Field(0.5, gt=0, le=1, description=(
            "a part is supported when a part of the other layout overlaps it with at least this IoU"))
        sliver_aspect: float = Field(0.25, gt=0, lt=1, description=(
            "a part is a sliver when its image polygon's minimum rotated rectangle is at most this wide "
            "for its length"))
        los_elongation: float = Field(2.5, ge=1, description=(
            "a 3D part runs along the line of sight when its footprint on the support plane is at least "
            "this many times as long as wide and ..."))
        los_angle_deg: float = Field(20.0, gt=0, le=90, description=(
            "... its long axis is within this angle of the viewing ray's direction on the plane"))
        min_view_tilt_deg: float = Field(15.0, ge=0, lt=90, description=(
            "the line-of-sight test applies only when the ray at the part is at least this far from the "
            "plane's normal (a camera looking straight down has no line of sight on the table)"))
        count_gap: int = Field(3, ge=1, description=(
            "a layout with at least this many more parts than the other is over-split when they agree poorly"))
        min_agreement: float = Field(0.5, ge=0, le=1, description=(
            "layouts agree poorly below this area-weighted mean of every part's best IoU with the other layout"))
        distrust_unsplit_3d: bool = Field(True, description=(
            "take 2D when 3D is one part only because its gamma search found no split (CoACD ran: the solid "
            "was not convex enough for the convexity gate) while 2D has several parts: a thin part the "
            "voxel solid could not resolve (a shaft, a slim handle) rather than a whole object"))

    def run(self, parts_2d: Decomposition | None, parts_3d: Decomposition | None,
            object_points: ObjectPoints) -> SelectedDecomposition:
        paper = super().run(parts_2d, parts_3d, object_points)
        if paper.source == "2d" or parts_2d is None or not parts_2d.available or not parts_2d.parts:
            why = "" if paper.source == "2d" else "; no 2D layout to compare with"
            return paper.model_copy(update={"reason": f"{paper.reason} (the paper's rule){why}"})
        p = self.params
        if (p.distrust_unsplit_3d and parts_3d is not None and parts_3d.n_parts == 1 and parts_3d.gamma is not None
                and parts_2d.n_parts >= 2):
            return SelectedDecomposition(source="2d", parts=list(parts_2d.parts), gamma=parts_2d.gamma,
                                         reason=f"2D: the paper's rule allows 3D ({paper.reason[4:]}) but 3D kept "
                                                f"the object whole because no gamma down to {parts_3d.gamma:g} split "
                                                f"its solid (not convex enough to be one part), while 2D has "
                                                f"{parts_2d.n_parts} parts", candidates=paper.candidates)
        ev = compare_layouts(parts_2d.parts, parts_3d.parts, object_points.support_plane, EvidenceSettings(
            match_iou=p.match_iou, sliver_aspect=p.sliver_aspect, los_elongation=p.los_elongation,
            los_angle_deg=p.los_angle_deg, min_view_tilt_deg=p.min_view_tilt_deg, count_gap=p.count_gap,
            min_agreement=p.min_agreement))
        s2, s3 = ev.suspects("2d"), ev.suspects("3d")
        layouts = (f"layouts agree {ev.agreement:.2f} ({parts_3d.n_parts} 3D vs {parts_2d.n_parts} 2D parts); "
                   f"3D: {ev.describe('3d')}; 2D: {ev.describe('2d')}")
        candidates = {k: dict(v) for k, v in paper.candidates.items()}
        candidates.setdefault("3d", {})["evidence"] = ev.summary()
        if s3 > s2:
            return SelectedDecomposition(source="2d", parts=list(parts_2d.parts), gamma=parts_2d.gamma,
                                         reason=f"2D: the paper's rule allows 3D ({paper.reason[4:]}) but 3D has "
                                                f"more suspect parts ({s3} > {s2}): {layouts}",
                                         candidates=candidates)
        return paper.model_copy(update={"reason": f"{paper.reason}; 3D has no more suspect parts than 2D "
                                                  f"({s3} <= {s2}): {layouts}", "candidates": candidates})
