# @package _global_
# Force the 2D branch: only the mask is decomposed.
defaults:
  - /decomposer@decomposer_2d: coacd_2d
  - /selector: fixed
  - _self_

decomposer_3d:
  plugin: none
selector:
  source: 2d
