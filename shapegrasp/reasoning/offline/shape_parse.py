"""Parts of an object the knowledge does not know, read from the graph's shapes and contacts.

The camera looks down on the object; each node is a convex piece with a centre, a long axis,
a length and a width (``geometry``). These rules are about shapes, never about an object;
they run in this order, and each one that names a node says so in the part reasoning:

* **body**: the largest node is the central body the other parts are fixed to.
* **a pair of arms**: a node about the body's size (at least PAIR_SIZE of it), both long
  (aspect ratio >= PAIR_ASPECT), touching it and side by side with it along the object's axis:
  the two are a pair of **handle**s (the arms of a hinged or sprung tool).
* **at an end of an elongated body**, for a node touching the body beyond one of its ends (or,
  on a body at least twice as long as wide, lying in line over its end half):
  a node across the body's axis, or compact, and wider than the body is the **head** (the
  working end) and the body, the long part behind it, is its **handle**; a long thin node in
  line (aspect ratio >= SHAFT_ASPECT, at most SHAFT_WIDTH of the body's width) is a **shaft**
  and the body its handle; a narrower node in line at least HANDLE_LENGTH as long as the body
  is a **handle** held beyond the body; a shorter narrower node in line is the **neck** (the
  opening end), and a small node beyond the neck, at the very end, its **cap** (with nothing
  beyond it and of another colour than the body, the short narrower node is itself a cap); a short node
  about as wide as the body in line at its end is a **cap** when its colour differs, else a
  piece of the body (the same part).
* **on top**: a smaller node whose centre lies inside the outline of a larger one sits on top
  of it (seen from above): an elongated one is a **handle** over the top, a compact one at
  least LID_WIDTH of the width of the node under it is a **lid**, a smaller one a **knob**.
* **fixed at one end**: an elongated node touching the body, its long axis pointing at the
  body's centre and its far end outside the body, is a **handle**; where two stick out on
  opposite sides, the tapering one (a triangle) or the clearly thinner one is the **spout**,
  the opening it pours from; similar ones on opposite sides are both handles.

Nodes no rule names are left to the generic parts' soft match (``part_assignment.assign_each``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .geometry import NodeGeometry

SHAFT_ASPECT = 4.0  # a shaft is at least this elongated ...
SHAFT_WIDTH = 0.45  # ... and at most this share of the body's width
HANDLE_LENGTH = 0.5  # a narrower part in line at least this share of the body's length: a handle
NARROWER = 0.8  # "narrower": at most this share of the other's width
WIDER = 1.15  # "wider": at least this multiple of the other's width
LID_WIDTH = 0.4  # a compact part on top at least this share of the width under it: a lid
ELONGATED = 1.8  # aspect ratio from which a part has a long axis to point with
POINTING_DEG = 35.0  # a long axis within this angle of the line to the body's centre points at it
PAIR_ASPECT = 2.5  # a pair of arms: both at least this elongated ...
PAIR_SIZE = 0.5  # ... the smaller at least this share of the larger
OPPOSITE_COS = -0.5  # two parts on opposite sides: their directions from the centre at >= 120 deg


@dataclass
class Outline:
    """A node's centre, long axis, half length and half width in image pixels."""

    centre: np.ndarray
    axis: np.ndarray
    half_len: float
    half_wid: float
    round: bool  # ellipse or circle (an inside test by the ellipse, else by the box)

    def local(self, p: np.ndarray) -> tuple[float, float]:
        """``p`` in units of the half length and half width, along and across the axis."""
        off = np.asarray(p, dtype=float) - self.centre
        normal = np.array([-self.axis[1], self.axis[0]])
        return float(off @ self.axis) / max(self.half_len, 1e-9), float(off @ normal) / max(self.half_wid, 1e-9)

    def contains(self, p: np.ndarray, k: float = 1.0) -> bool:
        u, v = self.local(p)
        return (u * u + v * v <= k * k) if self.round else (abs(u) <= k and abs(v) <= k)


