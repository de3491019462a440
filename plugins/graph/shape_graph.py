"""Graph builder `shape_graph`: convex parts -> shape primitives with attributes, and contacts
(Paper Sec. III-B.2, SPEC step 7; the algorithm: :mod:`shapegrasp.shapes.graph_builder`)."""
from __future__ import annotations

from shapegrasp.artifacts import ObjectMask, ObjectPoints, Observation, SelectedDecomposition, ShapeGraph
from shapegrasp.registry import register
from shapegrasp.shapes.graph_builder import ShapeGraphSettings, build_shape_graph
from shapegrasp.stage_kinds import GraphBuilder


@register("shape_graph")
class ShapeGraphBuilder(GraphBuilder):
    """Fit one primitive per convex part, measure it (pixels, colour, cm from depth), link touching parts.

    Node ids are ``<shape><index>`` (rect0, ellipse1, ...), the index the part's place when
    sorted by centroid u, then v, then area (largest first): the same parts, the same ids.

    Metric attributes come from the part's own 3D points (object points whose pixel lies in
    the part outline): length / width are robust PCA extents of those points on the support
    plane (or parallel to the image when there is no plane), the cm^2 area sums each
    pixel's footprint on that plane. A part with fewer than ``min_points`` valid points has
    no metric attributes. Writes ``shapes.png`` (primitives and ids over the image,
    titled, with a legend and the in-points).

    Primitive choice and its tie-breaks (circle test first; three simplified points ->
    triangle; else rectangle unless the ellipse's IoU with the part beats the rectangle's
    by more than ``ellipse_margin``, so a tie is a rectangle) are in
    :mod:`shapegrasp.shapes.primitives`; contacts are defined in :mod:`shapegrasp.shapes.contacts`.
    Aspect ratio and angle are image-plane figures (foreshortened on a slanted view); the cm
    figures are not. Degenerate parts (no area) are skipped and named in ``notes``.
    """

    Params = ShapeGraphSettings  # each parameter and its default: the library's settings class
    params: ShapeGraphSettings

    def run(self, observation: Observation, mask: ObjectMask, object_points: ObjectPoints,
            parts: SelectedDecomposition) -> ShapeGraph:
        graph = build_shape_graph(observation, mask, object_points, parts, self.params)
        if graph.notes:
            self.context.logger.warning("shape_graph: %s", "; ".join(graph.notes))
        path = self.picture_path("shapes.png")
        if path is not None:
            from shapegrasp.picture_parts import shapes_picture, write_picture

            write_picture(path, shapes_picture(observation, graph, parts))
        return graph
