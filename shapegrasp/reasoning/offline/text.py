"""The offline reasoner's free-form answers (stages 1 and 3), written from its analysis."""
from __future__ import annotations

from .geometry import NodeGeometry
from .analysis import Analysis

_TASK_WORDS = {
    "use": "using it: the part the task works with must stay free, so the robot holds the part "
           "made for a hand",
    "handover": "a hand-over: the robot holds the part made for a hand, keeping blades, tips and "
                "hot parts pointed away from the person (a hot drink is held by its body so the "
                "person can take the handle)",
    "pickup": "picking it up: the robot should hold a sturdy part that gives a firm grasp and "
              "avoid fragile, sharp or hot parts",
    "clean": "cleaning it: the robot holds the part made for a hand so the rest can be cleaned",
}


def _where(g: NodeGeometry) -> str:
    if g.endness > 0.6:
        return "at one end"
    if g.endness < 0.3:
        return "in the middle"
    return "between the middle and an end"


def _describe(g: NodeGeometry) -> str:
    shape = "elongated" if g.elongation >= 2.5 else "compact"
    width = "the widest part" if g.width_rel > 0.99 else ("narrow" if g.width_rel < 0.6 else "fairly wide")
    touch = f"touches {', '.join(g.neighbours)}" if g.neighbours else "touches no other part"
    return (f"{g.shape}, {shape} (aspect ratio {g.elongation:.1f}), {100 * g.rel_area:.0f}% of the "
            f"area, {width}, {_where(g)}, {g.color or 'no colour given'}, {touch}")


def part_text(a: Analysis) -> str:
    """Stage 1: what each node is, and why."""
    f = a.facts
    lines = []
    if a.category is None:
        who = f"'{f.object_name}'" if f.object_name else "this object (its name is not given)"
        lines.append(f"I do not know {who} as a category, so I reason from geometry only, with rules "
                     f"about shapes: the largest part is its body; at an end of a long body a wider part "
                     f"across it is a head (the body then its handle), a long thin one a shaft, a narrower "
                     f"short one a neck with perhaps a cap beyond; a smaller part lying on top of another "
                     f"is a lid, a knob or a handle over the top; an elongated part fixed to the body at "
                     f"one end is a handle, and the thinner or tapering one opposite it a spout. Other "
                     f"parts I match to the parts any object may have, and to the parts the task names.")
        lines += [f"  rule: {w}." for w in a.shape_rules]
    else:
        cat = a.category
        parts = "; ".join(f"the {p.name} ({p.why})" if p.why else f"the {p.name}" for p in cat.parts)
        kind = "" if f.object_name and f.object_name.lower() == cat.name else f" is a {cat.name}. It"
        lines.append(f"A {f.object_name}{kind} usually has {parts}.")
        lines.append("I match each node to these parts by its size, elongation, width, "
                     "orientation, position along the object, shape and colour.")
    for g in a.geoms:
        label = a.labels.get(g.id, "")
        fit = a.fit.get(g.id)
        conf = "" if fit is None else (" (a good match)" if fit >= 0.75 else
                                       " (a fair match)" if fit >= 0.5 else " (a weak match)")
        lines.append(f"- {g.id}: {_describe(g)} -> the {label}{conf}.")
    return "\n".join(lines)


def task_text(a: Analysis) -> str:
    """Stage 3: how suitable each node is for the task, and why."""
    f = a.facts
    name = f"the {f.object_name}" if f.object_name else "the object"
    if a.task_type in _TASK_WORDS:
        lines = [f"The task \"{f.task}\" means {_TASK_WORDS[a.task_type]}."]
    else:
        lines = [f"The task \"{f.task}\" is the special task '{a.task_type}' for {name}."]
    if "hot" in f.attributes:
        lines.append(f"{name.capitalize()} is hot: a part that carries the heat must be handled "
                     f"with care, or avoided when the heat is dangerous.")
    others = [x for x in f.attributes if x != "hot"]
    if others:
        lines.append(f"Other attributes noted: {', '.join(others)}.")
    if f.gripper_width_cm is not None:
        lines.append(f"My gripper opens at most {f.gripper_width_cm:g} cm, so a wider part cannot be grasped.")
    if a.category is None:
        lines.append("Without knowing the object, I judge the parts by their geometry only.")
    for g in a.geoms:
        lines.append(f"- {g.id} ({a.labels.get(g.id) or g.shape}): {a.reasons.get(g.id, '')}.")
    best = max(a.geoms, key=lambda g: a.scores10[g.id]) if a.geoms else None
    if best is not None:
        lines.append(f"So the best part to grasp is {best.id} ({a.labels.get(best.id) or best.shape}).")
    if a.decisions:
        lines.append("Reading of the task: " + "; ".join(a.decisions) + ".")
    lines += a.notes
    return "\n".join(lines)
