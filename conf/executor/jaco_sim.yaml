# Simulated Kinova Jaco 2 (j2n6s300) in SAPIEN: home -> pre-grasp (min-jerk), descend, close, lift, hold. Needs scene=sim.
plugin: jaco_sim
pregrasp_m: 0.10          # pre-grasp distance above the grasp, m
lift_m: 0.10              # how high to lift, m
grasp_depth_m: 0.02       # go this far past the planned (surface) point along the approach, m
table_clearance_m: 0.0015 # fingertips stay this far above the table, m
approach_speed: 1.0       # approach from home at this fraction of the joint velocity limits
hold_s: 1.0               # hold time after the lift, s
success_rise_m: 0.05      # rise that counts as a lift, m
ik_random_seeds: 8        # random IK restarts besides the fixed seeds
gif_frames: 8             # frames in lift.gif (0 = no GIF)
attempt_infeasible: true  # also try grasps the planner marked too wide
