"""Executor `jaco_sim`: the simulated Kinova Jaco tries the planned grasp and lifts."""
from __future__ import annotations

import logging
from typing import Any, ClassVar

import numpy as np
from pydantic import Field

from shapegrasp.artifacts import ExecutionOutcome, GraspPose, Observation
from shapegrasp.errors import InputError
from shapegrasp.registry import register
from shapegrasp.sim.handle import SimulationHandle
from shapegrasp.stage_kinds import Executor

log = logging.getLogger("shapegrasp")


def grasp_matrix(grasp: GraspPose, observation: Observation) -> np.ndarray:
    """The planned gripper pose as a 4x4 world matrix (from the world fields or via camera_to_world)."""
    T = np.eye(4)
    if grasp.position_world_m is not None and grasp.rotation_world is not None:
        T[:3, :3] = np.asarray(grasp.rotation_world, dtype=float)
        T[:3, 3] = grasp.position_world_m
        return T
    if observation.camera_to_world is None:
        raise InputError("the grasp has no world pose and the observation no camera_to_world; "
                         "executor jaco_sim needs scene=sim")
    C = np.eye(4)
    C[:3, :3] = np.asarray(grasp.rotation_camera, dtype=float)
    C[:3, 3] = grasp.position_camera_m
    return np.asarray(observation.camera_to_world, dtype=float) @ C


@register("jaco_sim")
class JacoSim(Executor):
    """Kinova Jaco 2 (j2n6s300) in SAPIEN: from home to a pre-grasp above the pose, descend, close, lift, hold.

    The arm starts at its home configuration and moves to the pre-grasp (IK) on a
    minimum-jerk joint trajectory within its joint velocity limits; an arm or hand link
    touching the object or the table on the way is a recorded failure.

    ``success``: the object rose at least ``success_rise_m`` and the hand still touches it at
    the end (the lenient figure). ``pinched``: at the end of the hold the object is pressed
    between the thumb and a finger (opposite sides); ``pad_parts`` names the parts each side's
    pads press on then, so a scorer can ask for an accepted part and no avoided one (the
    benchmark's strict Lift Success). ``touched_parts`` lists every part a finger touched at any
    moment. An unreachable pose or a physics blow-up is a recorded failure, not an error.
    """

    inputs: ClassVar[dict[str, type]] = {"observation": Observation, "grasp": GraspPose,
                                         "simulation": SimulationHandle}
    input_hints: ClassVar[dict[str, str]] = {
        "simulation": "the simulated Jaco needs the simulated scene: add scene=sim"}

    class Params(Executor.Params):
        pregrasp_m: float = Field(0.10, gt=0, le=0.3, description="pre-grasp distance above the grasp, m")
        lift_m: float = Field(0.10, gt=0, le=0.3, description="how high to lift, m")
        grasp_depth_m: float = Field(0.02, ge=0, le=0.1,
                                     description="go this far past the planned (surface) point along the approach, m")
        table_clearance_m: float = Field(0.0015, ge=0, description="fingertips stay this far above the table, m")
        approach_speed: float = Field(1.0, gt=0, le=1.0,
                                      description="approach from home at this fraction of the joint velocity limits")
        hold_s: float = Field(1.0, ge=0, description="hold time after the lift, s")
        success_rise_m: float = Field(0.05, gt=0, description="rise that counts as a lift, m")
        ik_random_seeds: int = Field(8, ge=0, le=100, description="random IK restarts besides the fixed seeds")
        gif_frames: int = Field(8, ge=0, le=60, description="frames in lift.gif (0 = no GIF)")
        attempt_infeasible: bool = Field(True, description="also try grasps the planner marked too wide")
        keep_thumb_side: bool = Field(True, description=(
            "put the thumb on the side the planned closing axis points to (the planner may need it there: "
            "the two fingers' side has room between the pads, the thumb's does not); the hand is turned "
            "half a turn only when that pose is out of reach. False: either side, whichever the arm "
            "reaches with the least joint motion"))
        retries: int = Field(0, ge=0, le=5, description=(
            "after a failed lift, try the planner's next feasible grasps (GraspPose.alternatives, the next "
            "nodes of the ranking) up to this many times; every attempt is recorded in 'attempts'"))

    def run(self, observation: Observation, grasp: GraspPose, simulation: SimulationHandle) -> ExecutionOutcome:
        p = self.params
        if not grasp.feasible and not p.attempt_infeasible:
            return ExecutionOutcome(executor="jaco_sim", attempted=False, success=False,
                                    reason="the planner marked the grasp infeasible (part wider than the gripper)")
        plan = [grasp, *grasp.alternatives[:p.retries]]
        outcomes: list[ExecutionOutcome] = []
        for k, g in enumerate(plan):
            name = "lift.gif" if k == 0 else f"lift_{k + 1}.gif"
            outcomes.append(self._attempt(observation, g, simulation,
                                          gif=self.picture_path(name) if p.gif_frames > 0 else None))
            if outcomes[-1].success:
                break
        final = outcomes[-1]
        if len(plan) > 1 or p.retries:
            final.attempts = [{"attempt": i + 1, "node_id": g.node_id, "label": g.label, "success": o.success,
                               "attempted": o.attempted, "reason": o.reason, "lift_height_m": o.lift_height_m,
                               "pad_parts": o.pad_parts, "pinched": o.pinched, "touched_parts": o.touched_parts}
                              for i, (g, o) in enumerate(zip(plan, outcomes))]
            if len(outcomes) > 1:
                final.reason = (f"attempt {len(outcomes)} of {len(plan)} (node {plan[len(outcomes) - 1].node_id}): "
                                f"{final.reason}")
        return final

    def _attempt(self, observation: Observation, grasp: GraspPose, simulation: SimulationHandle,
                 gif: Any) -> ExecutionOutcome:
        """One grasp-and-lift in a world rebuilt as observed (the retries start from the observed state)."""
        from shapegrasp.sim.episode import EpisodeConfig, run_episode

        p = self.params
        T = grasp_matrix(grasp, observation)
        accepted = list(simulation.accepted_parts)
        cfg = EpisodeConfig.from_params(p, frames=p.gif_frames if gif is not None else 0)
        try:
            res = run_episode(simulation, T, cfg, render_frames=gif is not None)
        except RuntimeError as exc:  # SAPIEN/PhysX raise RuntimeError; record, do not crash the run
            log.warning("jaco_sim: simulator error: %s", exc)
            return ExecutionOutcome(executor="jaco_sim", attempted=False, success=False,
                                    reason=f"simulator error: {exc}")
        artifacts: dict[str, str] = {}
        if gif is not None and res.frames:
            import imageio

            imageio.mimsave(gif, res.frames, duration=0.25, loop=0)
            artifacts["lift_gif"] = gif.name
        details = dict(res.details)
        details.update({"parts_in_hand_at_end": res.parts_in_hand_at_end, "accepted_parts": accepted,
                        "touched_accepted_part": bool(set(res.touched_parts) & set(accepted)),
                        "grasp_world": T.round(5).tolist(), "grasp_feasible": grasp.feasible})
        pinched = bool(res.pad_parts.get("thumb")) and bool(res.pad_parts.get("finger_1")
                                                             or res.pad_parts.get("finger_2"))
        return ExecutionOutcome(executor="jaco_sim", attempted=res.attempted, success=res.success,
                                lift_height_m=round(float(res.lift_height_m), 4),
                                touched_parts=res.touched_parts, reason=res.reason, artifacts=artifacts,
                                details=details, pad_parts=res.pad_parts, pinched=pinched)
