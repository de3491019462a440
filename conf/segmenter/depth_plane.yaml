# Weight-free default: support-plane removal on depth + the region holding the in-points, refined on colour.
plugin: depth_plane
use_given_mask: true         # a mask given with the observation (scene.mask, simulator) is used as is
plane_threshold_m: 0.008     # RANSAC inlier distance to the support plane, m
min_plane_fraction: 0.3      # least share of valid pixels on the plane for it to be the support surface
min_height_m: 0.01           # higher than this above the plane = object candidate, m
depth_step_m: 0.015          # height jump between neighbours that separates surfaces, m
colour_tol: 10.0             # colour difference that separates regions (lightness x colour_l_weight, chroma x 150)
colour_l_weight: 0.5         # weight of lightness (<1 tolerates shading)
small_segment_px: 12         # regions with at most this many core pixels are specks
max_hole_px: 40              # enclosed holes up to this area are always filled
seed_radius_px: 6            # an in-point off every region snaps to one within this radius
grow_invalid_iters: 4        # px the mask may grow over edges / no-depth pixels coloured like the object
min_valid_depth_fraction: 0.05  # less valid depth than this: colour-only segmentation (noted)
min_area_px: 50              # a smaller mask is an error
max_area_fraction: 0.6       # a larger share of the image is an error (leaked into the background)
