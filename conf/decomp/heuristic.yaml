# @package _global_
# The paper's rule exactly: run both decomposers; pick 3D when |C3D| <= omega and depth
# confidence >= alpha, else 2D (the default decomp=both adds layout evidence).
defaults:
  - /decomposer@decomposer_2d: coacd_2d
  - /decomposer@decomposer_3d: coacd_3d
  - /selector: heuristic
  - _self_
