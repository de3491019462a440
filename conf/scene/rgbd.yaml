# Your own RGB-D frame from files:
#   python -m shapegrasp scene=rgbd scene.rgb=RGB scene.depth=DEPTH scene.camera=CAMERA.json \
#     scene.in_points='[[u,v],[u,v]]' object=mug task='pick up'
plugin: rgbd
rgb: ???                     # colour image: PNG/JPG (read as RGB) or .npy H x W x 3
depth: ???                   # depth: 16-bit PNG (mm), .npy/.npz (float m or integer units)
camera: ???                  # camera JSON: fx, fy, cx, cy (pixels), optional depth_scale (m per unit)
in_points: ???               # pixels on the object [[u, v], ...]
mask: null                   # optional object mask (PNG/NPY); the segmenter then uses it
confidence: null             # optional depth-confidence map (PNG /255, or NPY)
confidence_threshold: null   # untrusted below this (null: pointcloud.confidence_threshold)
depth_scale: null            # metres per depth unit; overrides the camera file (null: file, else dtype default)
object_name: ${object}       # the object's name (root key `object`)
task: ${task}                # what to do with it (root key `task`)
object_attributes: ${object_attributes}
