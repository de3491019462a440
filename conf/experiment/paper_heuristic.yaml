# @package _global_
# Paper Table I, "Heuristic": both decomposers and the paper's selection rule exactly (decomp=heuristic),
# beside the default decomp=both (the same rule plus layout evidence).
defaults:
  - override /decomp: heuristic
variant:
  name: paper_heuristic
  table: table1
  title: Heuristic, the paper's rule (`decomp=heuristic`)
  paper: {part_selection: 0.92}
