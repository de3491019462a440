"""Executor `jaco_sim`: the simulated Kinova Jaco tries the planned grasp and lifts."""
from __future__ import annotations

import logging
from typing import Any, ClassVar

import numpy as np

from shapegrasp.artifacts import ExecutionOutcome, GraspPose, ObjectMask, Observation
from shapegrasp.errors import InputError
from shapegrasp.registry import register
from shapegrasp.sim.grasp_plan import GraspLiftSettings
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

    The arm starts at its home configuration. With ``motion: planned`` (the default) its path
    is planned in the scene the camera saw (:mod:`shapegrasp.sim.arm_plan`): the observed depth
    back-projected to columns on the observed table, the arm's URDF collision shapes; OMPL's
    RRTConnect from home to the pre-grasp, the straight descent and lift checked state by
    state, and the arm follows the planned joint path (minimum-jerk timing within the joint
    velocity limits). A grasp whose path cannot be planned gives way to the planner's next
    candidate on the same part (``GraspPose.candidates``), then to the next part
    (``alternatives``, each with its candidates); ``tried`` lists every grasp passed over
    and why. ``motion: direct``: the straight joint-space move from home, no collision model.
    An arm or hand link touching the object, a neighbour or the table on the way is a
    recorded failure.

    ``success``: the object rose at least ``success_rise_m`` and the hand still touches it at
    the end (the lenient figure). ``pinched``: at the end of the hold the object is pressed
    between the thumb and a finger (opposite sides); ``pad_parts`` names the parts each side's
    pads press on then, so a scorer can ask for an accepted part and no avoided one (the
    benchmark's strict Lift Success). ``touched_parts`` lists every part a finger touched at any
    moment. An unreachable pose or a physics blow-up is a recorded failure, not an error.
    """

    inputs: ClassVar[dict[str, type]] = {"observation": Observation, "grasp": GraspPose,
                                         "simulation": SimulationHandle, "mask": ObjectMask}
    optional_inputs: ClassVar[frozenset[str]] = frozenset({"mask"})
    input_hints: ClassVar[dict[str, str]] = {
        "simulation": "the simulated Jaco needs the simulated scene: add scene=sim"}

    Params = GraspLiftSettings  # each parameter and its default: the library's settings class
    params: GraspLiftSettings

    def run(self, observation: Observation, grasp: GraspPose, simulation: SimulationHandle,
            mask: ObjectMask | None = None) -> ExecutionOutcome:
        p = self.params
        if not grasp.feasible and not p.attempt_infeasible:
            return ExecutionOutcome(executor="jaco_sim", attempted=False, success=False,
                                    reason="the planner marked the grasp infeasible (part wider than the gripper)")
        planner, table_z = None, None
        if p.motion == "direct":  # the table height the robot goes by: the one its camera saw
            from shapegrasp.sim.collision import observed_table_height

            try:
                table_z = observed_table_height(observation.depth, observation.intrinsics,
                                                observation.camera_to_world)
            except ValueError as exc:
                raise InputError(f"executor jaco_sim: {exc}") from None
        if p.motion == "planned":
            from shapegrasp.sim.arm_plan import ArmPlanner, MotionConfig

            try:
                planner = ArmPlanner(simulation, observation, None if mask is None else mask.mask,
                                     MotionConfig.from_params(p))
            except ValueError as exc:
                raise InputError(f"executor jaco_sim cannot plan the arm's path: {exc}") from None
        parts = [grasp, *grasp.alternatives]
        outcomes: list[ExecutionOutcome] = []
        done: list[GraspPose] = []
        tried: list[dict[str, Any]] = []
        for k, part in enumerate(parts):
            if len(outcomes) > p.retries or (outcomes and outcomes[-1].success):
                break
            if planner is None and k > p.retries:
                break
            for rank, g in enumerate([part, *part.candidates] if planner is not None else [part], start=1):
                name = "lift.gif" if not outcomes else f"lift_{len(outcomes) + 1}.gif"
                out, why, plan_s = self._attempt(observation, g, simulation, planner,
                                                 gif=self.picture_path(name) if p.gif_frames > 0 else None,
                                                 table_z=table_z)
                if out is None:  # no path: the next candidate, then the next part
                    tried.append({"node_id": g.node_id, "label": g.label, "candidate": rank,
                                  "strategy": g.strategy, "reason": why, "plan_s": plan_s})
                    continue
                outcomes.append(out)
                done.append(g)
                break
        if not outcomes:
            final = ExecutionOutcome(executor="jaco_sim", attempted=False, success=False,
                                     reason=f"no grasp could be planned ({len(tried)} tried): "
                                            f"{tried[0]['reason'] if tried else 'no grasp'}",
                                     details={"cause": "no plan", "motion": planner.summary if planner else {}})
        else:
            final = outcomes[-1]
        final.tried = tried
        if len(outcomes) > 1 or p.retries or tried:
            final.attempts = [{"attempt": i + 1, "node_id": g.node_id, "label": g.label, "success": o.success,
                               "attempted": o.attempted, "reason": o.reason, "lift_height_m": o.lift_height_m,
                               "pad_parts": o.pad_parts, "pinched": o.pinched, "touched_parts": o.touched_parts,
                               "cause": o.details.get("cause"),
                               "neighbours_moved_m": o.details.get("neighbours_moved_m")}
                              for i, (g, o) in enumerate(zip(done, outcomes))]
            if len(outcomes) > 1:
                final.reason = f"attempt {len(outcomes)} (node {done[-1].node_id}): {final.reason}"
        return final

    def _attempt(self, observation: Observation, grasp: GraspPose, simulation: SimulationHandle,
                 planner: Any, gif: Any, table_z: float | None = None) -> tuple[ExecutionOutcome | None, str, float | None]:
        """One grasp-and-lift in a world rebuilt as observed (the retries start from the observed state),
        with the planning time (s); (None, why, time) when ``planner`` finds no collision-free path for it."""
        from shapegrasp.sim.arm_plan import trajectory
        from shapegrasp.sim.episode import EpisodeConfig, run_episode

        p = self.params
        T = grasp_matrix(grasp, observation)
        accepted = list(simulation.accepted_parts)
        cfg = EpisodeConfig.from_params(p, frames=p.gif_frames if gif is not None else 0)
        planned, motion, plan_s = None, {}, None
        if planner is not None:
            if not np.all(np.isfinite(T)):
                return None, "grasp pose is not finite", None
            planned, why, stats = planner.plan(T, cfg, simulation.seed)
            plan_s = stats["plan_s"]
            motion = {**planner.summary, **{k: v for k, v in stats.items() if k != "target"}}
            log.info("jaco_sim: node %s (%s) planned in %.3f s: %s", grasp.node_id, grasp.strategy,
                     stats["plan_s"], why or "ok")
            if planned is None:
                return None, why, plan_s
        try:
            res = run_episode(simulation, T, cfg, render_frames=gif is not None, planned=planned, table_z=table_z)
        except RuntimeError as exc:  # SAPIEN/PhysX raise RuntimeError; record, do not crash the run
            log.warning("jaco_sim: simulator error: %s", exc)
            return ExecutionOutcome(executor="jaco_sim", attempted=False, success=False,
                                    reason=f"simulator error: {exc}", details={"cause": "simulator error"}), "", plan_s
        artifacts: dict[str, str] = {}
        if gif is not None and res.frames:
            import imageio

            imageio.mimsave(gif, res.frames, duration=0.25, loop=0)
            artifacts["lift_gif"] = gif.name
        details = dict(res.details)
        if motion:
            details["motion"] = {**motion, **details.get("motion", {})}
        details.update({"parts_in_hand_at_end": res.parts_in_hand_at_end, "accepted_parts": accepted,
                        "touched_accepted_part": bool(set(res.touched_parts) & set(accepted)),
                        "grasp_world": T.round(5).tolist(), "grasp_feasible": grasp.feasible})
        pinched = bool(res.pad_parts.get("thumb")) and bool(res.pad_parts.get("finger_1")
                                                             or res.pad_parts.get("finger_2"))
        return ExecutionOutcome(executor="jaco_sim", attempted=res.attempted, success=res.success,
                                lift_height_m=round(float(res.lift_height_m), 4),
                                touched_parts=res.touched_parts, reason=res.reason, artifacts=artifacts,
                                details=details, pad_parts=res.pad_parts, pinched=pinched,
                                trajectory=trajectory(planned, cfg) if planned is not None else {}), "", plan_s
