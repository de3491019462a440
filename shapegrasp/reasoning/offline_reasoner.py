"""Deterministic commonsense reasoning over a parsed shape graph (the ``offline`` LLM).

Parts: each category's expected parts (``knowledge.yaml``) are matched softly against the
nodes' geometry (size share, elongation, position along the main axis, relative width,
orientation, shape, colour); every required part first gets its best node (an optimal
assignment), then each remaining node takes its best-matching part, preferring the part
of a touching node. Unknown objects get geometric role names.

Tasks: the task's type (use / hand over / pick up / clean, or a category's own) picks the
category's suitability table (or role defaults); hazards, a hot object, a part wider than
the gripper, and tiny parts lower the score.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import linear_sum_assignment

from .geometry import NodeGeometry, analyse
from .knowledge import Category, Knowledge, PartKnowledge, load_knowledge
from .prompt_parse import ConversationFacts

GEOMETRIC_ROLES = {  # unknown objects: geometric role -> suitability per task type
    "main body": {"use": 5, "handover": 7, "pickup": 8, "clean": 5},
    "elongated handle-like part": {"use": 8, "handover": 6, "pickup": 7, "clean": 8},
    "end part": {"use": 4, "handover": 5, "pickup": 5, "clean": 4},
    "middle part": {"use": 5, "handover": 5, "pickup": 6, "clean": 5},
    "small protrusion": {"use": 1, "handover": 1, "pickup": 1, "clean": 1},
}


def _range_match(x: float, rng: tuple[float, float]) -> float:
    lo, hi = rng
    if lo <= x <= hi:
        return 1.0
    d = math.log(max(lo, 1e-9) / max(x, 1e-9)) if x < lo else math.log(max(x, 1e-9) / max(hi, 1e-9))
    return math.exp(-2.0 * d)


def compatibility(g: NodeGeometry, p: PartKnowledge, max_rel_area: float) -> float:
    """How well a node's geometry fits a part's signature, 0..1."""
    terms: list[tuple[float, float]] = []
    if p.area:
        terms.append((2.0, _range_match(g.rel_area, p.area)))
    if p.elongation:
        terms.append((2.0, _range_match(g.elongation, p.elongation)))
    if p.position == "end":
        terms.append((1.0, g.endness))
    elif p.position == "middle":
        terms.append((1.0, 1.0 - g.endness))
    if p.width == "narrow":
        terms.append((1.0, 1.0 - g.width_rel))
    elif p.width == "wide":
        terms.append((1.0, g.width_rel))
    if p.across is not None:
        terms.append((1.5, g.across if p.across else 1.0 - g.across))
    if p.shapes:
        terms.append((0.5, 1.0 if g.shape in p.shapes else 0.0))
    if p.colors and g.color:
        terms.append((1.0, 1.0 if g.color in p.colors else 0.0))
    if p.largest:
        terms.append((1.0, 1.0 if g.size_rank == 0 else g.rel_area / max(max_rel_area, 1e-9)))
    if not terms:
        return 0.5
    return sum(w * v for w, v in terms) / sum(w for w, _ in terms)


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
    scores10: dict[str, float] = field(default_factory=dict)  # 0..10
    reasons: dict[str, str] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)


def assign_parts(geoms: list[NodeGeometry], cat: Category) -> tuple[dict[str, str], dict[str, float]]:
    """Label every node with one of the category's parts."""
    if not geoms:
        return {}, {}
    max_rel = max(g.rel_area for g in geoms)
    comp = np.array([[compatibility(g, p, max_rel) for p in cat.parts] for g in geoms])
    required = [j for j, p in enumerate(cat.parts) if p.required] or list(range(len(cat.parts)))
    labels: dict[str, str] = {}
    fit: dict[str, float] = {}
    rows, cols = linear_sum_assignment(-comp[:, required])
    for r, c in zip(rows, cols):
        j = required[c]
        labels[geoms[r].id] = cat.parts[j].name
        fit[geoms[r].id] = float(comp[r, j])
    # Remaining nodes, most confident first, join their best part (a touching node's part
    # gets a small bonus: parts are usually contiguous).
    todo = [i for i, g in enumerate(geoms) if g.id not in labels]
    while todo:
        best = None
        for i in todo:
            g = geoms[i]
            neigh = {labels[n] for n in g.neighbours if n in labels}
            for j, p in enumerate(cat.parts):
                v = comp[i, j] + (0.1 if p.name in neigh else 0.0)
                if best is None or v > best[0] + 1e-12:
                    best = (v, i, j)
        _, i, j = best  # type: ignore[misc]
        labels[geoms[i].id] = cat.parts[j].name
        fit[geoms[i].id] = float(comp[i, j])
        todo.remove(i)
    return {g.id: labels[g.id] for g in geoms}, fit


