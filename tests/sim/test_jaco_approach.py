"""The approach from home: the arm really starts retracted, reaches the pre-grasp, and a blocked path fails."""
from __future__ import annotations

import numpy as np
import pytest

from shapegrasp.sim.episode import grasp_target, run_episode
from shapegrasp.sim.handle import SimulationHandle
from shapegrasp.sim.jaco import HOME, min_jerk, min_jerk_duration, wrap_near
from shapegrasp.sim.jaco_urdf import VELOCITY
from shapegrasp.sim.object_spec import ObjectSpec, PartSpec
from support.sim_objects import box_spec, episode_config, top_down

pytestmark = [pytest.mark.sim]


def test_min_jerk_profile_and_duration():
    s = np.linspace(0, 1, 101)
    y = min_jerk(s)
    assert y[0] == 0.0 and y[-1] == pytest.approx(1.0)
    assert np.all(np.diff(y) >= 0)
    v = np.gradient(y, s)
    assert v[0] == pytest.approx(0.0, abs=0.02) and v[-1] == pytest.approx(0.0, abs=0.02)
    assert v.max() == pytest.approx(1.875, abs=0.01)  # peak velocity of a quintic
    q0, q1 = np.zeros(6), np.array([1.26, 0, 0, 0, 0, 0])
    T = min_jerk_duration(q0, q1)
    assert T == pytest.approx(1.875 * 1.26 / VELOCITY[0])  # the fastest move within joint 1's limit
    assert min_jerk_duration(q0, q1, speed=0.5) == pytest.approx(2 * T)
    q = wrap_near(np.array([7.0, 0.1, 0.2, -6.0, 0.0, 3.5]), np.zeros(6))
    assert np.allclose(q, [7.0 - 2 * np.pi, 0.1, 0.2, -6.0 + 2 * np.pi, 0.0, 3.5 - 2 * np.pi])


def _box_handle() -> SimulationHandle:
    return SimulationHandle(object_spec=box_spec(), object_pose=(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0), seed=0)


@pytest.mark.slow
def test_arm_starts_at_home_and_arrives_at_the_pregrasp():
    from shapegrasp.sim.jaco import Jaco
    from shapegrasp.sim.scene_builder import new_scene

    handle = _box_handle()
    T = top_down((0.0, 0.0, 0.04), (0.0, 1.0))
    cfg = episode_config(hold_s=0.3, frames=0)
    res = run_episode(handle, T, cfg, render_frames=False)
    assert res.success, res.reason
    d = res.details
    assert np.allclose(d["start_q"], HOME, atol=1e-3)
    base = np.eye(4)
    base[:3, 3] = handle.robot_base_xyz
    jaco = Jaco(new_scene(handle.timestep, render=False), base)
    target, _ = grasp_target(T, cfg, handle.table_top_z)
    pre = target[:3, 3] - target[:3, 2] * cfg.pregrasp_m
    start, arrived = jaco.fk(np.array(d["start_q"])), jaco.fk(np.array(d["pregrasp_q"]))
    assert np.linalg.norm(start[:3, 3] - pre) > 0.25  # home is far from the pre-grasp ...
    assert np.linalg.norm(arrived[:3, 3] - pre) < 3e-3  # ... and the arm got there
    assert abs(arrived[:3, 2] @ target[:3, 2]) > 0.999  # pointing along the approach
    assert not np.allclose(d["start_q"], d["pregrasp_q"], atol=0.1)
    assert d["approach_s"] >= 1.0 and d["steps"] > (d["approach_s"] + 3.0) / d["timestep"]
    again = run_episode(handle, T, cfg, render_frames=False)  # deterministic under the seed
    assert again.lift_height_m == pytest.approx(res.lift_height_m, abs=1e-6)
    assert again.details["pregrasp_q"] == d["pregrasp_q"]


@pytest.mark.slow
def test_approach_blocked_by_a_tall_box_is_a_recorded_failure():
    spec = ObjectSpec(object_id="blocked", category="box", parts=[
        PartSpec(name="body", shape="box", size=(0.03, 0.02, 0.02), position=(0.05, 0.0, 0.02)),
        PartSpec(name="tower", shape="box", size=(0.04, 0.12, 0.22), position=(-0.12, 0.0, 0.22),
                 density=3000.0)])
    handle = SimulationHandle(object_spec=spec, object_pose=(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0), seed=0)
    T = top_down((0.05, 0.0, 0.04), (0.0, 1.0))
    res = run_episode(handle, T, episode_config(hold_s=0.2, frames=0), render_frames=False)
    assert res.attempted and not res.success
    assert res.reason.startswith("collision on the approach"), res.reason
    assert "-> object" in res.reason and res.details["approach_collision"]
    assert res.lift_height_m == 0.0
