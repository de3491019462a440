"""Built-in executor plugins: one module per plugin, named as it is registered."""