def outline(g: NodeGeometry) -> Outline:
    """The node's outline from its own second moments (a length L has variance L^2/12)."""
    xx, xy, yy = g.moments_px
    evals, evecs = np.linalg.eigh(np.array([[xx, xy], [xy, yy]]))
    axis = evecs[:, 1]
    return Outline(centre=np.array(g.centroid_px, dtype=float), axis=axis,
                   half_len=math.sqrt(3.0 * max(evals[1], 1e-9)), half_wid=math.sqrt(3.0 * max(evals[0], 1e-9)),
                   round=g.shape in ("circle", "ellipse"))


def parse_shapes(geoms: list[NodeGeometry]) -> tuple[dict[str, str], list[str]]:
    """Part names the shape rules give (node id -> name; nodes no rule names are left out) and
    the rule behind each, in words, for the part reasoning."""
    if not geoms:
        return {}, []
    out = {g.id: outline(g) for g in geoms}
    by_id = {g.id: g for g in geoms}
    body = min(geoms, key=lambda g: g.size_rank)
    labels: dict[str, str] = {body.id: "body"}
    why = [f"{body.id}: the largest part, the body"]

    def name(g: NodeGeometry, part: str, reason: str) -> None:
        labels[g.id] = part
        why.append(f"{g.id}: {reason} -> {part}")

    b = out[body.id]
    pieces: list[NodeGeometry] = []  # nodes that continue the body: pieces of the same part
    ends = _end_parts(body, geoms, out) if body.elongation >= 1.5 else []
    on_top = [g for g in geoms if g.id != body.id and g not in ends and _on_top(g, out, by_id) is not None]
    # a pair of long arms side by side
    twins = [g for g in geoms if g.id != body.id and body.id in g.neighbours and _twins(body, g)]
    if twins:
        labels[body.id] = "handle"
        why[0] = f"{body.id}: the largest part"
        for g in twins[:1]:
            name(g, "handle", f"long, about the size of {body.id} and side by side with it: a pair of arms")
        why.append(f"{body.id}: one of a pair of long arms side by side -> handle")
    # at the ends of an elongated body
    elif body.elongation >= 1.5:
        for g in ends:
            o = out[g.id]
            width = 2 * o.half_wid if g.elongation >= 1.3 else 2 * o.half_len
            across = abs(float(o.axis @ b.axis)) < 0.5 and g.elongation >= 1.3
            span = 2 * o.half_len if across else width  # its extent across the body's axis
            if span >= WIDER * 2 * b.half_wid and (across or g.elongation < 1.6):
                name(g, "head", "wider than the long part it ends, across its end: its working end")
                labels[body.id] = "handle"
                why.append(f"{body.id}: the long part behind the head -> handle")
            elif g.elongation >= SHAFT_ASPECT and 2 * o.half_wid <= SHAFT_WIDTH * 2 * b.half_wid:
                name(g, "shaft", "long and thin, in line at one end")
                labels[body.id] = "handle"
                why.append(f"{body.id}: the thicker part the shaft comes out of -> handle")
            elif 2 * o.half_wid <= NARROWER * 2 * b.half_wid and o.half_len >= HANDLE_LENGTH * b.half_len:
                name(g, "handle", "narrower, in line at one end and long: held beyond the body")
            elif 2 * o.half_wid <= NARROWER * 2 * b.half_wid:
                beyond = [h for h in _end_parts(g, geoms, out, exclude={body.id, *(x.id for x in on_top)})
                          if h.id not in labels and h.rel_area < g.rel_area * 1.5]
                if not beyond and g.color and body.color and g.color != body.color:
                    name(g, "cap", "narrower, short and of another colour, in line at one end, nothing beyond")
                    continue
                name(g, "neck", "narrower and short, in line at one end: the opening end")
                for h in beyond:
                    name(h, "cap", "small, at the very end beyond the neck")
            elif o.half_len <= 0.5 * b.half_len and g.color and g.color != body.color:
                name(g, "cap", "short, about as wide as the body and of another colour, in line at its end")
            elif o.half_len <= 0.5 * b.half_len:
                pieces.append(g)
                why.append(f"{g.id}: short, as wide as the body and of its colour, in line with it: a piece of it")
    for g in pieces:
        labels[g.id] = labels[body.id]
    # on top of another part
    for g in sorted(on_top, key=lambda x: -x.rel_area):
        if g.id in labels:
            continue
        host = _on_top(g, out, by_id)
        h = out[host]
        if g.elongation >= 3.0:
            name(g, "handle", f"an elongated part lying over {host}: a handle over the top")
        elif 2 * min(out[g.id].half_len, out[g.id].half_wid) >= LID_WIDTH * 2 * h.half_wid and labels.get(host) != "lid":
            name(g, "lid", f"a compact part on top of {host}, a good share of its width")
        else:
            name(g, "knob", f"a small part on top of {host}")
    # sticking out of the body, fixed at one end
    sticks = [g for g in geoms if g.id not in labels and body.id in g.neighbours and g.elongation >= ELONGATED
              and _points_at(out[g.id], b)]
    for g in sticks:
        name(g, "handle", "elongated, fixed to the body at one end and pointing away from it")
    spout = _spout(sticks, b, out)
    if spout is not None:
        name(spout, "spout", "the thinner or tapering part opposite a handle: the opening it pours from")
    return labels, why


