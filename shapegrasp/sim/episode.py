"""One simulated grasp-and-lift with the Jaco: home, approach, descend, close, lift, hold.

The arm starts at its home configuration (``jaco.HOME``, retracted beside its base), moves
in joint space to the pre-grasp (10 cm above the grasp along the approach axis) on a
minimum-jerk trajectory as fast as the joint velocity limits allow, descends along a
straight line, closes the fingers, lifts 10 cm and holds. While the fingers close the
wrist rises with the fingertips' arc, so the pads stay where they were put (just off the
table for a thin part lying on it). The thumb comes down on the side the planned closing
axis (x) points to (``EpisodeConfig.keep_thumb_side``; turned half a turn only when that pose
is out of reach): the thumb's single pad and the two fingers' pads, with the gap between
them, do not land alike. Every failure (no IK solution, a collision on the
approach, physics blow-up) is returned as an outcome with a reason.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .handle import SimulationHandle
from .grasp_plan import TIP_DIP_M, EpisodeConfig, Plan, grasp_target, plan, tip_dip
from .jaco import HAND_LINKS, N_ARM, Jaco, min_jerk, pose_error
from .motion import along, path_duration

HAND_ENTITIES = set(HAND_LINKS)


@dataclass
class EpisodeResult:
    """What happened: success and why, rise of the object, parts the fingers touched, GIF frames."""

    success: bool
    attempted: bool
    reason: str
    lift_height_m: float = 0.0
    touched_parts: list[str] = field(default_factory=list)
    parts_in_hand_at_end: list[str] = field(default_factory=list)
    # at the end of the hold: the parts the thumb's and the two fingers' pads press on
    pad_parts: dict[str, list[str]] = field(default_factory=dict)
    frames: list[np.ndarray] = field(default_factory=list)
    details: dict[str, Any] = field(default_factory=dict)


class _Recorder:
    def __init__(self, world: Any, jaco: Jaco) -> None:
        self.world, self.jaco = world, jaco
        self.touched: set[str] = set()

    def object_contacts(self, by_link: dict[str, set[str]] | None = None) -> tuple[set[str], set[str]]:
        """(parts the fingers press on, robot links pressing on the object) right now; with
        ``by_link``, each finger link's parts are added to it as well."""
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
                    if by_link is not None:
                        by_link.setdefault(names[i], set()).add(self.world.part_names[k - 1])
        return parts, links

    def robot_hits(self, what: tuple[str, ...] = ("object", "table", "clutter")) -> list[str]:
        """'link -> object|table|clutter_<k>' for every arm or hand link pressing on one of ``what``
        (entity names or their prefix before '_') now."""
        hits = set()
        for c in self.world.scene.get_contacts():
            names = [b.entity.name for b in c.bodies]
            for i in (0, 1):
                if names[i].startswith("j2n6s300_") and names[1 - i].split("_")[0] in what \
                        and any(np.linalg.norm(p.impulse) > 0 for p in c.points):
                    hits.add(f"{names[i][len('j2n6s300_'):]} -> {names[1 - i]}")
        return sorted(hits)


def _path(qs: list[np.ndarray], k: int, n: int) -> np.ndarray:
    """Waypoint interpolation at step k of n (piecewise linear through ``qs``)."""
    x = (k + 1) / n * (len(qs) - 1)
    i = min(int(x), len(qs) - 2)
    return qs[i] + (x - i) * (qs[i + 1] - qs[i])


def _neighbours_moved(world: Any, start: list[np.ndarray], details: dict[str, Any]) -> None:
    """How far each neighbour (clutter_<k>) was pushed from where it rested, m (only when any was)."""
    if start:
        details["neighbours_moved_m"] = {f"clutter_{k}": round(float(np.linalg.norm(b.entity_pose.p - p0)), 4)
                                         for k, (b, p0) in enumerate(zip(world.clutter, start))}


