"""Built-in selector plugins: one module per plugin, named as it is registered."""
