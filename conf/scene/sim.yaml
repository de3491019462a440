# SAPIEN simulation: one catalog object on a table, seen by an overhead RGB-D camera.
# Parameters and their defaults: CatalogSceneSettings in shapegrasp/sim/catalog_scene.py (SimScene.Params).
defaults:
  - /schema/scene/sim@_here_
  - _self_
object: ${object}            # a catalog object id (hammer_02) or category (hammer): root key object
task: ${task}
object_attributes: ${object_attributes}  # empty: the catalog task's attributes
