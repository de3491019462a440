# The paper's four-prompt chain (Fig. 4): part reasoning -> {node: part} -> task reasoning
# -> {node: score}, in one conversation with the `llm` component. Ablations (Table III):
# reasoner.part_identification=false, reasoner.task_reasoning=false, reasoner.use_object_name=false.
# Parameters and their defaults: the chain's in shapegrasp/reasoning/chain.py (ChainSettings), extended by
# plugins/reasoner/four_stage.py (FourStageReasoner.Params: gripper width, graph text, prompts).
defaults:
  - /schema/reasoner/four_stage@_here_
  - _self_