def geometric_labels(geoms: list[NodeGeometry]) -> dict[str, str]:
    """Role names from geometry alone, for objects the knowledge does not cover."""
    out = {}
    for g in geoms:
        if g.size_rank == 0:
            out[g.id] = "main body"
        elif g.rel_area < 0.05:
            out[g.id] = "small protrusion"
        elif g.elongation >= 3.0:
            out[g.id] = "elongated handle-like part"
        elif g.endness > 0.6:
            out[g.id] = "end part"
        else:
            out[g.id] = "middle part"
    return out


def analyse_conversation(facts: ConversationFacts, knowledge: Knowledge | None = None) -> Analysis:
    """Parts and task scores (0..10) for the conversation's graph, object and task."""
    kb = knowledge or load_knowledge()
    geoms, _ = analyse(facts.nodes, facts.edges)
    cat = kb.category(facts.object_name)
    a = Analysis(facts=facts, geoms=geoms, category=cat)
    if cat is not None:
        a.labels, a.fit = assign_parts(geoms, cat)
    else:
        a.labels = geometric_labels(geoms)
    if facts.earlier_labels:  # the chain's own stage-2 answer is what the scores must follow
        a.labels = {g.id: facts.earlier_labels.get(g.id, a.labels.get(g.id, "")) for g in geoms}
    ttype, phrase = kb.task_type(facts.task, cat)
    if ttype is None:
        a.notes.append(f"task {facts.task!r} matches no known kind of task; treated as picking it up")
        ttype = "pickup"
    a.task_type, a.task_phrase = ttype, phrase
    _score(a, kb)
    return a


def _score(a: Analysis, kb: Knowledge) -> None:
    base_type = a.task_type if a.task_type in kb.role_defaults else "use"
    hot = "hot" in a.facts.attributes
    cat = a.category
    table = None
    if cat is not None:
        if hot and f"{a.task_type}+hot" in cat.tasks:
            table = cat.tasks[f"{a.task_type}+hot"]
        else:
            table = cat.tasks.get(a.task_type)
    grip_w = a.facts.gripper_width_cm
    for g in a.geoms:
        label = a.labels.get(g.id, "")
        part = cat.part(label) if cat is not None else None
        why: list[str] = []
        if part is not None and table is not None and part.name in table:
            s = table[part.name]
            what = f"the {part.name} ({part.why})" if part.why else f"the {part.name}"
            why.append(f"{what} is {_word(s)} for this task")
        elif part is not None:
            s = kb.role_defaults[base_type].get(part.role, 4)
            why.append(f"as a {part.role} part it is {_word(s)} for this task")
            for hz in part.hazards:
                cap = kb.hazard_caps.get(hz, {}).get(base_type)
                if cap is not None and s > cap:
                    s = cap
                    why.append(f"it is {hz}")
        else:
            role = label if label in GEOMETRIC_ROLES else geometric_labels([g])[g.id]
            s = GEOMETRIC_ROLES[role].get(base_type, 4)
            why.append(f"judged from its geometry only ({role})")
        if part is not None and hot and part.heats and not (cat and f"{a.task_type}+hot" in cat.tasks):
            cap = kb.hazard_caps.get("hot", {}).get(base_type, 0)
            if s > cap:
                s = cap
                why.append("it is the part that is hot")
        if grip_w is not None and g.width_cm is not None and g.width_cm > grip_w:
            s = min(s, 1.0)
            why.append(f"it is {g.width_cm:g} cm wide, more than the gripper's {grip_w:g} cm")
        if g.rel_area < 0.02 and s > 0:
            s = max(0.0, s - 1.0)
            why.append("it is very small to grasp")
        a.scores10[g.id] = float(s)
        a.reasons[g.id] = "; ".join(why)
    if grip_w is not None and any(g.width_cm is None for g in a.geoms):
        a.notes.append("some parts have no width in cm, so the gripper width could not be checked for them")
    # Several nodes of the same part: prefer the biggest piece (more to hold on to).
    by_label: dict[str, list[NodeGeometry]] = {}
    for g in a.geoms:
        by_label.setdefault(a.labels.get(g.id, ""), []).append(g)
    for group in by_label.values():
        if len(group) > 1:
            top = max(group, key=lambda g: (g.rel_area, -g.size_rank))
            if 0 < a.scores10[top.id] < 10:
                a.scores10[top.id] = min(10.0, a.scores10[top.id] + 0.5)
                a.reasons[top.id] += "; the largest piece of that part"


def _word(s: float) -> str:
    return "a very good choice" if s >= 8 else "acceptable" if s >= 5 else "a poor choice" if s >= 2 \
        else "to be avoided"


def rescale(a: Analysis, lo: float, hi: float) -> dict[str, float]:
    """Scores in the prompt's range, rounded to one decimal."""
    return {g.id: round(lo + (hi - lo) * a.scores10[g.id] / 10.0, 1) for g in a.geoms}
