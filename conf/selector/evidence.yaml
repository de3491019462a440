# The paper's heuristic (omega, alpha) plus layout evidence: keep 2D when the 3D layout has more suspect parts
# (slivers or parts along the line of sight that the 2D layout does not show, or an over-split) than the 2D one.
# Parameters and their defaults: plugins/selector/evidence.py (EvidenceSelector.Params).
defaults:
  - /schema/selector/evidence@_here_
  - _self_
