"""Built-in pointcloud plugins: one module per plugin, named as it is registered."""
