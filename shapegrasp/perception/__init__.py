"""Perception helpers: support-plane fitting, weight-free segmentation, object point
clouds, and a small synthetic RGB-D renderer for the sample frame and tests."""
