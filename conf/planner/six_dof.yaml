# Ranked 6-DoF grasp candidates on the chosen part: the centroid_pca top-down grasp first, then approaches
# sampled round the part's visible surface normals and from the camera's side, each checked against the
# observed scene (collision, opening, pads on the part and not on avoided parts, reachability) and scored.
# Parameters and their defaults: SixDofSettings in shapegrasp/grasping/six_dof.py (SixDofPlanner.Params).
defaults:
  - /schema/planner/six_dof@_here_
  - _self_
