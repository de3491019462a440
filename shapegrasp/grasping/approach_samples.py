"""Where a 6-DoF grasp may come from: approach directions around the part's visible surface
normals, and from the camera's side at the height of a tall upright part.

Normals: open3d's estimate (a KD-tree neighbourhood of ``normal_radius_m``) on the part's own
points, turned towards the camera. Seeds: open3d's farthest-point down-sampling of the part.
Each seed gives the approach into the surface (minus its normal) and ``cone_samples`` more
directions ``cone_deg`` off it; each direction ``closing_samples`` closing directions turned
about it from the horizontal one. Camera side (a part at least ``side_min_height_m`` tall):
the camera's viewing direction laid flat on the support plane, turned ``side_yaw_deg`` either
way and tilted ``side_tilt_deg`` down, aimed at the part's axis at a few heights, closing
horizontally (and vertically). A candidate's position is where its approach line first meets
the part's points (within ``line_radius_m`` of the line).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..shapes.metric import SupportFrame


@dataclass(frozen=True)
class Sampling:
    """How many candidates to draw and where (see the module docstring)."""

    n_seeds: int  # these five: the six_dof planner's settings (SixDofSettings), set there only
    cone_deg: float
    cone_samples: int
    closing_samples: int
    side_min_height_m: float
    normal_radius_m: float = 0.012
    side_heights: tuple[float, ...] = (0.4, 0.6, 0.8)
    side_yaw_deg: float = 30.0
    side_tilt_deg: tuple[float, ...] = (0.0, 20.0)
    line_radius_m: float = 0.008
    min_height_m: float = 0.04  # lowest grasp height above the plane for a side approach


@dataclass
class Approach:
    """A candidate's surface point, rotation (columns: closing x, y = z x x, approach z) and origin."""

    position: np.ndarray
    rotation: np.ndarray
    strategy: str


def frame_from(approach: np.ndarray, closing_hint: np.ndarray) -> np.ndarray | None:
    """The rotation with z = ``approach`` and x = ``closing_hint`` made orthogonal to it (None when
    they are parallel); x points to +u (image right) for a deterministic sign."""
    z = approach / np.linalg.norm(approach)
    x = closing_hint - (closing_hint @ z) * z
    n = np.linalg.norm(x)
    if n < 1e-6:
        return None
    x = x / n
    if x[0] < -1e-9 or (abs(x[0]) <= 1e-9 and x[1] < 0):
        x = -x
    return np.column_stack([x, np.cross(z, x), z])


def _turn(v: np.ndarray, axis: np.ndarray, angle: float) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    return Rotation.from_rotvec(axis / np.linalg.norm(axis) * angle).apply(v)


def _closings(approach: np.ndarray, up: np.ndarray, k: int) -> list[np.ndarray]:
    """``k`` closing directions about ``approach``, starting from the horizontal one."""
    ref = np.cross(up, approach)
    if np.linalg.norm(ref) < 1e-6:  # straight down: start from the camera's x axis
        ref = np.array([1.0, 0.0, 0.0])
    out = []
    for i in range(k):
        r = frame_from(approach, _turn(ref, approach, np.pi * i / k))
        if r is not None:
            out.append(r)
    return out


def _one_thread():
    """OpenMP limited to one thread where threadpoolctl is installed (else a no-op context)."""
    import contextlib

    try:
        from threadpoolctl import threadpool_limits
    except ImportError:
        return contextlib.nullcontext()
    return threadpool_limits(1, user_api="openmp")


def surface_entry(part: np.ndarray, through: np.ndarray, approach: np.ndarray, radius: float) -> np.ndarray | None:
    """Where the line ``through`` + t ``approach`` first meets the part's points (None: it misses)."""
    d = part - through
    t = d @ approach
    off = np.linalg.norm(d - np.outer(t, approach), axis=1)
    near = off <= radius
    if not near.any():
        return None
    return through + float(t[near].min()) * approach


def normal_cone(part: np.ndarray, s: Sampling, up: np.ndarray, seed: int = 0) -> list[Approach]:
    """Candidates around the part's visible surface normals (see the module docstring)."""
    import open3d as o3d

    if len(part) < 10:
        return []
    pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(part))
    with _one_thread():  # a few hundred points: OpenMP's threads cost more than they give on a busy CPU
        pc.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=s.normal_radius_m, max_nn=30))
    pc.orient_normals_towards_camera_location(np.zeros(3))
    normals = np.asarray(pc.normals)
    seeds = pc.farthest_point_down_sample(min(s.n_seeds, len(part)))
    tree = o3d.geometry.KDTreeFlann(pc)
    rng = np.random.default_rng(seed)
    out: list[Approach] = []
    for q in np.asarray(seeds.points):
        _, idx, _ = tree.search_knn_vector_3d(q, 1)
        a0 = -normals[idx[0]]
        if a0 @ up > 0.2:  # a normal facing down: the hand would come from below the part
            continue
        dirs = [a0]
        side = frame_from(a0, rng.normal(size=3))
        for i in range(s.cone_samples if side is not None else 0):
            tilt = _turn(a0, side[:, 0], np.radians(s.cone_deg))
            dirs.append(_turn(tilt, a0, 2 * np.pi * i / s.cone_samples))
        for a in dirs:
            a = a / np.linalg.norm(a)
            if a @ up > 0.2:
                continue
            p = surface_entry(part, q - a * 0.05, a, s.line_radius_m)
            for rot in _closings(a, up, s.closing_samples):
                out.append(Approach(position=p if p is not None else q, rotation=rot, strategy="normal_cone"))
    return out


def camera_side(part: np.ndarray, frame: SupportFrame, s: Sampling) -> list[Approach]:
    """Side approaches from the camera's side on a tall upright part (see the module docstring)."""
    if len(part) < 10 or not frame.from_plane:
        return []
    up = frame.n
    heights = frame.heights(part)
    top = float(np.quantile(heights, 0.95))
    if top < s.side_min_height_m:
        return []
    centre2 = np.median(frame.coords(part), axis=0)
    view = np.median(part, axis=0)
    view = view / np.linalg.norm(view)
    flat = view - (view @ up) * up
    if np.linalg.norm(flat) < 1e-3:  # a camera straight overhead sees no side
        return []
    flat /= np.linalg.norm(flat)
    out: list[Approach] = []
    for frac in s.side_heights:
        h = max(frac * top, s.min_height_m)
        if h > top - 0.01:
            continue
        axis_pt = frame.lift(centre2, h)
        for yaw in (0.0, -s.side_yaw_deg, s.side_yaw_deg):
            a_flat = _turn(flat, up, np.radians(yaw))
            for tilt in s.side_tilt_deg:
                a = _turn(a_flat, np.cross(a_flat, up), -np.radians(tilt))  # tilted downwards
                a = a / np.linalg.norm(a)
                p = surface_entry(part, axis_pt - a * 0.3, a, s.line_radius_m)
                if p is None:
                    continue
                for hint in (np.cross(a, up), up):
                    rot = frame_from(a, hint)
                    if rot is not None:
                        out.append(Approach(position=p, rotation=rot, strategy="camera_side"))
    return out
