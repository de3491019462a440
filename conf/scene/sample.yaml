# The bundled sample frame: a hammer on a table (shapegrasp/data/sample, made by scripts/make_sample.py).
plugin: sample
path: null                   # another sample folder (rgb.png, depth.png, camera.json, request.json)
in_points: null              # [[u, v], ...]; null: the sample's request.json
object_name: ${object}       # root key `object` (hammer)
task: ${task}                # root key `task` (hand over)
object_attributes: ${object_attributes}
ground_truth: true           # attach the sample's ground-truth part labels (for metrics)
