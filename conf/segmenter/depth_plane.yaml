# Weight-free default: support-plane removal on depth + the regions holding the in-points and those joined to
# them (same colour, or another colour continuing the surface without a depth edge), refined on colour.
# Parameters and their defaults: DepthPlaneSettings in shapegrasp/perception/depth_plane_settings.py
# (DepthPlaneSegmenter.Params).
defaults:
  - /schema/segmenter/depth_plane@_here_
  - _self_
