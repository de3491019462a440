# Simulated Kinova Jaco 2 (j2n6s300) in SAPIEN: home -> pre-grasp (planned around the observed scene, motion=planned), descend, close, lift, hold. Needs scene=sim.
# Parameters and their defaults: GraspLiftSettings in shapegrasp/sim/grasp_plan.py (JacoSim.Params).
defaults:
  - /schema/executor/jaco_sim@_here_
  - _self_
