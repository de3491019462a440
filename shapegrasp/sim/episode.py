"""One simulated grasp-and-lift with the Jaco: pre-grasp, descend, close, lift, hold.

The arm starts at the pre-grasp configuration (10 cm above the grasp along the approach
axis), descends along a straight line, closes the fingers, lifts 10 cm and holds. Every
failure (no IK solution, physics blow-up) is returned as an outcome with a reason.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .handle import SimulationHandle
from .jaco import HAND_LINKS, SEEDS, Jaco, pose_error
from .jaco_urdf import DIST_LEN, FINGER_BASE_Z, FINGER_SPLAY, PINCH_Z, PROX_LEN

HAND_ENTITIES = set(HAND_LINKS)


@dataclass
class EpisodeConfig:
    """Distances (m) and phase durations (s) of one episode; see the `jaco_sim` executor's parameters."""

    pregrasp_m: float = 0.10
    lift_m: float = 0.10
    grasp_depth_m: float = 0.02  # how far past the planned (surface) point the pads go
    table_clearance_m: float = 0.004  # fingertips stay this far above the table
    descend_s: float = 1.0
    close_s: float = 0.8
    lift_s: float = 1.0
    hold_s: float = 1.0
    success_rise_m: float = 0.05
    ik_random_seeds: int = 8
    waypoints: int = 8
    frames: int = 8  # GIF frames; 0 = none
    frame_size: tuple[int, int] = (200, 150)


@dataclass
class EpisodeResult:
    """What happened: success and why, rise of the object, parts the fingers touched, GIF frames."""

    success: bool
    attempted: bool
    reason: str
    lift_height_m: float = 0.0
    touched_parts: list[str] = field(default_factory=list)
    parts_in_hand_at_end: list[str] = field(default_factory=list)
    frames: list[np.ndarray] = field(default_factory=list)
    details: dict[str, Any] = field(default_factory=dict)


def tip_extent() -> float:
    """How far the open fingertips reach beyond the pinch point along the approach axis."""
    return FINGER_BASE_Z + PROX_LEN * np.cos(FINGER_SPLAY) + DIST_LEN - PINCH_Z


def grasp_target(T_grasp: np.ndarray, cfg: EpisodeConfig, table_top_z: float) -> tuple[np.ndarray, list[str]]:
    """Move the planned pose ``grasp_depth_m`` along the approach, but keep the fingertips off the table."""
    notes = []
    T = T_grasp.copy()
    a = T[:3, 2]
    T[:3, 3] = T[:3, 3] + a * cfg.grasp_depth_m
    lowest = table_top_z + cfg.table_clearance_m
    tip_z = T[2, 3] + a[2] * tip_extent()
    if tip_z < lowest and a[2] < -1e-3:
        shift = (lowest - tip_z) / -a[2]
        T[:3, 3] -= a * shift
        notes.append(f"raised the grasp by {shift * 100:.1f} cm to keep the fingertips off the table")
    return T, notes


def _flipped(T: np.ndarray) -> np.ndarray:
    F = T.copy()
    F[:3, 0], F[:3, 1] = -T[:3, 0], -T[:3, 1]
    return F


