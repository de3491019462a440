"""The shape graph as the compact text block the LLM prompts embed.

One line per node, one line per edge, then the object attributes. The text depends only
on the graph (no dict ordering or float noise beyond the printed precision), so the same
graph always gives the same prompt. Example::

    Nodes (4):
    - rect0: rectangle, aspect ratio 5.10, angle 12 deg, centroid (120, 80) px, area 1520 px^2, color red, length 10.2 cm, width 2.0 cm, area 20.4 cm^2
    - ellipse1: ellipse, ...
    Edges (3):
    - rect0 -- ellipse1: contact 14 px (1.2 cm)
    Object attributes: hot
"""
from __future__ import annotations

from shapegrasp.artifacts.graph import ShapeEdge, ShapeGraph, ShapeNode


def _num(x: float, digits: int) -> str:
    s = f"{x:.{digits}f}"
    return "0" if s.strip("-0.") == "" else s  # no "-0.0"


def node_line(node: ShapeNode, *, include_width: bool = True) -> str:
    """One node as ``- id: shape, attribute value, ...``.

    ``include_width`` False leaves out the metric width (length and cm^2 area stay), for
    prompts that must not tell the LLM how wide each part is.
    """
    cu, cv = node.centroid_px
    bits = [node.shape,
            f"aspect ratio {_num(node.aspect_ratio, 2)}",
            f"angle {_num(round(node.angle_deg) % 180, 0)} deg",
            f"centroid ({_num(cu, 0)}, {_num(cv, 0)}) px",
            f"area {_num(node.area_px, 0)} px^2",
            f"color {node.color}"]
    if node.length_cm is not None:
        bits.append(f"length {_num(node.length_cm, 1)} cm")
    if include_width and node.width_cm is not None:
        bits.append(f"width {_num(node.width_cm, 1)} cm")
    if node.area_cm2 is not None:
        bits.append(f"area {_num(node.area_cm2, 1)} cm^2")
    if node.label:
        bits.append(f"part {node.label}")
    return f"- {node.id}: " + ", ".join(bits)


def edge_line(edge: ShapeEdge) -> str:
    """One edge as ``- a -- b: contact L px (C cm)``."""
    s = f"- {edge.a} -- {edge.b}: contact {_num(edge.length_px, 0)} px"
    if edge.length_cm is not None:
        s += f" ({_num(edge.length_cm, 1)} cm)"
    return s


def render_graph_text(graph: ShapeGraph, *, include_width: bool = True) -> str:
    """The graph's text for the LLM prompts: nodes, edges (contacts), object attributes.

    Angles are image angles of the long side / major axis in degrees [0, 180) (u right,
    v down); centroids and areas are in image pixels; lengths, widths and cm^2 areas are
    printed only where depth gave them. ``include_width`` False drops the per-node width.
    """
    lines = [f"Nodes ({len(graph.nodes)}):"]
    lines += [node_line(n, include_width=include_width) for n in graph.nodes]
    if graph.edges:
        lines.append(f"Edges ({len(graph.edges)}):")
        lines += [edge_line(e) for e in graph.edges]
    else:
        lines.append("Edges: none (no parts touch)")
    attrs = [a.strip() for a in graph.object_attributes if a and a.strip()]
    lines.append("Object attributes: " + (", ".join(attrs) if attrs else "none"))
    return "\n".join(lines)
