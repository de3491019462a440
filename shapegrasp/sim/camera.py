"""The overhead RGB-D camera: its pose (OpenCV convention), intrinsics and rendered pictures.

SAPIEN's camera frame has x forward, y left, z up; OpenCV's has x right, y down, z forward.
``camera_to_world`` everywhere in ShapeGrasp is the OpenCV one.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..artifacts.observation import CameraIntrinsics

# columns: SAPIEN camera axes (x fwd, y left, z up) written in OpenCV camera axes
CV_FROM_SAPIEN = np.array([[0.0, -1.0, 0.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0]])


def look_at(eye, target, image_down_hint=(-1.0, 0.0, 0.0)) -> np.ndarray:
    """OpenCV camera_to_world (4x4) for a camera at ``eye`` looking at ``target``.

    ``image_down_hint`` is the world direction that should point down in the image.
    """
    eye, target = np.asarray(eye, float), np.asarray(target, float)
    z = target - eye
    z /= np.linalg.norm(z)
    y = np.asarray(image_down_hint, float)
    y = y - z * (y @ z)
    if np.linalg.norm(y) < 1e-6:
        raise ValueError("image_down_hint is parallel to the viewing direction")
    y /= np.linalg.norm(y)
    x = np.cross(y, z)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x, y, z, eye
    return T


def overhead_pose(target_xy, table_top_z: float, height_m: float, tilt_deg: float) -> np.ndarray:
    """A camera ``height_m`` above the table, tilted ``tilt_deg`` from vertical (towards -x), aimed at target."""
    tx, ty = target_xy
    back = height_m * np.tan(np.radians(tilt_deg))
    return look_at([tx + back, ty, table_top_z + height_m], [tx, ty, table_top_z])


def intrinsics_for(width: int, height: int, fovy_deg: float) -> CameraIntrinsics:
    """Pinhole intrinsics with pixel centres at integer coordinates (OpenCV)."""
    fy = (height / 2.0) / np.tan(np.radians(fovy_deg) / 2.0)
    return CameraIntrinsics(fx=fy, fy=fy, cx=width / 2.0 - 0.5, cy=height / 2.0 - 0.5)


def sapien_pose_from_cv(camera_to_world: np.ndarray) -> Any:
    import sapien
    from scipy.spatial.transform import Rotation

    R = np.asarray(camera_to_world)[:3, :3] @ CV_FROM_SAPIEN
    x, y, z, w = Rotation.from_matrix(R).as_quat()
    return sapien.Pose(list(np.asarray(camera_to_world)[:3, 3]), [w, x, y, z])


@dataclass
class Frame:
    rgb: np.ndarray  # (H, W, 3) uint8
    depth: np.ndarray  # (H, W) float32 metres, NaN where nothing was hit
    shape_ids: np.ndarray  # (H, W) render-shape ids (SAPIEN per-scene ids)


class Camera:
    """A SAPIEN camera placed with an OpenCV pose."""

    def __init__(self, scene: Any, camera_to_world: np.ndarray, width: int, height: int, fovy_deg: float,
                 near: float = 0.05, far: float = 4.0, name: str = "overhead") -> None:
        self.width, self.height, self.fovy_deg, self.far = width, height, fovy_deg, far
        self.camera_to_world = np.asarray(camera_to_world, dtype=np.float64)
        self.cam = scene.add_camera(name, width, height, float(np.radians(fovy_deg)), near, far)
        self.cam.set_local_pose(sapien_pose_from_cv(self.camera_to_world))
        self.scene = scene

    @property
    def intrinsics(self) -> CameraIntrinsics:
        return intrinsics_for(self.width, self.height, self.fovy_deg)

    def render(self, depth: bool = True) -> Frame:
        self.scene.update_render()
        self.cam.take_picture()
        rgb = (np.clip(self.cam.get_picture("Color")[..., :3], 0, 1) * 255 + 0.5).astype(np.uint8)
        if not depth:
            return Frame(rgb=rgb, depth=np.empty((0, 0), np.float32), shape_ids=np.empty((0, 0), np.int32))
        pos = self.cam.get_picture("Position")
        z = -pos[..., 2].astype(np.float32)
        hit = (pos[..., 3] < 1.0) & (z > 0) & (z < self.far)
        z[~hit] = np.nan
        seg = self.cam.get_picture("Segmentation")[..., 0].astype(np.int32)
        return Frame(rgb=rgb, depth=z, shape_ids=seg)