def plan(jaco: Jaco, T_grasp: np.ndarray, cfg: EpisodeConfig, rng: np.random.Generator,
         table_top_z: float) -> tuple[list[np.ndarray], list[np.ndarray], str]:
    """IK for pre-grasp, descent and lift waypoints. Returns (descent qs, lift qs, reason if failed)."""
    seeds = SEEDS + [rng.uniform(-np.pi, np.pi, 6) for _ in range(cfg.ik_random_seeds)]
    best = None
    # a gripper closing along x or -x is the same grasp: try both, keep the one the arm reaches best
    for T in (T_grasp, _flipped(T_grasp)):
        pre = T.copy()
        pre[:3, 3] -= T[:3, 2] * cfg.pregrasp_m
        q_pre = jaco.ik(pre, seeds, table_top_z=table_top_z)
        if q_pre is None:
            continue
        descent = [q_pre]
        for s in np.linspace(0, 1, cfg.waypoints + 1)[1:]:
            W = T.copy()
            W[:3, 3] = pre[:3, 3] + s * (T[:3, 3] - pre[:3, 3])
            q = jaco.ik(W, [descent[-1]] + seeds, table_top_z=table_top_z - 1.0)
            if q is None or np.max(np.abs(q - descent[-1])) > 0.6:
                descent = None
                break
            descent.append(q)
        if descent is None:
            continue
        lift = [descent[-1]]
        for s in np.linspace(0, 1, cfg.waypoints + 1)[1:]:
            W = T.copy()
            W[2, 3] += s * cfg.lift_m
            q = jaco.ik(W, [lift[-1]] + seeds)
            if q is None or np.max(np.abs(q - lift[-1])) > 0.6:
                lift = None
                break
            lift.append(q)
        if lift is None:
            continue
        cost = float(np.abs(np.diff(np.array(descent + lift), axis=0)).sum())
        if best is None or cost < best[2]:
            best = (descent, lift, cost)
    if best is None:
        return [], [], "unreachable: no collision-free IK solution for the pre-grasp, descent and lift"
    return best[0], best[1], ""


class _Recorder:
    def __init__(self, world: Any, jaco: Jaco) -> None:
        self.world, self.jaco = world, jaco
        self.touched: set[str] = set()

    def object_contacts(self) -> tuple[set[str], set[str]]:
        """(parts the fingers press on, robot links pressing on the object) right now."""
        from .scene_builder import part_of_shape

        parts, links = set(), set()
        for c in self.world.scene.get_contacts():
            names = [b.entity.name for b in c.bodies]
            for i in (0, 1):
                if names[1 - i] != "object" or not names[i].startswith("j2n6s300_"):
                    continue
                if not any(np.linalg.norm(p.impulse) > 0 for p in c.points):
                    continue
                links.add(names[i])
                k = part_of_shape(c.shapes[1 - i])
                if names[i] in self.jaco.finger_entities and k > 0:
                    parts.add(self.world.part_names[k - 1])
        return parts, links


