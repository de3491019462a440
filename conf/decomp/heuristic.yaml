# @package _global_
# Run both decomposers; pick 3D when |C3D| <= omega and depth confidence >= alpha, else 2D.
defaults:
  - /decomposer@decomposer_2d: coacd_2d
  - /decomposer@decomposer_3d: coacd_3d
  - /selector: heuristic
  - _self_
