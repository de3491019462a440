"""ShapeGrasp: zero-shot task-oriented grasping as a declarative pipeline of pluggable stages.

Importing this package is cheap: heavy libraries (open3d, litellm, sapien, torch) are
imported only inside the stages that use them.
"""

__version__ = "0.1.0"
