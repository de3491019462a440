"""Grasp-and-lift episodes with the simulated Jaco on objects made in the test."""
from __future__ import annotations

import numpy as np
import pytest

from shapegrasp.sim.episode import run_episode
from shapegrasp.sim.handle import SimulationHandle
from shapegrasp.sim.scene_builder import build_world, pose_tuple, settle
from support.sim_objects import episode_config, hammer_spec, top_down

pytestmark = [pytest.mark.sim, pytest.mark.slow]


@pytest.fixture(scope="module")
def hammer_world():
    """The test hammer settled on the table, rotated 30 degrees about z."""
    import sapien

    spec = hammer_spec()
    yaw = np.radians(30.0)
    world = build_world(spec, sapien.Pose([0.02, 0.01, 0.002], [np.cos(yaw / 2), 0, 0, np.sin(yaw / 2)]),
                        timestep=1 / 250, render=False)
    settle(world)
    return SimulationHandle(object_spec=spec, object_pose=pose_tuple(world.body.entity_pose), seed=0,
                            accepted_parts=["handle"])


def _handle_grasp(handle: SimulationHandle) -> np.ndarray:
    """Top-down grasp on the handle's centre (top surface), closing across it."""
    from shapegrasp.sim.jaco import pose_to_matrix
    from shapegrasp.sim.scene_builder import pose_from_tuple

    O = pose_to_matrix(pose_from_tuple(handle.object_pose))
    part = handle.object_spec.parts[0]
    top = O @ np.array([part.position[0], 0.0, 2 * part.size[2], 1.0])
    across = O[:3, 1]  # object y: across the handle
    return top_down(top[:3], across)


def test_handle_grasp_lifts_and_is_deterministic(hammer_world):
    T = _handle_grasp(hammer_world)
    cfg = episode_config(hold_s=0.5, frames=3)
    a = run_episode(hammer_world, T, cfg)
    assert a.success, a.reason
    assert a.lift_height_m >= 0.05
    assert "handle" in a.touched_parts and "handle" in a.parts_in_hand_at_end
    assert len(a.frames) == 3 and a.frames[0].dtype == np.uint8
    b = run_episode(hammer_world, T, cfg, render_frames=False)
    assert b.success and b.lift_height_m == pytest.approx(a.lift_height_m, abs=1e-6)


def test_grasp_on_empty_table_fails_with_reason(hammer_world):
    T = top_down((-0.15, -0.15, 0.0), (1.0, 0.0))
    res = run_episode(hammer_world, T, episode_config(hold_s=0.2, frames=0), render_frames=False)
    assert res.attempted and not res.success
    assert "never touched" in res.reason and res.touched_parts == []
    assert res.lift_height_m < 0.01


def test_unreachable_grasp_is_a_recorded_failure(hammer_world):
    T = top_down((1.6, 0.0, 0.05), (0.0, 1.0))
    res = run_episode(hammer_world, T, episode_config(frames=0), render_frames=False)
    assert not res.attempted and not res.success
    assert res.reason.startswith("unreachable")
