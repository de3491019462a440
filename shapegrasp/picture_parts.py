"""Pictures of the parts: a decomposition's (``parts_2d.png``, ``parts_3d.png``) and the shape
graph's (``shapes.png``), titled, with a legend and the in-points.

One id per part: the selected decomposition's parts carry the shape graph's node ids (rect0,
ellipse1, as in ``shapes.png``, ``overlay.png`` and result.json, in the same colours as
``shapes.png``); the parts of a decomposition that was not chosen, which have no node, are
"2D part 0", "3D part 1" (their place in that decomposition, as in result.json's candidates),
in other colours, and the title says it was not chosen.
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Sequence

import numpy as np

from .drawing import PART_COLORS, _canvas, _fill, _Labels, _poly, _style, _to_canvas, draw_shapes, keep_off, save_png
from .picture_titles import (IN_POINT_COLOR, LegendItem, Picture, decomposition_words, framed, mark_in_points,
                             object_task, short_reason)

if TYPE_CHECKING:  # pragma: no cover
    from shapegrasp.artifacts import ConvexPart, Decomposition, Observation, SelectedDecomposition, ShapeGraph

# colours of a decomposition's parts that have no node (RGB), none of them a node's colour
UNCHOSEN_COLORS: tuple[tuple[int, int, int], ...] = (
    (230, 25, 75), (0, 130, 200), (128, 128, 0), (245, 130, 48), (145, 30, 180), (70, 240, 240),
    (240, 50, 230), (210, 245, 60), (250, 190, 212), (0, 128, 128), (170, 110, 40), (128, 0, 0))
SKIPPED_COLOR = (160, 160, 160)


def part_node_ids(parts: Sequence["ConvexPart"], graph: "ShapeGraph", tol: float = 0.05) -> list[str | None]:
    """The node id of each part of the selected decomposition (None for a part the graph skipped):
    the node whose centroid and area are the part's convex outline's, as the graph builder
    computes them (:func:`shapegrasp.shapes.graph_builder.build_shape_graph`)."""
    from shapely.geometry import Polygon

    from .shapes.primitives import convex_outline

    out: list[str | None] = []
    free = list(graph.nodes)
    for part in parts:
        found = None
        try:
            poly = Polygon(convex_outline(part.polygon_px))
        except ValueError:
            poly = None
        if poly is not None and poly.area > 0:
            c = poly.centroid
            best = min(free, default=None, key=lambda n: np.hypot(n.centroid_px[0] - c.x, n.centroid_px[1] - c.y))
            if (best is not None and np.hypot(best.centroid_px[0] - c.x, best.centroid_px[1] - c.y) <= tol
                    and abs(best.area_px - poly.area) <= tol + 1e-3 * poly.area):
                found = best
                free.remove(best)
        out.append(found.id if found is not None else None)
    return out


def part_labels(decomposition: "Decomposition", selected: "SelectedDecomposition | None",
                graph: "ShapeGraph | None") -> list[str]:
    """What each part of ``decomposition`` is called in its picture: the graph's node id when
    it is the selected decomposition (and the graph was built), else "<2D|3D> part <i>"."""
    src = decomposition.source.upper()
    plain = [f"{src} part {i}" for i in range(decomposition.n_parts)]
    if selected is None or graph is None or selected.source != decomposition.source:
        return plain
    ids = part_node_ids(decomposition.parts, graph)
    return [nid if nid is not None else f"{plain[i]} (skipped)" for i, nid in enumerate(ids)]


def _colors(labels: Sequence[str], graph: "ShapeGraph | None") -> list[tuple[int, int, int]]:
    index = {n.id: i for i, n in enumerate(graph.nodes)} if graph is not None else {}
    return [PART_COLORS[index[t] % len(PART_COLORS)] if t in index
            else SKIPPED_COLOR if t.endswith("(skipped)") else UNCHOSEN_COLORS[i % len(UNCHOSEN_COLORS)]
            for i, t in enumerate(labels)]


def decomposition_title(decomposition: "Decomposition", selected: "SelectedDecomposition | None") -> str:
    """The title's second line: this decomposition, and whether (and why) it was chosen."""
    src = decomposition.source.upper()
    gamma = "convexity gate, no CoACD run" if decomposition.gamma is None else f"gamma {decomposition.gamma:g}"
    head = f"{src} decomposition: {decomposition.n_parts} parts, {gamma}"
    if selected is None:
        return f"{head} (before the selection)"
    if selected.source == decomposition.source:
        return f"{head} - CHOSEN: {short_reason(selected.reason)}"
    return (f"{head} - NOT chosen (no graph nodes); {selected.source.upper()} was: "
            f"{short_reason(selected.reason)}")


def decomposition_picture(observation: "Observation", decomposition: "Decomposition",
                          selected: "SelectedDecomposition | None" = None, graph: "ShapeGraph | None" = None,
                          *, min_side: int | None = 480) -> Picture:
    """The decomposition's parts filled, outlined and named (:func:`part_labels`) over the image,
    with the in-points, titled and with a legend."""
    img, k = _canvas(observation.rgb, min_side)
    scale, th = _style(img.shape)
    labels = part_labels(decomposition, selected, graph)
    colors = _colors(labels, graph)
    for part, color in zip(decomposition.parts, colors):
        _fill(img, _to_canvas(part.polygon_px, k), color, 0.4)
        _poly(img, _to_canvas(part.polygon_px, k), color, th)
    placer = _Labels(img, scale)
    keep_off(placer, observation.in_points, k, th)
    for part, text in zip(decomposition.parts, labels):
        pts = np.asarray(part.polygon_px, dtype=np.float64)
        placer.add(text, _to_canvas(pts.mean(axis=0), k), (255, 255, 255))
    mark_in_points(img, observation.in_points, k)
    order = {nid: i for i, nid in enumerate(graph.node_ids)} if graph is not None else {}
    legend: list[LegendItem] = [("swatch", c, t) for _, c, t in sorted(  # nodes in graph order, then the rest
        (order.get(t, len(order) + i), c, t) for i, (c, t) in enumerate(zip(colors, labels)))]
    legend.append(("dot", IN_POINT_COLOR, "in-points"))
    return framed(img, [object_task(observation), decomposition_title(decomposition, selected)], legend, k)


def shapes_picture(observation: "Observation", graph: "ShapeGraph",
                   selected: "SelectedDecomposition | None" = None) -> Picture:
    """``shapes.png``: the graph's primitives and node ids (:func:`shapegrasp.drawing.draw_shapes`)
    with the in-points, titled with the object, the task and the chosen decomposition."""
    img = draw_shapes(observation.rgb, graph, keep_clear=observation.in_points)
    k = img.shape[0] // observation.rgb.shape[0]
    mark_in_points(img, observation.in_points, k)
    legend: list[LegendItem] = [("swatch", PART_COLORS[i % len(PART_COLORS)], f"{n.id} ({n.shape})")
                                for i, n in enumerate(graph.nodes)]
    legend.append(("dot", IN_POINT_COLOR, "in-points"))
    return framed(img, [object_task(observation), decomposition_words(selected)], legend, k)


def write_picture(path: Path | None, picture: Picture) -> None:
    """Write the picture (PNG); nothing when ``path`` is None (pictures off)."""
    if path is not None:
        save_png(path, picture.image)
