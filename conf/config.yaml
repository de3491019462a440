# ShapeGrasp root config. Each group under conf/ picks one plugin for one stage kind;
# conf/<kind>/<option>.yaml mirrors plugins/<kind>/<option>.py.
defaults:
  - scene: sample
  - segmenter: depth_plane
  - pointcloud: masked_depth
  - decomp: heuristic        # heuristic | 2d | 3d: which decomposers run and how C* is chosen
  - graph: shape_graph
  - reasoner: four_stage
  - llm: offline             # offline | gpt4 | starling | litellm (any litellm model string)
  - planner: centroid_pca
  - executor: none           # none | jaco_sim
  - robot: jaco
  - override hydra/job_logging: shapegrasp
  - override hydra/help: shapegrasp
  - _self_

object: hammer               # the object's name, as the user would say it
task: hand over              # what to do with it
object_attributes: []        # e.g. [hot]

seed: 0
debug: false                 # true: show full tracebacks
print_dag: false             # true: print the stage graph for this config and exit
pictures: true               # write mask/parts/shapes/overlay pictures into the run dir
cache_dir: ${oc.env:SHAPEGRASP_CACHE_DIR,.cache/shapegrasp}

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

hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S-%f}
  sweep:
    dir: outputs/multirun/${now:%Y-%m-%d}/${now:%H-%M-%S}
    subdir: ${hydra.job.num}
  job:
    chdir: false
