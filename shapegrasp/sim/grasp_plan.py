"""Planning one grasp-and-lift with the Jaco: where the hand goes and the joint-space path.

From the planned grasp pose: the target of the pinch point (pushed past the surface by
``grasp_depth_m``, kept clear of the table), the pre-grasp above it along the approach axis,
IK for both (either hand orientation, the fingers' symmetry), a straight descent and lift in
Cartesian space, and a check that the approach from home keeps the arm off the table.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Literal

import numpy as np
from pydantic import ConfigDict, Field

from ..plugin import Params
from .jaco import HOME, SEEDS, Jaco, wrap_near
from .jaco_urdf import DIST_LEN, FINGER_BASE_Z, FINGER_SPLAY, PINCH_Z, PROX_LEN

# the fingertips' arc: while a finger turns from open towards the palm axis its tip first
# reaches PROX_LEN * (1 - cos(splay)) further along the approach, then comes back
TIP_DIP_M = PROX_LEN * (1.0 - np.cos(FINGER_SPLAY))


class GraspLiftSettings(Params):
    """One simulated grasp-and-lift with the Jaco: the episode's distances and timing, which
    grasps are tried (``attempt_infeasible``, ``retries``), and how the arm's path is planned
    (``motion`` and the collision model, :mod:`.arm_plan`); the ``jaco_sim`` executor plugin's
    ``Params``."""

    model_config = ConfigDict(extra="forbid", frozen=True)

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
    motion: Literal["planned", "direct"] = Field("planned", description=(
        "planned: the arm's path is planned around the observed scene (OMPL RRTConnect home -> pre-grasp, "
        "python-fcl checks against the depth back-projected, shapegrasp/sim/arm_plan.py), and a grasp "
        "whose path cannot be planned gives way to the next candidate, then the next part; direct: "
        "straight joint-space move from home, no collision model (the table height from the observed depth "
        "in both)"))
    plan_time_s: float = Field(1.0, gt=0, le=30, description="time limit of one home -> pre-grasp plan, s")
    collision_voxel_m: float = Field(0.005, gt=0.002, le=0.05, description=(
        "size of the observed scene's columns (the depth back-projected, one per square of the table, "
        "at its highest point), m"))
    collision_margin_m: float = Field(0.01, ge=0, le=0.05, description=(
        "clearance the arm keeps from the observed scene and the table, m"))
    hand_margin_m: float = Field(0.0, ge=0, le=0.05, description=(
        "clearance the hand keeps from the observed scene on the approach from home, and the palm from "
        "the neighbours (what is off the object's mask) on the descent and lift, m (beyond the half "
        "square a column reaches past what the camera saw)"))
    mask_margin_px: int = Field(4, ge=0, le=30, description=(
        "pixels around the object's mask left out of the neighbours (stereo depth smears at edges)"))


@dataclass
class EpisodeConfig:
    """Distances (m) and phase durations (s) of one episode. The values the `jaco_sim` executor
    exposes have no default here: they come from :class:`GraspLiftSettings` (:meth:`from_params`),
    where each is documented with its default."""

    pregrasp_m: float
    lift_m: float
    grasp_depth_m: float  # how far past the planned (surface) point the pads go
    table_clearance_m: float  # fingertips stay this far above the table
    approach_speed: float  # fraction of the joint velocity limits on the approach from home
    hold_s: float
    success_rise_m: float
    ik_random_seeds: int
    # the thumb comes down on the side the planned closing axis (x) points to; the hand is turned
    # half a turn (thumb on the other side) only when the planned pose cannot be reached
    keep_thumb_side: bool
    frames: int  # GIF frames; 0 = none
    descend_s: float = 1.0
    close_s: float = 0.8
    lift_s: float = 1.0
    waypoints: int = 8
    frame_size: tuple[int, int] = (200, 150)
    home: tuple[float, ...] = tuple(HOME)

    @classmethod
    def from_params(cls, p: GraspLiftSettings, **over: Any) -> "EpisodeConfig":
        """The episode of the settings ``p`` (GIF frames: ``gif_frames``), with ``over`` replacing fields."""
        values = {k: getattr(p, k) for k in ("pregrasp_m", "lift_m", "grasp_depth_m", "table_clearance_m",
                                             "approach_speed", "hold_s", "success_rise_m", "ik_random_seeds",
                                             "keep_thumb_side")}
        return cls(**{**values, "frames": p.gif_frames, **over})


@dataclass
class Plan:
    """Joint-space waypoints of an episode (arm angles, DH, rad)."""

    approach: list[np.ndarray]  # home -> pre-grasp (min-jerk, two ends)
    descent: list[np.ndarray]  # pre-grasp -> grasp
    lift: list[np.ndarray]  # grasp -> lifted
    raised: np.ndarray  # the grasp with the wrist TIP_DIP_M back along the approach (closing)
    flipped: bool = False  # the hand turned half a turn: the thumb on the planned closing axis' -x side
    motion: dict[str, Any] = field(default_factory=dict)  # how the approach was planned (planner, time, checks)


def tip_extent() -> float:
    """How far the open fingertips reach beyond the pinch point along the approach axis."""
    return FINGER_BASE_Z + PROX_LEN * np.cos(FINGER_SPLAY) + DIST_LEN - PINCH_Z


def tip_dip(prox: np.ndarray) -> float:
    """How much further along the approach the lowest fingertip reaches than when open (proximal angles)."""
    return float(PROX_LEN * (np.max(np.cos(FINGER_SPLAY - np.asarray(prox))) - np.cos(FINGER_SPLAY)))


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


def _straight(jaco: Jaco, q0: np.ndarray, T0: np.ndarray, T1: np.ndarray, n: int, seeds: list[np.ndarray],
              table_top_z: float | None) -> list[np.ndarray] | None:
    """IK waypoints moving the pinch frame along the straight line T0 -> T1 (same orientation)."""
    qs = [q0]
    for s in np.linspace(0, 1, n + 1)[1:]:
        W = T1.copy()
        W[:3, 3] = T0[:3, 3] + s * (T1[:3, 3] - T0[:3, 3])
        q = jaco.ik(W, [qs[-1]] + seeds, table_top_z=table_top_z)
        if q is None or np.max(np.abs(q - qs[-1])) > 0.6:
            return None
        qs.append(q)
    return qs


def approach_clear_of_table(jaco: Jaco, q0: np.ndarray, q1: np.ndarray, table_top_z: float, n: int = 24) -> bool:
    """The arm's elbow, wrist and palm stay above the table all along the joint-space move q0 -> q1."""
    return all(jaco.clear_of_table(q0 + (q1 - q0) * s, table_top_z) for s in np.linspace(0, 1, n))


