# 2D convex decomposition (C2D): the mask outline as a thin slab mesh, split by CoACD.
# Parameters and their defaults: MaskDecompositionSettings in shapegrasp/decomposition/mask_decomposition.py
# (the shared search in settings.py), which Coacd2D.Params is.
defaults:
  - /schema/decomposer/coacd_2d@_here_
  - _self_
