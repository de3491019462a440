"""Convex decompositions (SPEC steps 4-6)."""
from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel

from .base import Artifact


class ConvexPart(BaseModel):
    """One convex part, as seen in the image.

    ``polygon_px`` is the part's convex outline in image pixels [[u, v], ...], counter-
    clockwise, clipped to the object mask. ``vertices_m`` holds the part's 3D convex hull
    vertices (camera frame, metres) when the decomposition was made in 3D, else None.
    """

    polygon_px: list[tuple[float, float]]
    area_px: float
    vertices_m: list[tuple[float, float, float]] | None = None


class ThresholdTrial(BaseModel):
    """One step of the threshold search: a CoACD run at ``gamma``, or (``gamma`` None) a
    decision made without CoACD, such as the 3D convexity gate; ``note`` says what happened."""

    gamma: float | None
    n_parts: int  # all parts CoACD returned (the parts the step produced without CoACD)
    n_meaningful: int  # parts at least `min_part_fraction` of the object's area
    note: str = ""


class Decomposition(Artifact):
    """The result of one decomposer (2D or 3D) after its threshold search.

    ``available`` is False when this branch could not run (e.g. no valid depth for 3D);
    ``reason`` then says why, and the selector decides what to do with that. ``gamma`` is
    the threshold the parts came from; None when no CoACD run made them (the 3D convexity
    gate: ``trials`` and ``reason`` say so).
    """

    source: Literal["2d", "3d"]
    parts: list[ConvexPart] = []
    gamma: float | None = None
    trials: list[ThresholdTrial] = []
    available: bool = True
    reason: str = ""
    cached: bool = False

    @property
    def n_parts(self) -> int:
        return len(self.parts)

    def summary(self) -> dict[str, Any]:
        return {"available": self.available, "gamma": self.gamma, "n_parts": self.n_parts,
                "reason": self.reason, "cached": self.cached,
                "trials": [t.model_dump() for t in self.trials]}


class SelectedDecomposition(Artifact):
    """The decomposition the selector chose (C*), with the reason in words."""

    source: Literal["2d", "3d"]
    parts: list[ConvexPart]
    gamma: float | None
    reason: str
    candidates: dict[str, dict[str, Any]] = {}  # "2d"/"3d" -> Decomposition.summary()

    @property
    def n_parts(self) -> int:
        return len(self.parts)

    def result_fields(self) -> dict[str, Any]:
        return {"decomposition": {"source": self.source, "gamma": self.gamma,
                                  "n_parts": self.n_parts, "reason": self.reason,
                                  "candidates": self.candidates}}
