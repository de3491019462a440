# Use the mask given with the observation (scene.mask=MASK.png, or a simulator's exact mask).
plugin: mask
keep_all_blobs: false        # true: keep every blob, not just those holding the in-points
seed_radius_px: 6            # an in-point this close to a blob selects it
min_area_px: 50              # a smaller mask is an error
