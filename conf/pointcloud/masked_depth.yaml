# Object points from the masked depth, depth confidence, support plane.
plugin: masked_depth
confidence_threshold: 0.5    # with a confidence map and no scene.confidence_threshold: untrusted below this
outlier_mad_k: 4.0           # outlier margin in robust sigmas (1.4826 x MAD) beyond the object's depth range
outlier_percentile: 2.0      # the object's depth range = [p, 100-p] percentiles of the mask's depths
outlier_min_margin_m: 0.02   # least outlier margin beyond that range, m
below_plane_tol_m: 0.01      # points this far below the support plane are outliers, m
flying_step_m: 0.01          # further than this (m) from the median depth of its mask neighbours = flying pixel; 0 = off
plane_threshold_m: 0.008     # RANSAC inlier distance for the support plane, m
plane_exclude_px: 5          # pixels around the mask left out of the plane fit
min_plane_points: 200        # least valid pixels outside the mask to fit a plane
min_plane_fraction: 0.3      # least inlier share for a plane to count
