"""Built-in scene plugins: one module per plugin, named as it is registered."""
