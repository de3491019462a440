"""Helpers for the simulation tests: small objects made directly from parts, top-down grasps."""
from __future__ import annotations

import numpy as np
from shapegrasp.sim.object_spec import ObjectSpec, PartSpec


def hammer_spec() -> ObjectSpec:
    """A hammer: a wooden handle box (25 x 2.4 x 2.4 cm) and a steel head box."""
    return ObjectSpec(object_id="test_hammer", category="hammer", parts=[
        PartSpec(name="handle", shape="box", size=(0.10, 0.012, 0.012), position=(-0.03, 0.0, 0.012),
                 color=(0.7, 0.45, 0.2), density=700.0),
        PartSpec(name="head", shape="box", size=(0.015, 0.045, 0.018), position=(0.085, 0.0, 0.018),
                 color=(0.3, 0.3, 0.35), density=4000.0)])


def box_spec() -> ObjectSpec:
    return ObjectSpec(object_id="test_box", category="box", parts=[
        PartSpec(name="body", shape="box", size=(0.05, 0.03, 0.02), position=(0.0, 0.0, 0.02),
                 color=(0.1, 0.6, 0.2))])


def top_down(position, closing_dir) -> np.ndarray:
    """4x4 gripper pose: approach straight down, fingers closing along ``closing_dir`` (horizontal)."""
    x = np.array([*closing_dir[:2], 0.0], dtype=float)
    x /= np.linalg.norm(x)
    z = np.array([0.0, 0.0, -1.0])
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x, np.cross(z, x), z, position
    return T


def episode_config(**over):
    """An EpisodeConfig with the `jaco_sim` executor's parameter defaults (its Params), ``over`` replaced."""
    from shapegrasp.registry import registry
    from shapegrasp.sim.episode import EpisodeConfig

    return EpisodeConfig.from_params(registry("executor").get("jaco_sim").Params(), **over)


def stereo_sensor(**over):
    """The `sim` scene's stereo sensor at its parameter defaults (its Params), ``over`` replaced."""
    from dataclasses import replace

    from shapegrasp.registry import registry

    p = registry("scene").get("sim").Params(object="mug", task="pick up")  # the two without a default
    return replace(p.stereo_sensor(), **over)