def _twins(a: NodeGeometry, b: NodeGeometry) -> bool:
    """Two long parts of about one size lying side by side (overlapping along the object's axis)."""
    if min(a.elongation, b.elongation) < PAIR_ASPECT or min(a.area_px, b.area_px) < PAIR_SIZE * max(a.area_px, b.area_px):
        return False
    lo, hi = max(a.axial_extent[0], b.axial_extent[0]), min(a.axial_extent[1], b.axial_extent[1])
    shorter = min(a.axial_extent[1] - a.axial_extent[0], b.axial_extent[1] - b.axial_extent[0])
    return hi - lo >= 0.5 * max(shorter, 1e-9)


def _on_top(g: NodeGeometry, out: dict[str, Outline], by_id: dict[str, NodeGeometry]) -> str | None:
    """The larger node ``g`` lies on (its centre inside that node's outline), or None."""
    hosts = [h for h in by_id.values() if h.id != g.id and h.area_px > 1.5 * g.area_px
             and out[h.id].contains(out[g.id].centre, 0.8) and (h.id in g.neighbours or not g.neighbours)]
    return min(hosts, key=lambda h: h.area_px).id if hosts else None


def _end_parts(owner: NodeGeometry, geoms: list[NodeGeometry], out: dict[str, Outline],
               exclude: set[str] = frozenset()) -> list[NodeGeometry]:
    """Nodes touching ``owner`` at one end of its long axis: beyond the end, or, on an elongated
    owner, lying in line over its end half (a cap fitted over the end)."""
    o = out[owner.id]
    res = []
    for g in geoms:
        if g.id == owner.id or g.id in exclude or owner.id not in g.neighbours:
            continue
        u, v = o.local(out[g.id].centre)
        in_line = g.elongation < 1.3 or abs(float(out[g.id].axis @ o.axis)) >= math.cos(math.radians(30))
        if abs(v) <= 1.0 and (abs(u) >= 0.85 or (owner.elongation >= 2.0 and abs(u) >= 0.4 and in_line)):
            res.append(g)
    return res


def _points_at(o: Outline, body: Outline) -> bool:
    """Its long axis points at the body's centre and its far end lies outside the body."""
    w = body.centre - o.centre
    dist = float(np.linalg.norm(w))
    if dist < 1e-9:
        return False
    cos = abs(float(w @ o.axis)) / dist
    far = o.centre - np.sign(float(w @ o.axis)) * o.axis * o.half_len
    return cos >= math.cos(math.radians(POINTING_DEG)) and not body.contains(far, 1.0)


def _spout(sticks: list[NodeGeometry], body: Outline, out: dict[str, Outline]) -> NodeGeometry | None:
    """Of two parts sticking out on opposite sides, the tapering or clearly thinner one."""
    best = None
    for i, a in enumerate(sticks):
        for c in sticks[i + 1:]:
            da, dc = out[a.id].centre - body.centre, out[c.id].centre - body.centre
            cos = float(da @ dc) / max(float(np.linalg.norm(da) * np.linalg.norm(dc)), 1e-9)
            if cos > OPPOSITE_COS:
                continue
            wa, wc = out[a.id].half_wid, out[c.id].half_wid
            if (a.shape == "triangle") != (c.shape == "triangle"):
                best = a if a.shape == "triangle" else c
            elif min(wa, wc) <= 0.6 * max(wa, wc):
                best = a if wa < wc else c
    return best
