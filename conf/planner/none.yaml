# No grasp planner: the run ends with the part labels, scores and the selected part.
plugin: none
