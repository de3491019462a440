"""One object on a table, settled under gravity and seen by the RGB-D camera (scene=sim).

The object is placed with a seeded random yaw and offset, optionally with neighbour objects
touching it (clutter, :mod:`.clutter`); the camera is overhead or on a sphere around the
object (``camera_placement: orbit``, elevation and azimuth given or drawn). The frame gives
RGB, metric depth, the exact object mask and per-pixel ground-truth part labels of the
target alone. The depth is what a passive stereo sensor would report (``depth_model:
stereo``, :class:`StereoSensor`) or the rendered depth (``ideal``), plus seeded range noise.

Random draws: the object's pose from ``seed``; the orbit camera's elevation and azimuth and
the clutter from (``seed``, the object id), so every task on one object sees one scene.

Its settings, each with its default, are :class:`CatalogSceneSettings` (the ``sim`` scene
plugin's ``Params``).
"""
from __future__ import annotations

import zlib
from collections.abc import Callable, Sequence
from typing import Any, Literal

import cv2
import numpy as np
from pydantic import ConfigDict, Field, model_validator

from ..artifacts import GroundTruthParts, Observation
from ..errors import StageError
from ..plugin import Params
from .camera import StereoSensor
from .handle import PlacedObject, SimulationHandle
from .object_spec import ObjectSpec, TaskSpec

# (candidate object ids, a builder) the neighbours may be drawn from besides plain shapes
NeighbourCatalog = tuple[Sequence[str], Callable[[str], ObjectSpec]]


