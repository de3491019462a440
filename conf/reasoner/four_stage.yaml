# The paper's four-prompt chain (Fig. 4): part reasoning -> {node: part} -> task reasoning
# -> {node: score}, in one conversation with the `llm` backend. Ablations: Table III.
plugin: four_stage
part_identification: true   # stages 1-2 (false: labels are empty, scores asked without part names)
task_reasoning: true        # stage 3 (false: scores asked right after the labels)
use_object_name: true       # false: the prompt says "an object" instead of the name
score_min: 0.0              # task score range stated in the prompt
score_max: 10.0
max_repairs: 2              # re-asks after an invalid structured reply, then the run fails
tell_gripper_width: null    # null: follow robot.tell_llm_gripper_width; true/false: override
gripper_max_width_cm: null  # null: robot.gripper_max_width_cm
include_width: null         # per-node width in the graph text; null: only when the gripper width is told
prompts_dir: null           # folder of templates replacing the built-in shapegrasp/prompts/*.txt
