"""Built-in graph plugins: one module per plugin, named as it is registered."""
