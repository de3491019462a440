# Shape graph (paper Sec. III-B.2): one primitive per convex part, attributes, contact edges.
# Parameters and their defaults: ShapeGraphSettings in shapegrasp/shapes/graph_builder.py (ShapeGraphBuilder.Params).
defaults:
  - /schema/graph/shape_graph@_here_
  - _self_