def direct_approach(jaco: Jaco, table_top_z: float) -> Callable[["Plan"], tuple["Plan | None", str]]:
    """The approach of a plan without a collision model: the straight joint-space move from home,
    accepted when the arm's elbow, wrist and palm stay above the table all along it."""
    def accept(pl: Plan) -> tuple[Plan | None, str]:
        if approach_clear_of_table(jaco, pl.approach[0], pl.approach[-1], table_top_z):
            return pl, ""
        return None, "approach blocked: the arm would sweep through the table on its way from home to the pre-grasp"
    return accept


def plan(jaco: Jaco, T_grasp: np.ndarray, cfg: EpisodeConfig, rng: np.random.Generator,
         table_top_z: float, accept: Callable[[Plan], tuple[Plan | None, str]] | None = None
         ) -> tuple[Plan | None, str]:
    """IK for pre-grasp, descent and lift waypoints and the approach from home. Returns (plan, reason if None).

    ``accept`` checks a plan whose approach is [home, pre-grasp] and returns it (its approach may
    be replaced by a planned path) or None and why not; the default is :func:`direct_approach`."""
    accept = accept or direct_approach(jaco, table_top_z)
    home = np.asarray(cfg.home, dtype=np.float64)
    seeds = SEEDS + [rng.uniform(-np.pi, np.pi, 6) for _ in range(cfg.ik_random_seeds)]
    best, why = None, "unreachable: no collision-free IK solution for the pre-grasp, descent and lift"
    # a gripper closing along x or -x holds the same span, but the thumb (one wide pad) and the two
    # fingers (two pads with a gap between them) come down on opposite sides: with keep_thumb_side
    # the planned side is kept when the arm reaches it, else both are tried and the one the arm
    # reaches best is kept
    for k, T in enumerate((T_grasp, _flipped(T_grasp))):
        if k == 1 and best is not None and cfg.keep_thumb_side:
            break
        pre = T.copy()
        pre[:3, 3] -= T[:3, 2] * cfg.pregrasp_m
        q_pre = jaco.ik(pre, seeds, table_top_z=table_top_z)
        if q_pre is None:
            continue
        q_pre = wrap_near(q_pre, home)
        if not jaco.within_limits(q_pre):
            continue
        descent = _straight(jaco, q_pre, pre, T, cfg.waypoints, seeds, table_top_z - 1.0)
        if descent is None:
            continue
        up = T.copy()
        up[2, 3] += cfg.lift_m
        lift = _straight(jaco, descent[-1], T, up, cfg.waypoints, seeds, None)
        raised = T.copy()
        raised[:3, 3] -= T[:3, 2] * TIP_DIP_M
        q_raised = jaco.ik(raised, [descent[-1]] + seeds)
        if lift is None or q_raised is None:
            continue
        ok, reason = accept(Plan([home, q_pre], descent, lift, q_raised, flipped=k == 1))
        if ok is None:
            why = reason
            continue
        cost = float(np.abs(np.diff(np.array(descent + lift), axis=0)).sum()
                     + np.abs(np.diff(np.array(ok.approach), axis=0)).sum())
        if best is None or cost < best[1]:
            best = (ok, cost)
    if best is None:
        return None, why
    return best[0], ""


