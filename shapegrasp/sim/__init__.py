"""Simulation: objects made of labelled parts, the SAPIEN scene, the Kinova Jaco."""
