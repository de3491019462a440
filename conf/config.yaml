# ShapeGrasp root config. Each group under conf/ picks one plugin for one stage kind;
# conf/<kind>/<option>.yaml mirrors plugins/<kind>/<option>.py, whose Params hold every
# parameter's default (an option file holds only what it changes; see shapegrasp/config_schema.py).
defaults:
  - scene: sample
  - segmenter: depth_plane
  - pointcloud: masked_depth
  - decomp: both             # both (the paper's rule + layout evidence) | heuristic (the paper's rule) | 2d | 3d
  - graph: shape_graph
  - reasoner: four_stage
  - llm: offline             # offline | gpt4 | starling | litellm (any litellm model string)
  - planner: centroid_pca
  - executor: none           # none | jaco_sim
  - robot: jaco
  - override hydra/job_logging: shapegrasp
  - override hydra/help: shapegrasp
  - override hydra/callbacks: sweep_summary   # a multirun ends with summary.csv/.md of its jobs
  - _self_

object: hammer               # the object's name, as the user would say it (default: the bundled sample's)
task: hand over              # what to do with it
object_attributes: []        # e.g. [hot]

seed: 0
debug: false                 # true: show full tracebacks
print_dag: false             # true: print the stage graph for this config and exit
pictures: true               # write mask/parts/shapes/overlay pictures into the run dir
cache_dir: ${oc.env:SHAPEGRASP_CACHE_DIR,.cache/shapegrasp}

# The grasp in robot conventions (result.json `grasp_pose`: ROS PoseStamped fields, see
# shapegrasp/grasping/poses.py): frame ids, and the camera's pose in the robot base frame.
frames:
  camera_frame_id: camera_optical_frame   # optical convention: x right, y down, z forward
  base_frame_id: base_link
  world_frame_id: world      # the camera file's camera_to_world, when it has one
  camera_to_base: null       # 4x4 row-major pose of the camera in the base frame; null: no base pose
  stamp_s: 0.0               # header stamp (s); 0 = "latest" to tf2

# What a benchmark row is; the experiment files (conf/experiment/*.yaml, +experiment=<name>)
# set it, and the benchmark reads it to name, group and compare its rows.
variant:
  name: main                 # the row's id in results.jsonl
  table: main                # main | table1 | table2 | table3
  title: ShapeGrasp (this configuration)
  needs: null                # what a row needs that may be missing (an API key, a server)
  paper: {}                  # the paper's figures for this row, e.g. {part_selection: 0.92}

plugins:
  modules: []                # extra modules to import (they register their plugins)
  paths: []                  # folders to put on sys.path first

# Stage slots and the plugin kind each takes. A slot whose plugin is `none` is left out.
pipeline:
  scene: scene
  segmenter: segmenter
  pointcloud: pointcloud
  decomposer_2d: decomposer
  decomposer_3d: decomposer
  selector: selector
  graph: graph
  reasoner: reasoner
  planner: planner
  executor: executor

# Component slots and their kind: built before any stage runs, for the stages that require
# them (the reasoner requires `llm`), so a missing key or a bad model string fails at once.
components:
  llm: llm

hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S-%f}
  sweep:
    dir: outputs/multirun/${now:%Y-%m-%d}/${now:%H-%M-%S}
    subdir: ${hydra.job.num}
  job:
    chdir: false
