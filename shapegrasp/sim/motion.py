"""Collision-free arm motions with OMPL: a sampling planner in joint space from home to the
pre-grasp, straight Cartesian segments checked state by state, and the time scaling the
executor follows.

The state space is the six arm joints (continuous joints kept within half a turn of home
either way, so a path never winds a joint round); a state is valid when
:class:`~shapegrasp.sim.collision.CollisionChecker` finds the arm clear of itself, the table
and the observed scene. The straight joint-space move is taken when it is free; else
``RRTConnect`` plans, the path is shortcut-simplified and checked densely (``resolution`` of
the joint-space extent), then interpolated for the PD drives.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from .collision import CollisionChecker
from .jaco import CONTINUOUS, N_ARM
from .jaco_urdf import LIMITS, VELOCITY


@dataclass
class MotionResult:
    """A joint path (None: no plan) with why not, the planner's time and validity checks."""

    path: list[np.ndarray] | None
    reason: str = ""
    plan_s: float = 0.0
    checks: int = 0
    details: dict = field(default_factory=dict)


def _bounds(home: np.ndarray) -> list[tuple[float, float]]:
    out = []
    for j in range(N_ARM):
        lo, hi = LIMITS[j]
        if j in CONTINUOUS:
            lo, hi = max(lo, home[j] - np.pi), min(hi, home[j] + np.pi)
        out.append((lo, hi))
    return out


_SEEDED = False


def _seed_once(seed: int) -> None:
    """OMPL's random numbers come from one process-wide seed, settable only before the first draw:
    the first plan of a process fixes it, later plans follow deterministically from it."""
    from ompl import util as ou

    global _SEEDED
    if not _SEEDED:
        ou.setLogLevel(ou.LOG_WARN)
        ou.RNG.setSeed(seed + 1)
        _SEEDED = True


def plan_joint_path(checker: CollisionChecker, start: np.ndarray, goal: np.ndarray,
                    against: dict[str, tuple[str, ...]], time_limit_s: float = 1.0, resolution: float = 0.005,
                    seed: int = 0, direct_step: float = 0.02) -> MotionResult:
    """A collision-free joint path start -> goal, or why there is none: the straight joint-space
    move when it is free (checked every ``direct_step`` rad), else RRTConnect's path, simplified.

    ``against``: what each link group is checked against (see :meth:`CollisionChecker.collisions`)."""
    from ompl import base as ob
    from ompl import geometric as og

    t0 = time.perf_counter()
    n0 = checker.checks
    for what, q in (("start", start), ("goal", goal)):
        hits = checker.collisions(q, against)
        if hits:
            return MotionResult(None, f"the {what} configuration collides ({', '.join(hits)})",
                                time.perf_counter() - t0, checker.checks - n0, {"hits": hits})
    bounds = _bounds(np.asarray(start))
    if not all(lo <= g <= hi for g, (lo, hi) in zip(goal, bounds)):
        return MotionResult(None, "the goal lies more than half a turn from home on a continuous joint",
                            time.perf_counter() - t0, checker.checks - n0)
    direct = [np.asarray(start, dtype=np.float64), np.asarray(goal, dtype=np.float64)]
    if not first_collision(checker, direct, against, step=direct_step):
        return MotionResult(direct, "", time.perf_counter() - t0, checker.checks - n0,
                            {"waypoints": 2, "direct": True, "sampled": False})
    _seed_once(seed)
    space = ob.RealVectorStateSpace(N_ARM)
    b = ob.RealVectorBounds(N_ARM)
    for j, (lo, hi) in enumerate(bounds):
        b.setLow(j, lo)
        b.setHigh(j, hi)
    space.setBounds(b)
    ss = og.SimpleSetup(space)
    ss.setStateValidityChecker(lambda s: not checker.collisions([s[j] for j in range(N_ARM)], against))
    ss.getSpaceInformation().setStateValidityCheckingResolution(resolution)
    st, gl = space.allocState(), space.allocState()
    for j in range(N_ARM):
        st[j], gl[j] = float(start[j]), float(goal[j])
    ss.setStartAndGoalStates(st, gl)
    ss.setPlanner(og.RRTConnect(ss.getSpaceInformation()))
    solved = ss.solve(time_limit_s)
    if not solved or not ss.haveExactSolutionPath():
        return MotionResult(None, f"no collision-free path from home to the pre-grasp within {time_limit_s:.1f} s "
                            "(RRTConnect)", time.perf_counter() - t0, checker.checks - n0)
    ss.simplifySolution(0.2)
    path = ss.getSolutionPath()
    qs = [np.array([path.getState(i)[j] for j in range(N_ARM)]) for i in range(path.getStateCount())]
    return MotionResult(qs, "", time.perf_counter() - t0, checker.checks - n0,
                        {"waypoints": len(qs), "direct": len(qs) == 2, "sampled": True})


def first_collision(checker: CollisionChecker, qs: list[np.ndarray], against: dict[str, tuple[str, ...]],
                    closure: float = 0.0, step: float = 0.02) -> list[str]:
    """The collisions at the first colliding state along the piecewise-linear joint path ``qs``
    (checked every ``step`` rad of the largest joint motion; empty: the path is free)."""
    for a, b in zip(qs[:-1], qs[1:]):
        n = max(1, int(np.ceil(np.max(np.abs(b - a)) / step)))
        for s in np.linspace(0, 1, n + 1)[1:]:
            hits = checker.collisions(a + s * (b - a), against, closure=closure)
            if hits:
                return hits
    return []


def path_duration(qs: list[np.ndarray], speed: float = 1.0, minimum: float = 0.5) -> float:
    """Shortest duration of a minimum-jerk time scaling along the path within ``speed`` x the
    joint velocity limits (a quintic's peak speed is 15/8 of its mean)."""
    length = sum(float(np.max(np.abs(b - a) / (np.asarray(VELOCITY) * speed))) for a, b in zip(qs[:-1], qs[1:]))
    return max(minimum, 1.875 * length)


def along(qs: list[np.ndarray], s: float) -> np.ndarray:
    """The point at fraction ``s`` of the path's length (time-weighted by the joint velocity limits)."""
    seg = np.array([float(np.max(np.abs(b - a) / np.asarray(VELOCITY))) for a, b in zip(qs[:-1], qs[1:])])
    total = float(seg.sum())
    if total <= 0:
        return np.array(qs[-1], dtype=np.float64)
    x = float(np.clip(s, 0.0, 1.0)) * total
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    i = min(int(np.searchsorted(cum, x, side="right")) - 1, len(seg) - 1)
    f = 0.0 if seg[i] <= 0 else (x - cum[i]) / seg[i]
    return qs[i] + f * (qs[i + 1] - qs[i])
