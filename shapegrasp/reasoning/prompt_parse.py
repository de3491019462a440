"""Read a reasoning conversation back into facts: what the offline backend knows.

The offline backend sees only the chat messages (like any LLM), so it recovers the object,
the task, the graph (node and edge lines of ``render_graph_text``), the gripper width, the
object attributes, which step is asked, and the labels it gave earlier.
"""
from __future__ import annotations

import json
import re
from dataclasses import dataclass, field

_NUM = r"-?\d+(?:\.\d+)?"
_NODE = re.compile(r"^\s*-\s*([A-Za-z_][\w.-]*)\s*:\s*(triangle|rectangle|circle|ellipse)\b(.*)$",
                   re.MULTILINE)
_EDGE = re.compile(rf"^\s*-\s*([\w.-]+)\s*--\s*([\w.-]+)\s*:\s*contact\s+({_NUM})\s*px"
                   rf"(?:\s*\(\s*({_NUM})\s*cm\s*\))?", re.MULTILINE)
_STEP = re.compile(r"Step:\s*(part identification|part labels|task reasoning|task scores)", re.I)
_OBJECT = re.compile(r"^\s*Object:\s*(.+?)\s*$", re.MULTILINE)
_TASK = re.compile(r"^\s*Task:\s*(.+?)\s*$", re.MULTILINE)
_ATTRS = re.compile(r"Object attributes:\s*([^\n(]*)", re.I)
_GRIPPER = re.compile(rf"Gripper maximum opening width:\s*({_NUM})\s*cm", re.I)
_SCORE_RANGE = re.compile(rf"score from\s+({_NUM})\s*(?:\([^)]*\))?\s*to\s+({_NUM})", re.I)

STEPS = ("part identification", "part labels", "task reasoning", "task scores")


@dataclass
class NodeFacts:
    """One node as the graph text states it (cm values None where not printed)."""

    id: str
    shape: str
    aspect_ratio: float = 1.0
    angle_deg: float = 0.0
    centroid: tuple[float, float] = (0.0, 0.0)
    area_px: float = 0.0
    color: str = ""
    length_cm: float | None = None
    width_cm: float | None = None
    area_cm2: float | None = None


@dataclass
class ConversationFacts:
    """Everything the offline reasoner reads from the messages."""

    object_name: str | None = None  # None: withheld ("an object") or absent
    task: str = ""
    nodes: list[NodeFacts] = field(default_factory=list)
    edges: list[tuple[str, str, float]] = field(default_factory=list)  # a, b, contact px
    attributes: list[str] = field(default_factory=list)
    gripper_width_cm: float | None = None
    step: str | None = None  # which step the last user message asks, if it says
    score_range: tuple[float, float] = (0.0, 10.0)
    earlier_labels: dict[str, str] | None = None  # the labels this assistant gave before


def _attr(rest: str, pattern: str) -> list[float] | None:
    m = re.search(pattern, rest)
    return [float(g) for g in m.groups()] if m else None


def parse_node_line(node_id: str, shape: str, rest: str) -> NodeFacts:
    n = NodeFacts(id=node_id, shape=shape)
    if v := _attr(rest, rf"aspect ratio\s+({_NUM})"):
        n.aspect_ratio = max(1.0, v[0])
    if v := _attr(rest, rf"angle\s+({_NUM})\s*deg"):
        n.angle_deg = v[0] % 180.0
    if v := _attr(rest, rf"centroid\s*\(\s*({_NUM})\s*,\s*({_NUM})\s*\)"):
        n.centroid = (v[0], v[1])
    if v := _attr(rest, rf"area\s+({_NUM})\s*px"):
        n.area_px = v[0]
    if m := re.search(r"colou?r\s+([A-Za-z]+)", rest):
        n.color = m.group(1).lower()
    if v := _attr(rest, rf"length\s+({_NUM})\s*cm"):
        n.length_cm = v[0]
    if v := _attr(rest, rf"width\s+({_NUM})\s*cm"):
        n.width_cm = v[0]
    if v := _attr(rest, rf"area\s+({_NUM})\s*cm"):
        n.area_cm2 = v[0]
    return n


def parse_conversation(messages: list[dict[str, str]]) -> ConversationFacts:
    """Facts from the whole conversation; the first mention of the graph wins."""
    facts = ConversationFacts()
    user_text = "\n".join(m.get("content", "") for m in messages if m.get("role") == "user")
    if m := _OBJECT.search(user_text):
        name = m.group(1).strip().strip('"').strip()
        if name.lower() not in ("an object", "object", "unknown", "none", ""):
            facts.object_name = name
    if m := _TASK.search(user_text):
        facts.task = m.group(1).strip().strip('"')
    seen: set[str] = set()
    for m in _NODE.finditer(user_text):
        if m.group(1) in seen:
            continue
        seen.add(m.group(1))
        facts.nodes.append(parse_node_line(m.group(1), m.group(2).lower(), m.group(3)))
    pairs: set[tuple[str, str]] = set()
    for m in _EDGE.finditer(user_text):
        key = tuple(sorted((m.group(1), m.group(2))))
        if key not in pairs:
            pairs.add(key)  # type: ignore[arg-type]
            facts.edges.append((m.group(1), m.group(2), float(m.group(3))))
    for m in _ATTRS.finditer(user_text):
        for a in m.group(1).split(","):
            a = a.strip().strip(".").strip().lower()
            if a and a != "none" and a not in facts.attributes:
                facts.attributes.append(a)
    if m := _GRIPPER.search(user_text):
        facts.gripper_width_cm = float(m.group(1))
    if m := _SCORE_RANGE.search(user_text):
        lo, hi = float(m.group(1)), float(m.group(2))
        if hi > lo:
            facts.score_range = (lo, hi)
    last_user = next((m.get("content", "") for m in reversed(messages) if m.get("role") == "user"), "")
    if m := _STEP.search(last_user):
        facts.step = m.group(1).lower()
    facts.earlier_labels = _earlier_labels(messages, {n.id for n in facts.nodes})
    return facts


def _earlier_labels(messages: list[dict[str, str]], ids: set[str]) -> dict[str, str] | None:
    """The last assistant JSON that maps every node id to a string, if any."""
    from .structured import ReplyError, extract_json_object

    for m in reversed(messages):
        if m.get("role") != "assistant":
            continue
        try:
            data = extract_json_object(m.get("content", ""))
        except ReplyError:
            continue
        if ids and set(data) == ids and all(isinstance(v, str) for v in data.values()):
            return {k: str(v) for k, v in data.items()}
    return None


def schema_kind(schema: dict | None) -> str | None:
    """"labels" or "scores" from a structured-reply JSON schema, else None."""
    if not schema:
        return None
    props = schema.get("properties") or {}
    types = {p.get("type") for p in props.values() if isinstance(p, dict)}
    if types == {"string"}:
        return "labels"
    if types and types <= {"number", "integer"}:
        return "scores"
    return None


def dumps_compact(data: dict) -> str:
    return json.dumps(data, ensure_ascii=False)
