"""Deterministic commonsense reasoning over a parsed shape graph (the ``offline`` LLM).

Parts: each category's expected parts (``knowledge.yaml``) are matched softly against the
nodes' geometry (size share, elongation, position along the main axis, relative width,
orientation, shape, colour as weak evidence, what touches what); the whole labelling is
chosen at once, so a part may take several nodes (pieces of one part) and a part may be
missing (see ``part_assignment``). An object the knowledge does not know gets its part names from
rules about shapes and contacts (``shape_parse``: body, handle, head, shaft, neck, cap, lid, knob,
spout), the rest from the generic parts.

Tasks: the task reader (:mod:`shapegrasp.reasoning.task_reading`) reads the intent and the
roles of the parts the wording names; the intent (or a category's own kind of task) picks the
category's suitability table (or role defaults); hazards, a hot object, a part wider than the
gripper, and tiny parts lower the score; what the wording says about parts decides over the
defaults (``scoring``). A task the reader cannot place is scored as a pickup and says so.
"""
from __future__ import annotations

from ..task_reading import PartVocabulary, TaskReader
from .analysis import GEOMETRIC_ROLES, Analysis, geometric_labels
from .conversation import ConversationFacts
from .geometry import analyse
from .knowledge import Knowledge, load_knowledge
from .part_assignment import assign_each, assign_parts, node_fit
from .scoring import score
from .shape_parse import parse_shapes

__all__ = ["GEOMETRIC_ROLES", "Analysis", "analyse_conversation", "geometric_labels", "rescale", "task_reader"]


_READERS: dict[int, tuple[Knowledge, TaskReader]] = {}


def task_reader(kb: Knowledge) -> TaskReader:
    """The task reader for a knowledge file's part words and language lists (one per knowledge)."""
    if id(kb) not in _READERS:
        _READERS[id(kb)] = (kb, TaskReader(PartVocabulary(kb.part_terms), kb.language, kb.task_types))
    return _READERS[id(kb)][1]


def analyse_conversation(facts: ConversationFacts, knowledge: Knowledge | None = None) -> Analysis:
    """Parts and task scores (0..10) for the conversation's graph, object and task."""
    kb = knowledge or load_knowledge()
    geoms, _ = analyse(facts.nodes, facts.edges)
    cat = kb.category(facts.object_name)
    reader = task_reader(kb)
    a = Analysis(facts=facts, geoms=geoms, category=cat, vocab=reader.vocab)
    ttype, phrase = kb.task_type(facts.task, cat)
    a.intent = reader.read(facts.task)
    a.decisions = list(a.intent.decisions)
    if cat is not None:
        a.labels, a.fit = assign_parts(geoms, cat.parts_for(facts.task))
    else:  # an object it does not know: the shape rules, the parts any object may have, those the task names
        a.labels, a.fit, a.shape_rules = label_unknown(geoms, kb, a.vocab.parts_in(facts.task))
    if facts.earlier_labels:  # the chain's own stage-2 answer is what the scores must follow
        a.labels = {g.id: facts.earlier_labels.get(g.id, a.labels.get(g.id, "")) for g in geoms}
    a.task_type, a.task_phrase = _task_type(a.intent.kind, ttype, cat), phrase
    if a.intent.kind is None and ttype is not None:
        a.decisions.append(f"placed by the phrase '{phrase}' -> {ttype}")
    elif a.intent.kind is None:
        a.placed = False
        a.task_type = "pickup"
        a.notes.append(f"Task not placed: the reader found no intent in {facts.task!r}; "
                       f"the parts are scored as for picking it up")
    score(a, kb)
    return a


def label_unknown(geoms, kb: Knowledge, named: list[str]) -> tuple[dict[str, str], dict[str, float], list[str]]:
    """Labels of an object the knowledge does not know: the shape rules (``shape_parse``) name
    what they recognise, the generic parts' soft match (with the parts the task names) the rest.
    A cover the task names (a lid, a cap) that no node then carries is the compact round body:
    seen from above, a lid is all one sees of what it covers."""
    labels, fit = assign_each(geoms, kb.generic_parts_for(named))
    shaped, why = parse_shapes(geoms)
    for gid, name in shaped.items():
        labels[gid], fit[gid] = name, 0.8
    wmax = max((g.width_px for g in geoms), default=1.0) or 1.0
    for owner in dict.fromkeys(kb.part_of(n) for n in named):
        part = kb.generic_part(owner)
        if part is None or part.role != "cover" or owner in labels.values():
            continue
        for g in geoms:
            if _round_top(g, shaped):
                labels[g.id], fit[g.id] = owner, float(node_fit(g, part, None, wmax))
                why.append(f"{g.id}: the task names a {owner}; seen from above it covers the round body -> {owner}")
    return labels, fit, why


def _round_top(g, shaped: dict[str, str]) -> bool:
    """A compact round body: seen from above, what covers it (a lid) is all one sees of it."""
    return shaped.get(g.id) == "body" and g.shape in ("circle", "ellipse") and g.elongation < 1.6


def _task_type(kind: str | None, ttype: str | None, cat) -> str | None:
    """The reader's intent, except that a category's own kind of task (a phrase of its
    ``task_phrases``: a light bulb's "install", a hanger's "hang") wins over a plain use,
    pickup, clean or place: it says more about the same act. Who takes what (handover), a
    cover taken off (open) and holding it still for the person (steady) win over it."""
    own = ttype is not None and cat is not None and ttype in cat.task_phrases
    if kind in ("handover", "open", "steady") or (kind is not None and not own):
        return kind
    return ttype or kind


def rescale(a: Analysis, lo: float, hi: float) -> dict[str, float]:
    """Scores in the prompt's range, rounded to one decimal."""
    return {g.id: round(lo + (hi - lo) * a.scores10[g.id] / 10.0, 1) for g in a.geoms}
