"""Convex decomposition (SPEC steps 4-5): meshing a mask or a point cloud, running CoACD,
searching the concavity threshold, and mapping the convex parts back to image polygons.

Modules: ``mask_polygon`` (mask -> polygon), ``slab_mesh`` (polygon -> flat slab mesh),
``height_field`` (points -> watertight voxel-column mesh), ``coacd_runner`` (one CoACD
call), ``part_polygons`` (hulls -> clipped image polygons, small-part merging),
``threshold_search`` (the gamma loop), ``cache`` (on-disk CoACD results), ``pictures``.
"""

# Bump when a change here alters what a cached CoACD result would be.
CODE_VERSION = "decomposition-1"