class CatalogSceneSettings(Params):
    """The scene: which object and task, the image and the camera, the clutter, the depth
    sensor and the object's placement (the ``sim`` scene plugin's ``Params``)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    object: str = Field(description="catalog object id ('hammer_02') or category ('hammer'); wired "
                        "from the root key `object`")
    task: str = Field(description="the task given to the pipeline (root key `task`)")
    object_attributes: list[str] = Field(default_factory=list,
                                         description="object attributes; empty = those of the catalog task")
    seed: int | None = Field(None, description="placement and noise seed; None = the run's seed")
    width: int = Field(320, ge=32, le=1920, description="image width, pixels")
    height: int = Field(240, ge=32, le=1080, description="image height, pixels")
    fovy_deg: float = Field(45.0, gt=5, lt=120, description="vertical field of view, degrees")
    camera_height_m: float = Field(0.6, gt=0.2, le=2.0, description="camera height above the table, m")
    camera_tilt_deg: float = Field(10.0, ge=0, le=45, description="camera tilt from straight down, degrees")
    camera_placement: Literal["overhead", "orbit"] = Field(
        "overhead", description="overhead: camera_height_m above the table centre, tilted camera_tilt_deg "
        "(image down towards the robot); orbit: camera_distance_m from the object's centre at "
        "camera_elevation_deg above the table and camera_azimuth_deg about the vertical, world up = image up")
    camera_elevation_deg: float | None = Field(
        None, gt=0, le=90, description="orbit: angle of the optical axis with the table plane, degrees "
        "(90 = straight down); None = drawn per (seed, object) from camera_elevation_range_deg")
    camera_elevation_range_deg: tuple[float, float] = Field(
        (30.0, 75.0), description="orbit: [low, high] of the drawn elevation, degrees")
    camera_azimuth_deg: float | None = Field(
        None, description="orbit: direction from the object to the camera about the vertical, degrees from "
        "world +x (0 = across the table from the robot, 180 = over the robot); None = drawn in [0, 360)")
    camera_distance_m: float = Field(0.6, gt=0.15, le=2.0, description="orbit: camera distance from the object, m")
    clutter: int = Field(0, ge=0, le=8, description="neighbour objects placed touching the object (0 = none)")
    clutter_from: Literal["shapes", "catalog", "mixed"] = Field(
        "mixed", description="neighbours: plain boxes and cylinders, other dev-split catalog objects, or either")
    clutter_gap_m: float = Field(0.003, ge=0, le=0.02,
                                 description="largest gap between a neighbour's footprint and the object's, m")
    clutter_max_size_m: float = Field(0.2, gt=0, le=0.5, description="widest catalog neighbour, m")
    clutter_clear_view_deg: float = Field(
        40.0, ge=0, lt=180, description="no neighbour within this angle (about the vertical) of the camera's "
        "side of the object, degrees: nothing stands between the camera and the object")
    depth_noise_m: float = Field(0.001, ge=0, description="depth noise std at a range of camera_height_m "
                                 "(grows with range^2), m")
    depth_model: Literal["stereo", "ideal"] = Field(
        "stereo", description="stereo: passive-stereo failures by material and at edges; ideal: rendered depth")
    dropout_glossy: float = Field(0.1, ge=0, le=1, description="stereo: share of glossy pixels without depth")
    dropout_metal: float = Field(0.4, ge=0, le=1, description="stereo: share of polished-metal pixels without depth")
    dropout_glass: float = Field(0.8, ge=0, le=1, description="stereo: share of glass pixels without depth")
    glass_see_through: float = Field(0.5, ge=0, le=1,
                                     description="stereo: share of the other glass pixels reading the table behind")
    stereo_baseline_m: float = Field(0.02, ge=0, le=0.5,
                                     description="stereo: baseline, m (occlusion band at edges; 0 = none)")
    dropout_blob_px: float = Field(2.0, ge=0, le=20,
                                   description="stereo: size of the failure blobs, pixels (0 = single pixels)")
    max_offset_m: float = Field(0.03, ge=0, le=0.2, description="largest random x/y offset of the object, m")
    random_yaw: bool = Field(True, description="rotate the object by a random yaw")
    n_in_points: int = Field(1, ge=1, le=10, description="in-points placed inside the object's mask")

    @model_validator(mode="after")
    def _camera(self) -> "CatalogSceneSettings":
        lo, hi = self.camera_elevation_range_deg
        if not 0 < lo <= hi <= 90:
            raise ValueError(f"camera_elevation_range_deg must be [low, high] with 0 < low <= high <= 90, "
                             f"got [{lo}, {hi}]")
        given = [k for k in ("camera_elevation_deg", "camera_azimuth_deg") if getattr(self, k) is not None]
        if given and self.camera_placement != "orbit":
            raise ValueError(f"{' and '.join(given)} place an orbit camera: add scene.camera_placement=orbit "
                             f"(or scene=sim_oblique)")
        return self

    def stereo_sensor(self) -> StereoSensor:
        """The passive stereo sensor of these settings (``depth_model: stereo``)."""
        return StereoSensor(dropout_glossy=self.dropout_glossy, dropout_metal=self.dropout_metal,
                            dropout_glass=self.dropout_glass, glass_see_through=self.glass_see_through,
                            baseline_m=self.stereo_baseline_m, blob_px=self.dropout_blob_px)


def interior_points(mask: np.ndarray, n: int) -> list[tuple[int, int]]:
    """``n`` pixels deep inside the mask, spread apart: the first is the most interior one."""
    dist = cv2.distanceTransform(mask.astype(np.uint8), cv2.DIST_L2, 5)
    v, u = np.nonzero(dist >= 0.5 * dist.max())
    d = dist[v, u]
    chosen = [int(np.argmax(d))]
    while len(chosen) < min(n, len(u)):
        gap = np.min([(u - u[c]) ** 2 + (v - v[c]) ** 2 for c in chosen], axis=0)
        chosen.append(int(np.argmax(gap)))
    return [(int(u[c]), int(v[c])) for c in chosen]


def scene_rng(seed: int, object_id: str, stream: int) -> np.random.Generator:
    """The generator of one kind of draw (3: clutter, 4: camera view) for (seed, object)."""
    return np.random.default_rng([int(seed) & 0xFFFFFFFF, zlib.crc32(object_id.encode("utf-8")), stream])


def view_angles_for(p: CatalogSceneSettings, seed: int, object_id: str) -> tuple[float, float]:
    """(elevation, azimuth) in degrees of the orbit camera: as given, or drawn (elevation
    uniform in ``camera_elevation_range_deg``, azimuth uniform in [0, 360))."""
    rng = scene_rng(seed, object_id, 4)
    lo, hi = p.camera_elevation_range_deg
    e_draw, a_draw = float(rng.uniform(lo, hi)), float(rng.uniform(0.0, 360.0))
    elevation = e_draw if p.camera_elevation_deg is None else float(p.camera_elevation_deg)
    azimuth = a_draw if p.camera_azimuth_deg is None else float(p.camera_azimuth_deg)
    return elevation, azimuth % 360.0


def render_catalog_scene(spec: ObjectSpec, name: str, task: TaskSpec | None, p: CatalogSceneSettings, seed: int,
                         neighbour_catalog: NeighbourCatalog | None = None,
                         ) -> tuple[Observation, SimulationHandle, np.ndarray]:
    """(observation, the handle an executor rebuilds the world from, the rendered RGB) of
    ``spec`` (its catalog name ``name``; ``task``: the catalog's task spec, for the accepted
    parts and attributes, or None); ``neighbour_catalog``: objects clutter may be drawn from."""
    from .camera import Camera, orbit_pose, overhead_pose
    from .scene_builder import (
        build_world,
        pose_from_tuple,
        pose_tuple,
        random_object_pose,
        settle,
    )

    handle = SimulationHandle(object_spec=spec, object_pose=(0, 0, 0, 1, 0, 0, 0), seed=seed, task=p.task,
                              accepted_parts=list(task.accepted_parts) if task else [])
    rng = np.random.default_rng(seed)
    pose = random_object_pose(rng, handle.table_center_xy, handle.table_top_z, p.max_offset_m, drop_m=0.0005)
    if not p.random_yaw:
        pose.set_q([1.0, 0.0, 0.0, 0.0])
    orbit = p.camera_placement == "orbit"
    elevation, azimuth = view_angles_for(p, seed, spec.object_id) if orbit else (90.0 - p.camera_tilt_deg, 0.0)
    placed = _clutter(p, spec, pose, handle, azimuth, seed, neighbour_catalog) if p.clutter else []
    try:
        world = build_world(spec, pose, timestep=handle.timestep, table_half_size=handle.table_half_size,
                            table_center_xy=handle.table_center_xy, table_top_z=handle.table_top_z,
                            table_color=handle.table_color, render=True,
                            clutter=[(c_spec, pose_from_tuple(c_pose)) for c_spec, c_pose, _ in placed])
        settle(world)
        handle.object_pose = pose_tuple(world.body.entity_pose)
        handle.clutter = [PlacedObject(spec=c_spec, pose=pose_tuple(body.entity_pose))
                          for (c_spec, _, _), body in zip(placed, world.clutter)]
        if orbit:
            c2w = orbit_pose(_aim_point(spec, handle), elevation, azimuth, p.camera_distance_m)
        else:
            c2w = overhead_pose(handle.table_center_xy, handle.table_top_z, p.camera_height_m, p.camera_tilt_deg)
        cam = Camera(world.scene, c2w, p.width, p.height, p.fovy_deg)
        frame = cam.render()
    except RuntimeError as exc:
        raise StageError(f"SAPIEN could not build or render the scene: {exc}") from None
    handle.camera = {"width": p.width, "height": p.height, "fovy_deg": p.fovy_deg,
                     "camera_to_world": c2w.tolist()}
    part_ids = np.zeros(frame.shape_ids.shape, np.int32)
    for sid, k in world.render_ids.items():
        part_ids[frame.shape_ids == sid] = k
    mask = part_ids > 0
    if not mask.any():
        raise StageError(f"the object {spec.object_id!r} is not visible from the camera; "
                         f"reduce scene.max_offset_m or move the camera (scene.camera_height_m, "
                         f"scene.camera_distance_m)")
    depth, sensor_counts = frame.depth, {}
    if p.depth_model == "stereo":
        materials = _materials(part_ids, spec, frame.shape_ids, world.clutter_materials)
        depth, sensor_counts = _stereo(p, frame.depth, materials, cam, c2w, handle.table_top_z, seed)
    if p.depth_noise_m > 0:
        noise_rng = np.random.default_rng([seed, 1])
        scale = (np.nan_to_num(depth, nan=0.0) / p.camera_height_m) ** 2
        depth = (depth + noise_rng.normal(0.0, p.depth_noise_m, depth.shape) * scale).astype(np.float32)
    attrs = list(p.object_attributes) or (list(task.attributes) if task else [])
    extra: dict[str, Any] = {}
    if orbit:
        extra["camera"] = {"placement": "orbit", "elevation_deg": round(elevation, 3),
                           "azimuth_deg": round(azimuth, 3), "distance_m": p.camera_distance_m}
    if p.clutter:
        extra["clutter"] = [{"object_id": c.spec.object_id, "gap_m": round(gap, 5)}
                            for c, (_, _, gap) in zip(handle.clutter, placed)]
    obs = Observation(
        rgb=frame.rgb, depth=depth, intrinsics=cam.intrinsics, in_points=interior_points(mask, p.n_in_points),
        object_name=name, task=p.task, object_attributes=attrs, given_mask=mask, camera_to_world=c2w,
        ground_truth=GroundTruthParts(part_ids=part_ids, part_names={i + 1: n for i, n in
                                                                      enumerate(spec.part_names())},
                                      object_id=spec.object_id),
        source={"simulator": "sapien", "object_id": spec.object_id, "seed": seed,
                "object_pose": list(handle.object_pose), "accepted_parts": handle.accepted_parts,
                "depth_model": p.depth_model, **extra, **sensor_counts})
    return obs, handle, frame.rgb


def _clutter(p: CatalogSceneSettings, spec: ObjectSpec, pose: Any, handle: SimulationHandle, camera_azimuth: float,
             seed: int, catalog: NeighbourCatalog | None) -> list[tuple[ObjectSpec, tuple[float, ...], float]]:
    """The neighbours and where they stand (before settling), touching the target's footprint."""
    from .clutter import footprint, neighbour_specs, place_neighbours

    rng = scene_rng(seed, spec.object_id, 3)
    ids, build = catalog if catalog is not None else ((), None)
    ids = [i for i in ids if i != spec.object_id]
    specs = neighbour_specs(rng, p.clutter, p.clutter_from, ids, build, p.clutter_max_size_m)
    target = footprint(spec, pose.p, pose.q, handle.table_top_z)
    return place_neighbours(rng, target, specs, gap_max_m=p.clutter_gap_m, camera_azimuth_deg=camera_azimuth,
                            clear_half_angle_deg=p.clutter_clear_view_deg, table_top_z=handle.table_top_z)


