# Top-down grasp at the best node's centre, fingers closing across its principal axis (paper Sec. III-D).
# The gripper's width and margin come from the robot config (robot.gripper_max_width_cm, robot.grasp_margin_cm).
plugin: centroid_pca
fallback_to_next: true       # best node too wide / without 3D points -> try the next in the ranking
min_points: 10               # fewest valid 3D points a node needs to be grasped
top_quantile: 0.9            # quantile of point heights above the plane taken as the part's top
top_band_cm: 1.5             # points this close below the top give the in-plane centre (0 = all)
extent_trim: 0.02            # quantile trimmed at each end when measuring the width
use_all_pixels: true         # in-plane geometry from all the part's pixels (holes in the depth placed on the plane)
