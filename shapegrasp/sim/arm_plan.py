"""Collision-aware planning of one grasp-and-lift: the arm's path in the scene the camera saw.

The collision model is built once per observation (:class:`ArmPlanner`): the Jaco's URDF
shapes (:mod:`.collision`) against the table at the observed support height and the depth
image back-projected to columns standing on it (``scene``: every observed pixel;
``neighbours``: the pixels off the target object's mask, dilated by ``mask_margin_px``, for the
palm, which must come close to the object). Never the simulator's own geometry.

Per grasp pose: IK for the pre-grasp, the straight descent and the lift (:func:`.grasp_plan.plan`,
the planned thumb side first); the descent is checked state by state (arm against the table
and the scene, palm against the neighbours; the fingers are not checked there: they land beside
the part, in gaps the camera does not resolve, which is the grasp planner's check), so is the
lift (fingers closed); then home -> pre-grasp in joint space (:mod:`.motion`: the straight move when it is
free, else OMPL's RRTConnect), every link against the table and the whole scene (the arm with
``margin_m`` of clearance, the hand with ``hand_margin_m``). A pose whose every path collides comes back with
the reason of the last check that failed.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from .collision import ARM, FINGERS, HAND, TABLE, CollisionChecker, scene_cloud
from .grasp_plan import EpisodeConfig, GraspLiftSettings, Plan, grasp_target, plan
from .handle import SimulationHandle
from .jaco import Jaco
from .motion import first_collision, plan_joint_path

SCENE, NEIGHBOURS = "scene", "neighbours"
SCENE_HAND = "scene_hand"  # the scene with the hand's own clearance (hand_margin_m)
# home -> pre-grasp: the pre-grasp is often close above neighbours that touch the object, so the
# hand keeps its own (smaller) clearance from the scene, the arm the larger one
APPROACH = {ARM: (TABLE, SCENE), HAND: (TABLE, SCENE_HAND), FINGERS: (TABLE, SCENE_HAND)}
# pre-grasp -> grasp and grasp -> lifted: the palm must keep off the neighbours; the fingers go down
# beside the part into gaps a camera does not resolve (the grasp planner's check), and the table
# is the grasp target's own concern (grasp_depth_m, table_clearance_m)
DESCENT = {ARM: (TABLE, SCENE), HAND: (NEIGHBOURS,)}
LIFT = {ARM: (SCENE,), HAND: (NEIGHBOURS,)}


@dataclass
class MotionConfig:
    """How the arm's path is planned. The values the `jaco_sim` executor exposes have no default
    here: they come from :class:`.grasp_plan.GraspLiftSettings` (:meth:`from_params`), where each
    is documented with its default."""

    plan_time_s: float
    voxel_m: float
    margin_m: float
    hand_margin_m: float
    mask_margin_px: int
    check_step_rad: float = 0.02

    @classmethod
    def from_params(cls, p: GraspLiftSettings) -> "MotionConfig":
        return cls(plan_time_s=p.plan_time_s, voxel_m=p.collision_voxel_m, margin_m=p.collision_margin_m,
                   hand_margin_m=p.hand_margin_m, mask_margin_px=p.mask_margin_px)


def robot_base(handle: SimulationHandle) -> np.ndarray:
    """The arm's base pose (4x4 world) of a simulated world: where the robot is mounted."""
    base = np.eye(4)
    c, s = np.cos(handle.robot_base_yaw), np.sin(handle.robot_base_yaw)
    base[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    base[:3, 3] = handle.robot_base_xyz
    return base


def _dilate(mask: np.ndarray, px: int) -> np.ndarray:
    if px <= 0:
        return mask
    import cv2

    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * px + 1, 2 * px + 1))
    return cv2.dilate(mask.astype(np.uint8), k).astype(bool)


