# 3D convex decomposition (C3D): object points as a voxel-column mesh on the support plane, split by CoACD.
plugin: coacd_3d
gamma_start: 0.2             # first CoACD concavity threshold tried
gamma_step: 0.025            # lowered by this per try ...
gamma_floor: 0.01            # ... down to this floor
min_parts: 2                 # stop at this many meaningful parts
min_part_fraction: 0.02      # meaningful part: >= this fraction of the object's image area (smaller: merged into a neighbour)
voxel_size_m: 0.0            # voxel edge in metres; 0 = footprint's longer side / grid_cells
grid_cells: 40               # cells along the footprint's longer side when voxel_size_m is 0
max_grid_cells: 160          # coarsen the voxel so no side has more cells than this
min_points: 50               # fewer valid object points: 3D unavailable (the heuristic then uses 2D)
simplify_px: 2.0             # tolerance of the mask outline the parts are clipped to, pixels
part_outline: visible        # visible: hull of the pixels seen on the part | projected: its 3D hull through the intrinsics
max_assign_points: 20000     # object points (regular pixel lattice) used to find which part each pixel sees
preprocess_mode: "off"       # CoACD manifold preprocessing: off | auto | on (the voxel mesh is already watertight)
preprocess_resolution: 30    # CoACD remeshing resolution when preprocessing
resolution: 2000             # CoACD surface samples for the concavity metric
mcts_iterations: 60          # CoACD tree-search iterations per cut
mcts_max_depth: 2            # CoACD tree-search depth
mcts_nodes: 10               # CoACD candidate cut planes per search node
max_convex_hull: -1          # cap on CoACD's part count (-1: none)
seed: 0                      # CoACD random seed
cache: true                  # reuse CoACD results under cache_dir/decomposition
