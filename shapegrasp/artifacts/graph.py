"""The shape graph G (SPEC step 7)."""
from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel

from .base import Artifact

ShapeKind = Literal["triangle", "rectangle", "circle", "ellipse"]


class ShapeNode(BaseModel):
    """One part of the object as a shape primitive with its attributes.

    Angles are degrees in [0, 180) in image coordinates (u right, v down), measured for
    the long side / major axis. Metric attributes are None when depth is unavailable.
    """

    id: str  # stable id: "<shape><index>", e.g. "rect0", "ellipse1"
    shape: ShapeKind
    polygon_px: list[tuple[float, float]]  # the part's convex outline
    primitive: dict[str, Any]  # the fitted primitive's parameters (center, size, vertices, ...)
    centroid_px: tuple[float, float]
    area_px: float
    aspect_ratio: float
    angle_deg: float
    color: str
    area_cm2: float | None = None
    length_cm: float | None = None
    width_cm: float | None = None
    label: str | None = None  # semantic part name, set by the reasoner


class ShapeEdge(BaseModel):
    """Two parts that touch or overlap; ``length_px`` is the length of their contact."""

    a: str
    b: str
    length_px: float
    length_cm: float | None = None


class ShapeGraph(Artifact):
    """Nodes and edges of the object graph, plus object-level attributes for the prompt."""

    nodes: list[ShapeNode]
    edges: list[ShapeEdge] = []
    object_attributes: list[str] = []
    metric: bool = False  # True when cm attributes come from depth
    notes: list[str] = []  # e.g. parts of the decomposition that were skipped, and why

    def node(self, node_id: str) -> ShapeNode:
        for n in self.nodes:
            if n.id == node_id:
                return n
        raise KeyError(node_id)

    @property
    def node_ids(self) -> list[str]:
        return [n.id for n in self.nodes]

    def result_fields(self) -> dict[str, Any]:
        return {"nodes": [n.model_dump() for n in self.nodes],
                "edges": [e.model_dump() for e in self.edges],
                "graph": {"metric": self.metric, "notes": list(self.notes)}}
