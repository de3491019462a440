# 3D convex decomposition (C3D): the object's solid on the support plane from one view (top-down or oblique), split by CoACD.
# Parameters and their defaults: PointDecompositionSettings in shapegrasp/decomposition/point_decomposition.py
# (the shared search in settings.py), which Coacd3D.Params is.
defaults:
  - /schema/decomposer/coacd_3d@_here_
  - _self_
