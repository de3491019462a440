"""Built-in reasoner plugins: one module per plugin, named as it is registered."""
