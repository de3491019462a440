# SAPIEN simulation: one catalog object on a table, seen by an overhead RGB-D camera.
plugin: sim
object: ${object}                       # catalog object id (hammer_02) or category (hammer)
task: ${task}                           # the task given to the pipeline
object_attributes: ${object_attributes} # empty = the catalog task's attributes
seed: null                              # placement/noise seed; null = the run's seed
width: 320                              # image width, pixels
height: 240                             # image height, pixels
fovy_deg: 45.0                          # vertical field of view, degrees
camera_height_m: 0.6                    # camera height above the table, m
camera_tilt_deg: 10.0                   # camera tilt from straight down, degrees
depth_noise_m: 0.001                    # depth noise std at the camera height (grows with z^2), m
depth_model: stereo                     # stereo: passive-stereo failures (by material, at edges); ideal: rendered depth
dropout_glossy: 0.1                     # stereo: share of glossy pixels (glazed, shiny plastic) without depth
dropout_metal: 0.4                      # stereo: share of polished-metal pixels without depth
dropout_glass: 0.8                      # stereo: share of glass pixels without depth
glass_see_through: 0.5                  # stereo: share of the other glass pixels reading the table behind
stereo_baseline_m: 0.02                 # stereo: baseline (Oak-D SR: 2 cm), m; sets the occlusion band at edges
dropout_blob_px: 2.0                    # stereo: size of the failure blobs, pixels (0 = single pixels)
max_offset_m: 0.03                      # largest random x/y offset of the object, m
random_yaw: true                        # rotate the object by a random yaw
n_in_points: 1                          # in-points placed inside the object's mask
