# Top-down grasp at the best node's centre, fingers closing across its principal axis (paper Sec. III-D).
# The gripper's width and margin come from the robot config (robot.gripper_max_width_cm, robot.grasp_margin_cm).
# Parameters and their defaults: TopDownSettings in shapegrasp/grasping/top_down_settings.py (CentroidPCAPlanner.Params).
defaults:
  - /schema/planner/centroid_pca@_here_
  - _self_
