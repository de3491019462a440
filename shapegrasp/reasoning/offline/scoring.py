"""Task scores (0..10) for a labelled graph: the category's or the roles' defaults, then what
the task's wording says (the task reader, ``shapegrasp.reasoning.task_reading``) about which part the robot holds.

Defaults: a known category's table for the kind of task, else the role defaults (grip,
body, function, cover, other) of the knowledge file; hazards cap a part (sharp, hot,
fragile); a part wider than the gripper and tiny parts are lowered. The wording decides
over the defaults, in this order: a part the task names for the robot to hold; a part the
task gives to the receiver (the robot then holds the best other part); a receiver who uses
the object at once (takes the part made for a hand); taking a cover off (the knob, else the
cover); holding it steady while the person works on it (the body); a hot drink handed over
(the body). Parts the task says to keep off score 0.
"""
from __future__ import annotations

import re

from ..task_reading import normalise
from .analysis import GEOMETRIC_ROLES, Analysis, geometric_label
from .geometry import NodeGeometry
from .knowledge import Knowledge

COVERS = ("knob", "lid", "cap", "cork")


def score(a: Analysis, kb: Knowledge) -> None:
    """Fill ``a.scores10`` and ``a.reasons`` (see the module docstring)."""
    base_scores(a, kb)
    apply_intent(a, kb)
    _finish(a)
    _decide(a)


def base_scores(a: Analysis, kb: Knowledge) -> None:
    """The defaults: the category's table or the role defaults, hazards, width and size."""
    base_type = {"place": "pickup", "open": "use", "steady": "use"}.get(a.task_type, a.task_type)
    base_type = base_type if base_type in kb.role_defaults else "use"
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
        part = (cat.part(label) if cat is not None else None) or kb.generic_part(label)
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
            role = label if label in GEOMETRIC_ROLES else geometric_label(g)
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


def canonical(a: Analysis, label: str) -> str | None:
    """The part-vocabulary name a label stands for ("lid knob" -> knob, "jaws" -> jaw), or None."""
    if not label or a.vocab is None:
        return None
    named = a.vocab.parts_in(" " + label.lower() + " ")
    return named[-1] if named else None


def apply_intent(a: Analysis, kb: Knowledge) -> None:
    """What the wording says overrides the defaults (see the module docstring)."""
    it = a.intent
    if it is None:
        return
    part_of = {g.id: canonical(a, a.labels.get(g.id, "")) for g in a.geoms}
    nodes_of = lambda names: [g for g in a.geoms if part_of[g.id] in names]  # noqa: E731
    role_of = {g.id: _role(a, kb, g) for g in a.geoms}

    def set_(g: NodeGeometry, s: float, why: str) -> None:
        a.scores10[g.id] = float(s)
        a.reasons[g.id] = why

    robot = nodes_of(it.robot_parts) or nodes_of([kb.part_of(p) for p in it.robot_parts])
    if robot:
        for g in a.geoms:
            if g in robot:
                set_(g, 10, f"the task says to hold the {part_of[g.id]}")
            else:
                a.scores10[g.id] = min(a.scores10[g.id], 4.0)
    elif it.receiver_parts or it.receiver_uses:
        given = nodes_of(it.receiver_parts) if it.receiver_parts else _what_the_receiver_uses(a, kb)
        rest = [g for g in a.geoms if g not in given]
        for g in given:
            set_(g, 0, f"the receiver takes the {part_of[g.id] or a.labels.get(g.id) or 'part'}, so the robot leaves it free")
        for g in rest:
            s = {"body": 8, "function": 7, "grip": 6, "cover": 3, "other": 5}.get(role_of[g.id], 5)
            if "sharp" in _hazards(a, kb, g) or ("hot" in a.facts.attributes and _heats(a, kb, g)):
                s = 1
            s += 1.5 * g.rel_area  # the more to hold on to, the better
            set_(g, min(s, 9.5), f"the receiver takes another part; this {role_of[g.id]} part is left to hold")
    elif it.kind == "open":
        covers = [g for g in a.geoms if part_of[g.id] in COVERS or role_of[g.id] == "cover"]
        body = min(a.geoms, key=lambda g: g.size_rank) if a.geoms else None
        if not covers and body is not None and body.shape in ("circle", "ellipse") and body.elongation < 1.6:
            covers = [body]  # no node looks like a cover: seen from above, a lid is the round top itself
        elif not covers and len(a.geoms) > 1:  # ... on a longer object: the smaller piece at an end
            ends = [g for g in a.geoms if g.endness > 0.6 and g.size_rank > 0]
            covers = sorted(ends, key=lambda g: g.rel_area)[:1]
        knob = [g for g in covers if part_of[g.id] == "knob"]
        for g in a.geoms:
            if g in knob:
                set_(g, 10, "the task takes the cover off: its knob is where to hold it")
            elif g in covers:
                set_(g, 8 if not knob else 4, f"the task takes the {part_of[g.id] or 'cover'} off")
            else:
                a.scores10[g.id] = min(a.scores10[g.id], 3.0)
    elif it.kind == "steady":
        covers = set(it.opens) | set(COVERS)
        for g in a.geoms:
            if part_of[g.id] in covers or role_of[g.id] == "cover":
                set_(g, 0, "the person works on this part while the robot holds the object steady")
            elif role_of[g.id] == "body":
                set_(g, 9 + g.rel_area, "the body: a steady hold while the person works on the object")
            else:
                a.scores10[g.id] = min(a.scores10[g.id], 5.0)
    elif it.kind == "handover" and ("hot" in a.facts.attributes or it.hot) and _is_drink(a, kb):
        for g in a.geoms:
            if role_of[g.id] == "body":
                set_(g, 8 + g.rel_area, "a hot drink is handed over by its body, so the person can take the handle")
            elif role_of[g.id] == "grip":
                set_(g, 3, "left for the person to take the hot drink by")
    for g in nodes_of(it.avoid_parts):
        set_(g, 0, f"the task says to keep off the {part_of[g.id]}")