def run_episode(handle: SimulationHandle, T_grasp: np.ndarray, cfg: EpisodeConfig | None = None,
                render_frames: bool = True) -> EpisodeResult:
    """Rebuild the world of ``handle``, add the arm, and try the grasp ``T_grasp`` (4x4 world)."""
    from .camera import Camera, look_at
    from .scene_builder import build_world, pose_from_tuple

    cfg = cfg or EpisodeConfig()
    t0 = time.perf_counter()
    rng = np.random.default_rng(handle.seed)
    world = build_world(handle.object_spec, pose_from_tuple(handle.object_pose), timestep=handle.timestep,
                        table_half_size=handle.table_half_size, table_center_xy=handle.table_center_xy,
                        table_top_z=handle.table_top_z, table_color=handle.table_color, render=True)
    base = np.eye(4)
    c, s = np.cos(handle.robot_base_yaw), np.sin(handle.robot_base_yaw)
    base[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    base[:3, 3] = handle.robot_base_xyz
    jaco = Jaco(world.scene, base)
    world.robot = jaco
    details: dict[str, Any] = {}
    if not np.all(np.isfinite(T_grasp)):
        return EpisodeResult(False, False, "grasp pose is not finite", details=details)
    T, notes = grasp_target(T_grasp, cfg, handle.table_top_z)
    details["notes"] = notes
    descent, lift, reason = plan(jaco, T, cfg, rng, handle.table_top_z)
    details["plan_s"] = round(time.perf_counter() - t0, 3)
    if reason:
        return EpisodeResult(False, False, reason, details=details)

    cam = None
    frames: list[np.ndarray] = []
    if render_frames and cfg.frames > 0:
        obj_p = np.array(handle.object_pose[:3])
        eye = obj_p + np.array([0.30, 0.75, 0.35])
        cam = Camera(world.scene, look_at(eye, obj_p + [-0.12, 0, 0.14], image_down_hint=(0, 0, -1)),
                     cfg.frame_size[0], cfg.frame_size[1], 55.0, name="side")

    dt = world.scene.get_timestep()
    n_desc, n_close, n_lift, n_hold = (max(1, int(round(x / dt))) for x in
                                       (cfg.descend_s, cfg.close_s, cfg.lift_s, cfg.hold_s))
    total = n_desc + n_close + n_lift + n_hold
    frame_at = set(np.linspace(0, total - 1, cfg.frames).astype(int)) if cam is not None else set()
    # the object was at rest (asleep) when the scene rendered it: it stays so until touched
    world.body.put_to_sleep()
    z0 = float(world.body.entity_pose.p[2])
    rec = _Recorder(world, jaco)
    jaco.teleport(descent[0], closure=0.0)

    def path(qs: list[np.ndarray], k: int, n: int) -> np.ndarray:
        x = (k + 1) / n * (len(qs) - 1)
        i = min(int(x), len(qs) - 2)
        return qs[i] + (x - i) * (qs[i + 1] - qs[i])

    heights = []
    step = 0
    end_parts: set[str] = set()
    in_hand_links: set[str] = set()
    for phase, n in (("descend", n_desc), ("close", n_close), ("lift", n_lift), ("hold", n_hold)):
        for k in range(n):
            if phase == "descend":
                jaco.set_targets(path(descent, k, n), closure=0.0)
            elif phase == "close":
                jaco.set_targets(descent[-1], closure=min(1.0, (k + 1) / (0.6 * n)))
            elif phase == "lift":
                jaco.set_targets(path(lift, k, n), closure=1.0)
            else:
                jaco.set_targets(lift[-1], closure=1.0)
            jaco.compensate_gravity()
            world.scene.step()
            pose = world.body.entity_pose
            v = np.asarray(world.body.linear_velocity)
            if not (np.all(np.isfinite(pose.p)) and np.all(np.isfinite(v))) or np.linalg.norm(v) > 5.0 \
                    or not np.all(np.isfinite(jaco.robot.get_qpos())):
                details["blow_up_step"] = step
                return EpisodeResult(False, True, f"physics blow-up during {phase} (object flung or NaN)",
                                     touched_parts=sorted(rec.touched), frames=frames, details=details)
            if phase == "descend" and step % 5 == 0:
                hit = rec.object_contacts()[1]
                if hit:
                    details.setdefault("hit_during_descent", sorted(hit))
            if phase != "descend" and step % 5 == 0:
                parts, links = rec.object_contacts()
                rec.touched |= parts
                if phase == "hold" and k >= n - 25:
                    end_parts |= parts
                    in_hand_links |= links & HAND_ENTITIES
            if phase == "close" and k == n - 1:
                details["finger_q_after_close"] = np.round(jaco.robot.get_qpos()[6:], 3).tolist()
            if step % 25 == 0:
                heights.append(round(float(pose.p[2]) - z0, 4))
            if step in frame_at:
                frames.append(cam.render(depth=False).rgb)
            step += 1
    rise = float(world.body.entity_pose.p[2]) - z0
    pinch_err = pose_error(jaco.pinch_pose(), jaco.fk(lift[-1]))[0]
    details.update({"hand_links_holding_at_end": sorted(in_hand_links), "steps": step, "timestep": dt,
                    "object_rise_by_step25": heights,
                    "final_pinch_tracking_error_m": round(pinch_err, 4),
                    "episode_s": round(time.perf_counter() - t0, 3)})
    in_hand = bool(in_hand_links)
    if rise >= cfg.success_rise_m and in_hand:
        ok, why = True, f"lifted {rise * 100:.1f} cm, held by the hand"
    elif not rec.touched:
        ok, why = False, "the fingers never touched the object"
    elif not in_hand:
        ok, why = False, f"the object slipped out of the hand (rose {rise * 100:.1f} cm)"
    else:
        ok, why = False, f"the object rose only {rise * 100:.1f} cm (< {cfg.success_rise_m * 100:.0f} cm)"
    return EpisodeResult(ok, True, why, lift_height_m=rise, touched_parts=sorted(rec.touched),
                         parts_in_hand_at_end=sorted(end_parts), frames=frames, details=details)
