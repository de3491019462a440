"""Built-in decomposer plugins: one module per plugin, named as it is registered."""
