"""The RGB-D camera: its pose (OpenCV convention; overhead or on a sphere around the object),
intrinsics and rendered pictures, and the passive-stereo depth sensor model.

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


def orbit_pose(target, elevation_deg: float, azimuth_deg: float, distance_m: float) -> np.ndarray:
    """OpenCV camera_to_world of a camera on a sphere of radius ``distance_m`` around ``target``.

    ``elevation_deg``: the angle of the optical axis with the table plane (90 = straight down);
    ``azimuth_deg``: the direction from the target to the camera about the vertical, from world
    +x (0 = the side across the table from the robot, which stands at -x). World up is image
    up: a vertical edge through the target is a vertical image line, its top above its foot.
    Straight down (90) the image's down direction is the camera's azimuth direction.
    """
    e, a = np.radians(elevation_deg), np.radians(azimuth_deg)
    towards_camera = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    t = np.asarray(target, dtype=float)
    # image down: world down plus the horizontal direction to the camera's foot; this lies in
    # the vertical plane of the optical axis, so it is world down projected into the image
    # (and stays defined when looking straight down)
    return look_at(t + distance_m * towards_camera, t, image_down_hint=(np.cos(a), np.sin(a), -1.0))


def view_angles(camera_to_world: np.ndarray) -> tuple[float, float]:
    """(elevation, azimuth) in degrees of a camera pose: the optical axis' angle with the table
    plane (90 = straight down) and the direction from the viewed point to the camera about the
    vertical, from world +x (0 when looking straight down along no horizontal direction)."""
    z = np.asarray(camera_to_world, dtype=float)[:3, 2]
    elevation = float(np.degrees(np.arcsin(np.clip(-z[2], -1.0, 1.0))))
    azimuth = float(np.degrees(np.arctan2(-z[1], -z[0]))) % 360.0 if np.hypot(z[0], z[1]) > 1e-9 else 0.0
    return elevation, azimuth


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


@dataclass(frozen=True)
class StereoSensor:
    """A passive stereo depth sensor (like the paper's Oak-D SR: 2 cm baseline, no projector).

    Block-matching stereo finds a pixel's depth by matching a small window between the
    left and right images; it fails where the two views do not see the same texture:

    - specular surfaces show each camera a different reflection, so highlights do not
      match and the left-right consistency check rejects the pixel. ``dropout_glossy``
      (glazed ceramic, shiny plastic: small highlights) and ``dropout_metal`` (polished
      metal: mostly mirror-like) are the shares of such a surface's pixels left without
      depth;
    - transparent surfaces carry no texture of their own: the views match the background
      seen through them, or inconsistent reflections. ``dropout_glass`` of a glass
      surface's pixels get no depth, and of the rest ``glass_see_through`` report the
      depth of the table behind the glass;
    - matte surfaces are matched (the simulation draws them untextured, a passive sensor
      would need texture; that failure is not modelled);
    - at a depth edge the background next to the near surface is hidden from the second
      camera (occlusion): with the baseline along the image rows, a band of
      ``f * baseline * (1/z_near - 1/z_far)`` pixels left of each near edge has no match.

    Matching works on windows and the sensor filters its disparity, so failures come in
    blobs of about ``blob_px`` pixels, not as single pixels. The numbers are a sensor
    model (the order seen on specular and transparent objects with passive stereo), not
    tuned to the benchmark. The scene's sensor, each value with its default, comes from its
    settings (:meth:`shapegrasp.sim.catalog_scene.CatalogSceneSettings.stereo_sensor`).
    """

    dropout_glossy: float
    dropout_metal: float
    dropout_glass: float
    glass_see_through: float
    baseline_m: float
    blob_px: float

    def dropout(self, material: str) -> float:
        return {"glossy": self.dropout_glossy, "metal": self.dropout_metal,
                "glass": self.dropout_glass}.get(material, 0.0)


def plane_depth(intrinsics: CameraIntrinsics, camera_to_world: np.ndarray, shape: tuple[int, int],
                plane_z: float) -> np.ndarray:
    """(H, W) camera depth at which each pixel's ray meets the world plane z = ``plane_z`` (NaN if never)."""
    h, w = shape
    u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
    rays = np.stack([(u - intrinsics.cx) / intrinsics.fx, (v - intrinsics.cy) / intrinsics.fy, np.ones_like(u)], -1)
    T = np.asarray(camera_to_world, dtype=np.float64)
    dz = rays @ T[2, :3]  # world z component of each ray (camera depth 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        z = (plane_z - T[2, 3]) / dz
    return np.where(np.isfinite(z) & (z > 0), z, np.nan).astype(np.float32)


def occlusion_band(depth: np.ndarray, fx: float, baseline_m: float) -> np.ndarray:
    """(H, W) share of each pixel hidden from the right camera of a horizontal stereo pair
    (the left camera is the reference): 0 on open surfaces, up to 1 beside near edges."""
    disparity = fx * baseline_m / np.where(np.isfinite(depth) & (depth > 0), depth, np.inf)
    h, w = depth.shape
    x_right = np.arange(w, dtype=np.float64)[None, :] - disparity  # where each pixel lands in the right image
    nearest_right = np.minimum.accumulate(x_right[:, ::-1], axis=1)[:, ::-1]
    further = np.concatenate([nearest_right[:, 1:], np.full((h, 1), np.inf)], axis=1)
    return np.clip(x_right - further + 1.0, 0.0, 1.0)


def _blob_uniform(rng: np.random.Generator, shape: tuple[int, int], blob_px: float) -> np.ndarray:
    """Uniform(0, 1) values per pixel, correlated over about ``blob_px`` pixels."""
    from scipy.ndimage import gaussian_filter
    from scipy.special import ndtr

    g = rng.standard_normal(shape)
    if blob_px > 0:
        g = gaussian_filter(g, blob_px, mode="wrap")
        g /= max(float(g.std()), 1e-12)
    return ndtr(g)


def stereo_depth(depth: np.ndarray, materials: np.ndarray, sensor: StereoSensor, *,
                 intrinsics: CameraIntrinsics, camera_to_world: np.ndarray, table_top_z: float,
                 rng: np.random.Generator) -> tuple[np.ndarray, dict[str, int]]:
    """What ``sensor`` reports for the ideal ``depth`` (metres, NaN = nothing hit), given each
    pixel's material (``materials``: (H, W) indices into ``MATERIALS``).

    Returns the depth (NaN where the sensor has none) and pixel counts of each effect.
    """
    from .object_spec import MATERIALS

    out = np.array(depth, dtype=np.float32, copy=True)
    shape = out.shape
    p_drop = np.array([sensor.dropout(m) for m in MATERIALS])[materials]
    drop = _blob_uniform(rng, shape, sensor.blob_px) < p_drop
    glass = materials == MATERIALS.index("glass")
    through = glass & ~drop & (_blob_uniform(rng, shape, sensor.blob_px) < sensor.glass_see_through)
    occluded = rng.random(shape) < occlusion_band(depth, intrinsics.fx, sensor.baseline_m)
    table = plane_depth(intrinsics, camera_to_world, shape, table_top_z)
    out[through] = table[through]
    out[drop | occluded] = np.nan
    return out, {"material_dropout_px": int(drop.sum()), "see_through_px": int((through & ~occluded).sum()),
                 "occluded_px": int((occluded & ~drop).sum())}
