"""Convex decomposition (SPEC steps 4-5): meshing a mask or a point cloud, running CoACD,
searching the concavity threshold, and mapping the convex parts back to image polygons.

2D: ``mask_polygon`` (mask -> polygon), ``slab_mesh`` (polygon -> flat slab mesh),
``mask_decomposition``. 3D (``point_decomposition``): ``depth_completion``,
``support_lattice`` (the voxel lattice on the support plane), ``column_solid`` (column tops,
silhouette cone, basin fill), ``voxel_mesh`` (well-composed voxels -> closed mesh),
``voxel_convexity`` (the gate and merge test), ``column_parts`` (parts as column sets),
``visible_parts`` (pixels -> part polygons). Shared: ``coacd_runner`` (one CoACD call),
``cached_coacd`` and ``cache`` (on-disk CoACD results), ``part_polygons`` (clipped image
polygons, small-part folding), ``threshold_search`` (the gamma loop), ``pictures``.
"""

# Bump when a change here alters what a cached CoACD result would be.
CODE_VERSION = "decomposition-2"
