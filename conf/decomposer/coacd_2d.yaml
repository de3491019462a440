# 2D convex decomposition (C2D): the mask outline as a thin slab mesh, split by CoACD.
plugin: coacd_2d
gamma_start: 0.15            # first CoACD concavity threshold tried
gamma_step: 0.025            # lowered by this per try ...
gamma_floor: 0.01            # ... down to this floor
min_parts: 2                 # stop at this many meaningful parts
min_part_fraction: 0.02      # meaningful part: >= this fraction of the object's area (smaller: merged into a neighbour)
simplify_px: 2.0             # outline simplification tolerance (cv2.approxPolyDP), pixels
min_hole_fraction: 0.01      # keep holes >= this fraction of the object's area (mug handle loop); fill smaller
thickness: 0.05              # slab thickness relative to the object's longer side
preprocess_mode: "off"       # CoACD manifold preprocessing: off | auto | on (the slab is already watertight)
preprocess_resolution: 30    # CoACD remeshing resolution when preprocessing
resolution: 2000             # CoACD surface samples for the concavity metric
mcts_iterations: 60          # CoACD tree-search iterations per cut
mcts_max_depth: 2            # CoACD tree-search depth
mcts_nodes: 10               # CoACD candidate cut planes per search node
max_convex_hull: -1          # cap on CoACD's part count (-1: none)
seed: 0                      # CoACD random seed
cache: true                  # reuse CoACD results under cache_dir/decomposition
