"""Strict lift success can fail in physics: a grasp that touches the object and still slips.

The fingers touch the part in every episode here; only the physics decides. A hammer with a
heavy steel head held at the far end of its handle pivots about the grasp and its body does
not rise 5 cm; held near its centre of mass it lifts. A cylinder lying on the table, grasped
off its axis, rolls out between the fingers; grasped over its axis, it is pinched and lifted.
"""
from __future__ import annotations

import numpy as np
import pytest
import sapien

from shapegrasp.artifacts import ExecutionOutcome
from shapegrasp.bench.metrics import strict_lift
from shapegrasp.sim.episode import run_episode
from shapegrasp.sim.handle import SimulationHandle
from shapegrasp.sim.jaco import pose_to_matrix
from shapegrasp.sim.object_spec import ObjectSpec, PartSpec
from shapegrasp.sim.scene_builder import build_world, pose_from_tuple, pose_tuple, settle
from support.sim_objects import episode_config, top_down

pytestmark = [pytest.mark.sim, pytest.mark.slow]

HEAVY_HAMMER = ObjectSpec(object_id="heavy_hammer", category="hammer", parts=[
    PartSpec(name="handle", shape="box", size=(0.15, 0.012, 0.012), position=(-0.05, 0.0, 0.012),
             color=(0.7, 0.45, 0.2), density=600.0),
    PartSpec(name="head", shape="box", size=(0.02, 0.05, 0.02), position=(0.12, 0.0, 0.02),
             color=(0.3, 0.3, 0.35), density=7800.0)])
CYLINDER = ObjectSpec(object_id="lying_cylinder", category="bottle", parts=[
    PartSpec(name="body", shape="cylinder", size=(0.035, 0.08), position=(0.0, 0.0, 0.035),
             color=(0.2, 0.5, 0.2), density=900.0)])


def _settled(spec: ObjectSpec) -> SimulationHandle:
    world = build_world(spec, sapien.Pose([0.02, 0.01, 0.002]), timestep=1 / 250, render=False)
    settle(world)
    return SimulationHandle(object_spec=spec, object_pose=pose_tuple(world.body.entity_pose), seed=0)


def _outcome(handle: SimulationHandle, local_xyz, closing_local=(0.0, 1.0, 0.0)) -> ExecutionOutcome:
    O = pose_to_matrix(pose_from_tuple(handle.object_pose))
    at = O @ np.array([*local_xyz, 1.0])
    res = run_episode(handle, top_down(at[:3], O[:3, :3] @ np.array(closing_local)),
                      episode_config(hold_s=1.0, frames=0), render_frames=False)
    assert res.touched_parts, "the fingers must touch the object: only the physics may decide"
    pinched = bool(res.pad_parts.get("thumb")) and bool(res.pad_parts.get("finger_1") or res.pad_parts.get("finger_2"))
    return ExecutionOutcome(executor="jaco_sim", attempted=res.attempted, success=res.success,
                            lift_height_m=res.lift_height_m, touched_parts=res.touched_parts,
                            pad_parts=res.pad_parts, pinched=pinched, reason=res.reason)


def test_a_heavy_head_held_far_from_the_centre_of_mass_pivots_and_fails():
    handle = _settled(HEAVY_HAMMER)
    far = _outcome(handle, (-0.18, 0.0, 0.024))  # the handle's free end, 30 cm from the head
    ok, why = strict_lift(far, ["handle"], ["head"])
    assert set(far.pad_parts["thumb"]) == {"handle"}  # pinched on the handle ...
    assert not ok and "rose" in why  # ... and still the hammer does not rise 5 cm
    near = _outcome(handle, (0.04, 0.0, 0.024))  # near the centre of mass
    assert strict_lift(near, ["handle"], ["head"]) == (True, "")


def test_a_lying_cylinder_grasped_off_its_axis_rolls_out():
    handle = _settled(CYLINDER)
    off = _outcome(handle, (0.0, 0.04, 0.04))  # 4 cm beside the axis: one side meets the curve first
    ok, why = strict_lift(off, ["body"], [])
    assert not ok and not off.pinched
    over = _outcome(handle, (0.0, 0.0, 0.07))
    assert strict_lift(over, ["body"], [])[0] and over.pinched
