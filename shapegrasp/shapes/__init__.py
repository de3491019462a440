"""Shape-graph geometry: primitive fitting, colours, contacts, metric part extents, prompt text.

Import the submodule you need (``shapegrasp.shapes.prompt_text`` ...); this package itself
imports nothing heavy so the reasoner can use the prompt text without loading OpenCV.
"""
