# Object points from the masked depth, depth confidence; the support plane (the segmenter's, else fitted here).
# Parameters and their defaults: the object points' in shapegrasp/perception/object_points.py (ObjectPointsSettings),
# extended by plugins/pointcloud/masked_depth.py (MaskedDepthPointCloud.Params: the support plane fit).
defaults:
  - /schema/pointcloud/masked_depth@_here_
  - _self_