def _decide(a: Analysis) -> None:
    """The grasp the reading led to, as one decision ("receiver takes: handle -> robot holds: head")."""
    if not a.geoms:
        return
    best = max(a.geoms, key=lambda g: (a.scores10[g.id], -a.geoms.index(g)))
    held = a.labels.get(best.id) or best.shape
    given = [a.labels.get(g.id) or g.id for g in a.geoms if a.reasons.get(g.id, "").startswith("the receiver takes the ")]
    if given:
        a.decisions.append(f"receiver takes: {', '.join(dict.fromkeys(given))} -> robot holds: {held} ({best.id})")
    else:
        a.decisions.append(f"robot holds: {held} ({best.id})")


def _what_the_receiver_uses(a: Analysis, kb: Knowledge) -> list[NodeGeometry]:
    """The nodes a receiver who uses the object at once takes: the best part for the use the
    task names after "so I can ..." (the category's table, else the grip)."""
    t = normalise(a.facts.task)
    m = re.search(r"\bso (?:that )?\w+ (?:can|could|may) (.*)", t)
    ttype, _ = kb.task_type(m.group(1) if m else t, a.category)
    table = a.category.tasks.get(ttype or "use") if a.category is not None else None
    if table:
        best = max(table.values())
        return [g for g in a.geoms if (p := _part(a, kb, g)) is not None and table.get(p.name) == best]
    return [g for g in a.geoms if _role(a, kb, g) == "grip"]


def _part(a: Analysis, kb: Knowledge, g: NodeGeometry):
    label = a.labels.get(g.id, "")
    return (a.category.part(label) if a.category is not None else None) or kb.generic_part(label)


def _role(a: Analysis, kb: Knowledge, g: NodeGeometry) -> str:
    part = _part(a, kb, g)
    return part.role if part is not None else "other"


def _hazards(a: Analysis, kb: Knowledge, g: NodeGeometry) -> list[str]:
    part = _part(a, kb, g)
    return list(part.hazards) if part is not None else []


def _heats(a: Analysis, kb: Knowledge, g: NodeGeometry) -> bool:
    part = _part(a, kb, g)
    return bool(part is not None and part.heats)


def _is_drink(a: Analysis, kb: Knowledge) -> bool:
    """A vessel one drinks from (the category says so, or the wording names a drink)."""
    if a.category is not None and a.category.drink:
        return True
    words = [normalise(w) for w in kb.language.get("drinks", [])]
    text = " " + normalise(a.facts.task) + " " + normalise(a.facts.object_name or "") + " "
    return any(f" {w} " in text for w in words)


def _finish(a: Analysis) -> None:
    """Several nodes of one part: the biggest piece is a little better (more to hold on to)."""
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