def run_episode(handle: SimulationHandle, T_grasp: np.ndarray, cfg: EpisodeConfig,
                render_frames: bool = True, planned: Plan | None = None,
                table_z: float | None = None) -> EpisodeResult:
    """Rebuild the world of ``handle``, add the arm at home, and try the grasp ``T_grasp`` (4x4 world).

    ``planned``: the joint paths planned for this grasp (:class:`.arm_plan.ArmPlanner`, the grasp
    target already moved by ``grasp_depth_m``), followed as they are; without it the arm moves
    straight in joint space from home to the pre-grasp (no collision model); ``table_z``: the
    table height the robot goes by there (the executor passes the one observed in the depth; None:
    the simulator's own, for tests of the arm alone)."""
    from .camera import Camera, look_at
    from .scene_builder import build_world, pose_from_tuple

    t0 = time.perf_counter()
    rng = np.random.default_rng(handle.seed)
    world = build_world(handle.object_spec, pose_from_tuple(handle.object_pose), timestep=handle.timestep,
                        table_half_size=handle.table_half_size, table_center_xy=handle.table_center_xy,
                        table_top_z=handle.table_top_z, table_color=handle.table_color, render=True,
                        clutter=[(c.spec, pose_from_tuple(c.pose)) for c in handle.clutter])
    base = np.eye(4)
    c, s = np.cos(handle.robot_base_yaw), np.sin(handle.robot_base_yaw)
    base[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    base[:3, 3] = handle.robot_base_xyz
    jaco = Jaco(world.scene, base)
    world.robot = jaco
    details: dict[str, Any] = {}
    if not np.all(np.isfinite(T_grasp)):
        return EpisodeResult(False, False, "grasp pose is not finite", details={"cause": "no plan"})
    if planned is None:
        tz = handle.table_top_z if table_z is None else float(table_z)
        T, notes = grasp_target(T_grasp, cfg, tz)
        details.update(notes=notes, table_z=round(tz, 5))
        pl, reason = plan(jaco, T, cfg, rng, tz)
        details["plan_s"] = round(time.perf_counter() - t0, 3)
        if pl is None:
            return EpisodeResult(False, False, reason, details={**details, "cause": "no plan"})
    else:
        pl, notes = planned, []
        details.update({"notes": notes, "motion": dict(pl.motion)})
    details["thumb_side"] = "flipped" if pl.flipped else "as planned"
    if pl.flipped and cfg.keep_thumb_side:
        notes.append("the hand was turned half a turn (thumb on the other side): the planned pose is out of reach")

    cam = None
    frames: list[np.ndarray] = []
    if render_frames and cfg.frames > 0:
        obj_p = np.array(handle.object_pose[:3])
        eye = obj_p + np.array([0.30, 0.75, 0.35])
        cam = Camera(world.scene, look_at(eye, obj_p + [-0.12, 0, 0.14], image_down_hint=(0, 0, -1)),
                     cfg.frame_size[0], cfg.frame_size[1], 55.0, name="side")

    dt = world.scene.get_timestep()
    home, q_pre = pl.approach[0], pl.approach[-1]
    approach_s = path_duration(pl.approach, cfg.approach_speed)
    settle_s = 0.2  # let the PD drives come to rest at the pre-grasp before descending
    steps = {ph: max(1, int(round(x / dt))) for ph, x in (
        ("approach", approach_s + settle_s), ("descend", cfg.descend_s), ("close", cfg.close_s),
        ("lift", cfg.lift_s), ("hold", cfg.hold_s))}
    total = sum(steps.values())
    frame_at = set(np.linspace(0, total - 1, cfg.frames).astype(int)) if cam is not None else set()
    # the object was at rest (asleep) when the scene rendered it: it stays so until touched
    world.body.put_to_sleep()
    for body in world.clutter:
        body.put_to_sleep()
    z0 = float(world.body.entity_pose.p[2])
    clutter_at = [np.array(b.entity_pose.p, dtype=np.float64) for b in world.clutter]
    rec = _Recorder(world, jaco)
    jaco.teleport(home, closure=0.0)
    details.update({"start_q": np.round(jaco.arm_q(), 4).tolist(), "approach_s": round(approach_s, 3)})
    n_app = max(1, int(round(approach_s / dt)))

    heights = []
    step = 0
    end_parts: set[str] = set()
    in_hand_links: set[str] = set()
    hold_by_link: dict[str, set[str]] = {}
    lift = pl.lift
    for phase, n in steps.items():
        for k in range(n):
            if phase == "approach":
                jaco.set_targets(along(pl.approach, min_jerk((k + 1) / n_app)), closure=0.0)
            elif phase == "descend":
                jaco.set_targets(_path(pl.descent, k, n), closure=0.0)
            elif phase == "close":
                # the wrist follows the fingertips' arc back along the approach (measured finger angles)
                f = tip_dip(jaco.robot.get_qpos()[N_ARM:N_ARM + 3]) / TIP_DIP_M
                jaco.set_targets(pl.descent[-1] + f * (pl.raised - pl.descent[-1]),
                                 closure=min(1.0, (k + 1) / (0.6 * n)))
                if k == n - 1:
                    lift = [pl.descent[-1] + f * (pl.raised - pl.descent[-1])] + pl.lift[1:]
                    details["wrist_raised_while_closing_mm"] = round(f * TIP_DIP_M * 1000, 2)
            elif phase == "lift":
                jaco.set_targets(_path(lift, k, n), closure=1.0)
            else:
                jaco.set_targets(lift[-1], closure=1.0)
            jaco.compensate_gravity()
            world.scene.step()
            pose = world.body.entity_pose
            v = np.asarray(world.body.linear_velocity)
            if not (np.all(np.isfinite(pose.p)) and np.all(np.isfinite(v))) or np.linalg.norm(v) > 5.0 \
                    or not np.all(np.isfinite(jaco.robot.get_qpos())):
                details.update({"blow_up_step": step, "cause": "physics blow-up"})
                _neighbours_moved(world, clutter_at, details)
                return EpisodeResult(False, True, f"physics blow-up during {phase} (object flung or NaN)",
                                     touched_parts=sorted(rec.touched), frames=frames, details=details)
            if phase == "approach" and step % 5 == 0:
                hits = rec.robot_hits()
                if hits:
                    details.update({"approach_collision_step": step, "approach_collision": hits,
                                    "cause": "collision on approach"})
                    _neighbours_moved(world, clutter_at, details)
                    return EpisodeResult(False, True, "collision on the approach from home to the pre-grasp: "
                                         + ", ".join(hits), frames=frames, details=details)
            if phase == "approach" and k == n - 1:
                details["pregrasp_q"] = np.round(jaco.arm_q(), 4).tolist()
                details["pregrasp_tracking_error_m"] = round(pose_error(jaco.pinch_pose(), jaco.fk(q_pre))[0], 4)
            if phase == "descend" and step % 5 == 0:
                hit = rec.object_contacts()[1]
                if hit:
                    details.setdefault("hit_during_descent", sorted(hit))
                if world.clutter and (near := rec.robot_hits(("clutter",))):
                    details.setdefault("hit_clutter_during_descent", near)
            if phase not in ("approach", "descend") and step % 5 == 0:
                at_end = phase == "hold" and k >= n - 25
                parts, links = rec.object_contacts(hold_by_link if at_end else None)
                rec.touched |= parts
                if at_end:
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
    _neighbours_moved(world, clutter_at, details)
    pinch_err = pose_error(jaco.pinch_pose(), jaco.fk(lift[-1]))[0]
    details.update({"hand_links_holding_at_end": sorted(in_hand_links), "steps": step, "timestep": dt,
                    "object_rise_by_step25": heights,
                    "final_pinch_tracking_error_m": round(pinch_err, 4),
                    "episode_s": round(time.perf_counter() - t0, 3)})
    in_hand = bool(in_hand_links)
    pads = {side: sorted(set().union(*[p for link, p in hold_by_link.items() if f"_{side}_" in link]))
            for side in ("thumb", "finger_1", "finger_2")}
    if rise >= cfg.success_rise_m and in_hand:
        ok, why, cause = True, f"lifted {rise * 100:.1f} cm, held by the hand", "lifted"
    elif not rec.touched:
        ok, why, cause = False, "the fingers never touched the object", "missed"
    elif not in_hand:
        ok, why, cause = False, f"the object slipped out of the hand (rose {rise * 100:.1f} cm)", "slipped"
    else:
        ok, why, cause = (False, f"the object rose only {rise * 100:.1f} cm (< {cfg.success_rise_m * 100:.0f} cm)",
                          "rose too little")
    details["cause"] = cause
    return EpisodeResult(ok, True, why, lift_height_m=rise, touched_parts=sorted(rec.touched),
                         parts_in_hand_at_end=sorted(end_parts), pad_parts=pads, frames=frames, details=details)
