"""Grasp poses in robot conventions: quaternions and ROS ``geometry_msgs/PoseStamped`` dicts.

The planner's :class:`~shapegrasp.artifacts.GraspPose` holds the gripper frame in the
camera's optical frame (x right, y down, z forward, as ROS's ``*_optical_frame``):
``rotation_camera`` has the closing direction as its x column, y = z x x, and the
approach direction (into the object) as its z column. This module turns that into what
a robot stack consumes::

    {"camera": PoseStamped, "base": PoseStamped (when camera_to_base is known),
     "world": PoseStamped (when the camera file gave camera_to_world),
     "gripper_opening_m": ..., "approach": {"camera": Vector3, "base": ...},
     "closing": {...}, "strategy": "top_down" | ..., "score": ... (None: not scored),
     "candidates": [the same fields for the planner's next ranked grasps on the part, "rank" 2, 3, ...],
     "convention": "..."}

with the field names of ROS 2 messages (``header.stamp.sec/nanosec``, ``header.frame_id``,
``pose.position.x/y/z``, ``pose.orientation.x/y/z/w``). Quaternions are unit length with
``w >= 0``. ``camera_to_base`` is the 4x4 pose of the camera in the base frame (the TF
transform base <- camera), row-major.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..errors import ConfigError

CONVENTION = ("gripper frame: z = approach direction (towards the object), x = closing direction "
              "(the fingers close along x), y = z cross x; camera frame = optical (x right, y down, "
              "z forward); quaternion (x, y, z, w), unit, w >= 0; positions in metres")
DEFAULT_FRAMES = {"camera_frame_id": "camera_optical_frame", "base_frame_id": "base_link",
                  "world_frame_id": "world"}


def quaternion_from_matrix(rotation: Any) -> tuple[float, float, float, float]:
    """(x, y, z, w) of a 3x3 rotation matrix: unit length, ``w >= 0`` (the nearest rotation
    is taken for a slightly non-orthonormal matrix)."""
    from scipy.spatial.transform import Rotation

    m = np.asarray(rotation, dtype=np.float64).reshape(3, 3)
    q = Rotation.from_matrix(m).as_quat()  # scalar last
    q = q / np.linalg.norm(q)
    if q[3] < 0 or (q[3] == 0 and next((c for c in q[:3] if c != 0), 0) < 0):
        q = -q
    return tuple(float(c) for c in q)  # type: ignore[return-value]


def matrix_from_quaternion(q: Sequence[float]) -> np.ndarray:
    """The 3x3 rotation matrix of a quaternion (x, y, z, w)."""
    from scipy.spatial.transform import Rotation

    return Rotation.from_quat(np.asarray(q, dtype=np.float64)).as_matrix()


def check_rigid_transform(value: Any, what: str = "camera_to_base") -> np.ndarray:
    """A 4x4 rigid transform (rotation + translation, last row 0 0 0 1) as float64, or a
    one-line ConfigError naming ``what`` and the problem."""
    try:
        t = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ConfigError(f"{what} must be a 4x4 matrix of numbers (row-major), got {value!r}") from None
    if t.shape != (4, 4) or not np.all(np.isfinite(t)):
        raise ConfigError(f"{what} must be a 4x4 matrix of finite numbers (row-major), "
                          f"got shape {t.shape}")
    if not np.allclose(t[3], [0, 0, 0, 1], atol=1e-6):
        raise ConfigError(f"{what}: the last row must be [0, 0, 0, 1], got {t[3].tolist()}")
    r = t[:3, :3]
    if not np.allclose(r.T @ r, np.eye(3), atol=1e-3) or np.linalg.det(r) < 0:
        raise ConfigError(f"{what}: the upper-left 3x3 block is not a rotation (orthonormal, det +1)")
    return t


def pose_stamped(position: Sequence[float], rotation: Any, frame_id: str,
                 stamp_s: float = 0.0) -> dict[str, Any]:
    """A ``geometry_msgs/PoseStamped`` as a dict (ROS 2 field names). ``stamp_s`` 0 means
    "latest" to tf2."""
    x, y, z, w = quaternion_from_matrix(rotation)
    sec = int(math.floor(stamp_s))
    nanosec = int(round((stamp_s - sec) * 1e9))
    if nanosec >= 1_000_000_000:
        sec, nanosec = sec + 1, nanosec - 1_000_000_000
    return {"header": {"stamp": {"sec": sec, "nanosec": nanosec}, "frame_id": str(frame_id)},
            "pose": {"position": _vector(position), "orientation": {"x": x, "y": y, "z": z, "w": w}}}


def _vector(v: Sequence[float]) -> dict[str, float]:
    x, y, z = (float(c) for c in v)
    return {"x": x, "y": y, "z": z}


def transform_pose(transform: Any, position: Sequence[float], rotation: Any) -> tuple[np.ndarray, np.ndarray]:
    """(position, rotation) of a pose given in frame A, expressed in frame B, where
    ``transform`` is the 4x4 pose of A in B."""
    t = np.asarray(transform, dtype=np.float64)
    r = np.asarray(rotation, dtype=np.float64).reshape(3, 3)
    return t[:3, :3] @ np.asarray(position, dtype=np.float64) + t[:3, 3], t[:3, :3] @ r


def robot_grasp_pose(grasp: Mapping[str, Any], *, camera_to_base: Any = None,
                     frames: Mapping[str, Any] | None = None, stamp_s: float = 0.0) -> dict[str, Any]:
    """The grasp (``result["grasp"]``, a GraspPose dump) in robot conventions (module docstring).

    ``frames`` may set ``camera_frame_id``, ``base_frame_id``, ``world_frame_id``;
    ``camera_to_base`` adds the pose in the base frame (checked: a rigid 4x4 transform).
    """
    ids = {**DEFAULT_FRAMES, **{k: v for k, v in (frames or {}).items() if k in DEFAULT_FRAMES and v}}
    pos = np.asarray(grasp["position_camera_m"], dtype=np.float64)
    rot = np.asarray(grasp["rotation_camera"], dtype=np.float64)
    out: dict[str, Any] = {"camera": pose_stamped(pos, rot, ids["camera_frame_id"], stamp_s)}
    approach = {"camera": _vector(rot[:, 2])}
    closing = {"camera": _vector(rot[:, 0])}
    if camera_to_base is not None:
        t = check_rigid_transform(camera_to_base)
        p_b, r_b = transform_pose(t, pos, rot)
        out["base"] = pose_stamped(p_b, r_b, ids["base_frame_id"], stamp_s)
        approach["base"], closing["base"] = _vector(r_b[:, 2]), _vector(r_b[:, 0])
    if grasp.get("position_world_m") is not None and grasp.get("rotation_world") is not None:
        r_w = np.asarray(grasp["rotation_world"], dtype=np.float64)
        out["world"] = pose_stamped(grasp["position_world_m"], r_w, ids["world_frame_id"], stamp_s)
        approach["world"], closing["world"] = _vector(r_w[:, 2]), _vector(r_w[:, 0])
    out.update(gripper_opening_m=float(grasp["width_m"]), approach=approach, closing=closing,
               feasible=bool(grasp.get("feasible", True)), node_id=grasp.get("node_id"),
               strategy=grasp.get("strategy", "top_down"), score=grasp.get("score"), convention=CONVENTION)
    if grasp.get("candidates"):  # the planner's other ranked grasps on the same part (planner=six_dof)
        out["candidates"] = [{"rank": k, **{key: v for key, v in robot_grasp_pose(
            {**c, "candidates": []}, camera_to_base=camera_to_base, frames=frames, stamp_s=stamp_s).items()
            if key != "convention"}} for k, c in enumerate(grasp["candidates"], start=2)]
    return out


def grasp_pose_fields(result: Mapping[str, Any], frames: Mapping[str, Any] | None) -> dict[str, Any]:
    """``{"grasp_pose": ...}`` for result.json when the run planned a grasp, else ``{}``.

    ``frames`` is the config's ``frames`` section (frame ids, ``camera_to_base``, ``stamp_s``).
    """
    grasp = result.get("grasp")
    if not grasp:
        return {}
    frames = dict(frames or {})
    return {"grasp_pose": robot_grasp_pose(grasp, camera_to_base=frames.get("camera_to_base"),
                                           frames=frames, stamp_s=float(frames.get("stamp_s") or 0.0))}
