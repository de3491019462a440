"""The offline reasoner's view of one conversation, and the role names it gives from geometry alone.

Kept apart from the reasoning (``reasoner.py``) and the scoring (``scoring.py``) so that both
import it and neither imports the other.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from ..task_reading import PartVocabulary, TaskReading
from .conversation import ConversationFacts
from .geometry import NodeGeometry
from .knowledge import Category

GEOMETRIC_ROLES = {  # unknown objects: geometric role -> suitability per task type
    "main body": {"use": 5, "handover": 7, "pickup": 8, "clean": 5},
    "elongated handle-like part": {"use": 8, "handover": 6, "pickup": 7, "clean": 8},
    "end part": {"use": 4, "handover": 5, "pickup": 5, "clean": 4},
    "middle part": {"use": 5, "handover": 5, "pickup": 6, "clean": 5},
    "small protrusion": {"use": 1, "handover": 1, "pickup": 1, "clean": 1},
}


@dataclass
class Analysis:
    """The offline reasoner's view of one conversation."""

    facts: ConversationFacts
    geoms: list[NodeGeometry]
    category: Category | None
    labels: dict[str, str] = field(default_factory=dict)
    fit: dict[str, float] = field(default_factory=dict)  # node -> compatibility with its label
    task_type: str = "pickup"
    task_phrase: str | None = None
    intent: TaskReading | None = None
    vocab: PartVocabulary | None = None
    placed: bool = True  # False: the task reader could not tell what the task asks
    scores10: dict[str, float] = field(default_factory=dict)  # 0..10
    reasons: dict[str, str] = field(default_factory=dict)
    decisions: list[str] = field(default_factory=list)  # the reading of the task and what followed
    notes: list[str] = field(default_factory=list)
    shape_rules: list[str] = field(default_factory=list)  # an unknown object: the shape rules that named its nodes


def geometric_label(g: NodeGeometry) -> str:
    """A role name from geometry alone, for objects the knowledge does not cover."""
    if g.size_rank == 0:
        return "main body"
    if g.rel_area < 0.05:
        return "small protrusion"
    if g.elongation >= 3.0:
        return "elongated handle-like part"
    if g.endness > 0.6:
        return "end part"
    return "middle part"


def geometric_labels(geoms: list[NodeGeometry]) -> dict[str, str]:
    """Role names from geometry alone for every node."""
    return {g.id: geometric_label(g) for g in geoms}
