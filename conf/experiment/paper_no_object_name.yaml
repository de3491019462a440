# @package _global_
# Paper Table I, "heuristic without the object name": the prompt says "an object".
reasoner:
  use_object_name: false
variant:
  name: heuristic_no_obj
  table: table1
  title: Object name withheld
  paper: {part_selection: 0.51}
