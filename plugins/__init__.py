"""Built-in stage plugins, installed as `shapegrasp_plugins` (see setup.py)."""
