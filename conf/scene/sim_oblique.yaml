# The simulated scene seen obliquely, with clutter (the benchmark's `--camera oblique`): the camera
# on a sphere around the object, elevation drawn in camera_elevation_range_deg and azimuth in
# [0, 360) per seed and object, and neighbour objects touching it; stereo depth as in `sim`.
# Parameters and their defaults: CatalogSceneSettings in shapegrasp/sim/catalog_scene.py (SimScene.Params).
defaults:
  - sim
  - _self_
camera_placement: orbit
clutter: 2
