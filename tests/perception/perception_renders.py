"""Multi-colour objects (and touching neighbours) rendered in SAPIEN with the simulator's own
modules, for the segmentation tests: one ObjectSpec per object, parts coloured per part,
seen top-down or obliquely, with the simulated stereo sensor's occlusion band and range noise.

These objects are made here for the tests (none is from the task set or its generators).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shapegrasp.artifacts import CameraIntrinsics
from shapegrasp.sim.object_spec import ObjectSpec, PartSpec

ORANGE, BLACK, GREY = (0.92, 0.42, 0.05), (0.05, 0.05, 0.06), (0.45, 0.45, 0.48)
DARK_BLUE, DARK_TABLE = (0.06, 0.10, 0.32), (0.11, 0.09, 0.09)
WOOD_TABLE = (0.62, 0.55, 0.45)


def _quat_xyzw(axis: str, deg: float) -> tuple[float, float, float, float]:
    from scipy.spatial.transform import Rotation

    return tuple(float(q) for q in Rotation.from_euler(axis, deg, degrees=True).as_quat())


def drill_spec(body=ORANGE, grip=BLACK, battery=ORANGE) -> ObjectSpec:
    """A cordless drill lying on its side: a barrel body (cylinder along x, on the table), a
    pistol grip growing out of the barrel's side and a battery pack at the grip's end."""
    return ObjectSpec(object_id="seg_drill", category="drill", parts=[
        PartSpec(name="body", shape="cylinder", size=(0.03, 0.09), position=(0.0, 0.0, 0.03), color=body),
        PartSpec(name="grip", shape="box", size=(0.018, 0.05, 0.018), position=(-0.03, -0.075, 0.03), color=grip),
        PartSpec(name="battery", shape="box", size=(0.045, 0.032, 0.03), position=(-0.03, -0.155, 0.03),
                 color=battery)])


def mug_spec(body=DARK_BLUE, handle=BLACK) -> ObjectSpec:
    """A closed mug (upright cylinder, 8 cm wide, 10 cm tall) with a C-shaped handle of three
    bars on its +x side, the top bar 1 cm below the rim."""
    up = _quat_xyzw("y", -90.0)  # the cylinder's axis (local x) to world z
    return ObjectSpec(object_id="seg_mug", category="mug", parts=[
        PartSpec(name="body", shape="cylinder", size=(0.04, 0.05), position=(0.0, 0.0, 0.05), rotation_xyzw=up,
                 color=body),
        PartSpec(name="handle_top", shape="box", size=(0.02, 0.007, 0.006), position=(0.056, 0.0, 0.084),
                 color=handle),
        PartSpec(name="handle_bar", shape="box", size=(0.006, 0.007, 0.03), position=(0.07, 0.0, 0.06),
                 color=handle),
        PartSpec(name="handle_bottom", shape="box", size=(0.02, 0.007, 0.006), position=(0.056, 0.0, 0.036),
                 color=handle)])


def box_object(name: str, half: tuple[float, float, float], color) -> ObjectSpec:
    return ObjectSpec(object_id=name, category="box", parts=[
        PartSpec(name="box", shape="box", size=half, position=(0.0, 0.0, half[2]), color=color)])


@dataclass
class Render:
    rgb: np.ndarray
    depth: np.ndarray  # metres, NaN where the sensor has none
    intrinsics: CameraIntrinsics
    object_ids: np.ndarray  # (H, W): 0 table, k = the k-th object (1-based)
    part_ids: np.ndarray  # (H, W): part index + 1 within its object

    def mask(self, k: int = 1) -> np.ndarray:
        return self.object_ids == k

    def part(self, k: int, part: int) -> np.ndarray:
        return (self.object_ids == k) & (self.part_ids == part)


def camera_pose(view: str, target=(0.0, 0.0, 0.0), distance: float = 0.6, azimuth_deg: float = 200.0,
                elevation_deg: float = 45.0):
    """OpenCV camera_to_world: ``top`` straight down, ``oblique`` ``elevation_deg`` above the table."""
    from shapegrasp.sim.camera import look_at

    t = np.asarray(target, float)
    if view == "top":
        return look_at(t + [0.0, 0.0, distance], t)
    if view != "oblique":
        raise ValueError(f"unknown view {view!r}")
    a, e = np.radians(azimuth_deg), np.radians(elevation_deg)
    eye = t + distance * np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    return look_at(eye, t, image_down_hint=(0.0, 0.0, -1.0))


def render(objects: list[tuple[ObjectSpec, tuple[float, float, float], float]], *, view: str = "top",
           width: int = 640, height: int = 480, table_color=WOOD_TABLE, seed: int = 0,
           target=(0.0, 0.0, 0.0), azimuth_deg: float = 200.0, elevation_deg: float = 45.0,
           noise_m: float = 0.001) -> Render:
    """Render ``objects`` ((spec, (x, y, z) of its frame, yaw in degrees) each) on a table, as
    placed (no settling), with stereo occlusion and range noise (sigma ``noise_m`` at 0.6 m)."""
    import sapien

    from shapegrasp.sim.camera import Camera, stereo_depth
    from support.sim_objects import stereo_sensor
    from shapegrasp.sim.scene_builder import build_object, build_world

    def pose(xyz, yaw):
        return sapien.Pose(list(xyz), [np.cos(np.radians(yaw) / 2), 0.0, 0.0, np.sin(np.radians(yaw) / 2)])

    (spec0, xyz0, yaw0), rest = objects[0], objects[1:]
    world = build_world(spec0, pose(xyz0, yaw0), timestep=1 / 250, table_color=table_color)
    shape_to_obj: dict[int, tuple[int, int]] = {sid: (1, k) for sid, k in world.render_ids.items()}
    for i, (spec, xyz, yaw) in enumerate(rest, start=2):
        entity, _ = build_object(world.scene, spec, pose(xyz, yaw))
        names = spec.part_names()
        for shape in entity.find_component_by_type(sapien.render.RenderBodyComponent).render_shapes:
            shape_to_obj[int(shape.per_scene_id)] = (i, names.index(shape.name) + 1)
    c2w = camera_pose(view, target, azimuth_deg=azimuth_deg, elevation_deg=elevation_deg)
    cam = Camera(world.scene, c2w, width, height, 45.0)
    frame = cam.render()
    obj_ids = np.zeros(frame.shape_ids.shape, np.int32)
    part_ids = np.zeros_like(obj_ids)
    for sid, (k, part) in shape_to_obj.items():
        obj_ids[frame.shape_ids == sid] = k
        part_ids[frame.shape_ids == sid] = part
    rng = np.random.default_rng(seed)
    depth, _ = stereo_depth(frame.depth, np.zeros(obj_ids.shape, np.int64), stereo_sensor(),
                            intrinsics=cam.intrinsics, camera_to_world=c2w, table_top_z=0.0, rng=rng)
    depth = depth + rng.normal(0.0, noise_m, depth.shape) * (np.nan_to_num(depth) / 0.6) ** 2
    return Render(rgb=frame.rgb, depth=depth.astype(np.float32), intrinsics=cam.intrinsics,
                  object_ids=obj_ids, part_ids=part_ids)


def in_point(r: Render, k: int, part: int) -> tuple[int, int]:
    """The most interior pixel of part ``part`` of object ``k`` (an in-point a user clicks)."""
    import cv2

    sel = r.part(k, part).astype(np.uint8)
    dist = cv2.distanceTransform(sel, cv2.DIST_L2, 5)
    v, u = np.unravel_index(int(np.argmax(dist)), dist.shape)
    return int(u), int(v)
