# 3D convex decomposition (C3D): the object's solid on the support plane from one view (top-down or oblique), split by CoACD.
# Parameters and their defaults: plugins/decomposer/coacd_3d.py (Coacd3D.Params).
defaults:
  - /schema/decomposer/coacd_3d@_here_
  - _self_