def _aim_point(spec: ObjectSpec, handle: SimulationHandle) -> np.ndarray:
    """Where the orbit camera looks: the centre of the settled object's bounding box."""
    from .clutter import footprint

    fp = footprint(spec, handle.object_pose[:3], handle.object_pose[3:], handle.table_top_z)
    cx, cy = fp.centre()
    return np.array([cx, cy, handle.table_top_z + fp.top / 2.0])


def _materials(part_ids: np.ndarray, spec: ObjectSpec, shape_ids: np.ndarray, clutter: dict[int, int]) -> np.ndarray:
    """(H, W) each pixel's surface material (index into MATERIALS): the target's parts, the
    neighbours' surfaces, matte elsewhere (the table)."""
    from .object_spec import MATERIALS

    material_of_part = np.array([0] + [MATERIALS.index(part.material) for part in spec.parts])
    out = material_of_part[part_ids]
    for sid, m in clutter.items():
        out[shape_ids == sid] = m
    return out


def _stereo(p: CatalogSceneSettings, depth, materials, cam, c2w, table_top_z: float, seed: int):
    from .camera import stereo_depth

    return stereo_depth(depth, materials, p.stereo_sensor(), intrinsics=cam.intrinsics,
                        camera_to_world=c2w, table_top_z=table_top_z, rng=np.random.default_rng([seed, 2]))
