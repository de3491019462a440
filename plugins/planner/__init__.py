"""Built-in planner plugins: one module per plugin, named as it is registered."""