class ArmPlanner:
    """The Jaco's kinematics and collision model in the scene one observation shows."""

    def __init__(self, handle: SimulationHandle, observation: Any, mask: np.ndarray | None,
                 cfg: MotionConfig) -> None:
        from .scene_builder import new_scene

        if observation.camera_to_world is None:
            raise ValueError("the observation has no camera_to_world: no scene to plan the arm's path in")
        t0 = time.perf_counter()
        self.cfg, self.handle = cfg, handle
        self.jaco = Jaco(new_scene(handle.timestep, render=False), robot_base(handle))
        depth, K, C = observation.depth, observation.intrinsics, observation.camera_to_world
        scene = scene_cloud(depth, K, C, voxel_m=cfg.voxel_m)
        clouds = {SCENE: scene, SCENE_HAND: scene}
        # without the object's mask the palm is not checked on the descent: nothing tells it from the rest
        if mask is not None:
            clouds[NEIGHBOURS] = scene_cloud(depth, K, C, voxel_m=cfg.voxel_m,
                                             exclude=_dilate(np.asarray(mask, dtype=bool), cfg.mask_margin_px))
        self.table_z = scene.table_z
        self.checker = CollisionChecker(self.jaco, clouds, margin_m=cfg.margin_m,
                                        margins={SCENE_HAND: cfg.hand_margin_m, NEIGHBOURS: cfg.hand_margin_m})
        self.setup_s = time.perf_counter() - t0
        self.summary = {"observed_table_z": round(self.table_z, 4), "setup_s": round(self.setup_s, 3),
                        "boxes": dict(self.checker.n_boxes), "palm_checked_on_descent": mask is not None}

    def plan(self, T_grasp: np.ndarray, ep: EpisodeConfig, seed: int) -> tuple[Plan | None, str, dict[str, Any]]:
        """(plan, why not, details) for the grasp ``T_grasp`` (4x4 world, before ``grasp_depth_m``)."""
        t0 = time.perf_counter()
        n0 = self.checker.checks
        T, notes = grasp_target(T_grasp, ep, self.table_z)
        stats: dict[str, Any] = {"notes": notes, "ompl_s": 0.0, "rejected": []}

        def accept(pl: Plan) -> tuple[Plan | None, str]:
            step = self.cfg.check_step_rad
            hits = first_collision(self.checker, pl.descent, DESCENT, step=step)
            if hits:
                return self._reject(stats, f"collision on the straight descent to the grasp: {hits[0]}")
            hits = first_collision(self.checker, [pl.descent[-1], pl.raised, *pl.lift[1:]], LIFT, closure=1.0,
                                   step=step)
            if hits:
                return self._reject(stats, f"collision on the lift: {hits[0]}")
            res = plan_joint_path(self.checker, pl.approach[0], pl.approach[-1], APPROACH,
                                  time_limit_s=self.cfg.plan_time_s, seed=seed)
            stats["ompl_s"] += res.plan_s
            if res.path is None:
                return self._reject(stats, res.reason)
            pl.approach = res.path
            pl.motion = {"planner": "RRTConnect", "waypoints": len(res.path), "direct": res.details.get("direct"),
                         "ompl_s": round(res.plan_s, 3)}
            return pl, ""

        pl, why = plan(self.jaco, T, ep, np.random.default_rng(seed), self.table_z, accept=accept)
        stats.update({"plan_s": round(time.perf_counter() - t0, 4), "ompl_s": round(stats["ompl_s"], 4),
                      "checks": self.checker.checks - n0, "target": T})
        if pl is not None:
            pl.motion.update({k: stats[k] for k in ("plan_s", "checks")})
        return pl, why, stats

    @staticmethod
    def _reject(stats: dict[str, Any], why: str) -> tuple[None, str]:
        stats["rejected"].append(why)
        return None, why


def trajectory(pl: Plan, ep: EpisodeConfig) -> dict[str, Any]:
    """The planned joint trajectory as a robot would take it: arm joint angles (DH, rad) per phase,
    waypoints to pass through in order, with each phase's duration (s)."""
    from .motion import path_duration

    def wp(qs: list[np.ndarray]) -> list[list[float]]:
        return [np.round(np.asarray(q, dtype=np.float64), 4).tolist() for q in qs]

    return {"joints": [f"j2n6s300_joint_{i + 1}" for i in range(6)], "timing": "minimum-jerk per phase",
            "phases": [{"phase": "approach", "duration_s": round(path_duration(pl.approach, ep.approach_speed), 3),
                        "waypoints": wp(pl.approach)},
                       {"phase": "descend", "duration_s": ep.descend_s, "waypoints": wp(pl.descent)},
                       {"phase": "close", "duration_s": ep.close_s, "waypoints": wp([pl.descent[-1], pl.raised])},
                       {"phase": "lift", "duration_s": ep.lift_s, "waypoints": wp([pl.raised, *pl.lift[1:]])}]}
