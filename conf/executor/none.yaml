# No executor: the run ends with the grasp pose.
plugin: none
