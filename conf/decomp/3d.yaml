# @package _global_
# Force the 3D branch: fails clearly when the depth cannot give a decomposition.
defaults:
  - /decomposer@decomposer_3d: coacd_3d
  - /selector: fixed
  - _self_

decomposer_2d:
  plugin: none
selector:
  source: 3d
