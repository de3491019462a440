"""Built-in llm plugins: one module per plugin, named as it is registered."""
