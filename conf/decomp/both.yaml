# @package _global_
# Run both decomposers; the paper's rule (|C3D| <= omega and depth confidence >= alpha, else 2D),
# then layout evidence against viewing artefacts and unresolved thin parts (selector=evidence).
# The default: on the dev split it measured better than decomp=heuristic top-down and no worse
# on oblique views (README, "Selectors").
defaults:
  - /decomposer@decomposer_2d: coacd_2d
  - /decomposer@decomposer_3d: coacd_3d
  - /selector: evidence
  - _self_
