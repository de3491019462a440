"""Scene `sim`: a SAPIEN table with one catalog object, seen by an overhead RGB-D camera."""
from __future__ import annotations

from typing import Any, ClassVar, Literal

import cv2
import numpy as np
from pydantic import Field

from shapegrasp.artifacts import GroundTruthParts, Observation
from shapegrasp.errors import StageError
from shapegrasp.registry import register
from shapegrasp.sim.handle import SimulationHandle
from shapegrasp.stages import SceneSource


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


@register("sim")
class SimScene(SceneSource):
    """Renders one object from the catalog on a table in SAPIEN (CPU physics, Vulkan rendering).

    The object is placed with a seeded random yaw and offset and settles under gravity;
    the frame gives RGB, metric depth, the exact object mask and per-pixel ground-truth
    part labels. The depth is what a passive stereo sensor would report
    (``depth_model: stereo``, :class:`shapegrasp.sim.camera.StereoSensor`): pixels of
    glossy, metal and glass parts go missing by material, glass may show the table behind
    it, the background beside near edges is occluded; then seeded Gaussian range noise.
    ``depth_model: ideal`` gives the renderer's depth (plus the noise). The ``simulation``
    output lets an executor rebuild the same world.
    """

    outputs: ClassVar[dict[str, type]] = {"observation": Observation, "simulation": SimulationHandle}

    class Params(SceneSource.Params):
        object: str = Field("hammer", description="catalog object id ('hammer_02') or category ('hammer')")
        task: str = Field("hand over", description="the task given to the pipeline")
        object_attributes: list[str] = Field(default_factory=list,
                                             description="object attributes; empty = those of the catalog task")
        seed: int | None = Field(None, description="placement and noise seed; None = the run's seed")
        width: int = Field(320, ge=32, le=1920, description="image width, pixels")
        height: int = Field(240, ge=32, le=1080, description="image height, pixels")
        fovy_deg: float = Field(45.0, gt=5, lt=120, description="vertical field of view, degrees")
        camera_height_m: float = Field(0.6, gt=0.2, le=2.0, description="camera height above the table, m")
        camera_tilt_deg: float = Field(10.0, ge=0, le=45, description="camera tilt from straight down, degrees")
        depth_noise_m: float = Field(0.001, ge=0,
                                     description="depth noise std at the camera height (grows with z^2), m")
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

    def run(self) -> dict[str, Any]:
        from shapegrasp.sim.camera import Camera, overhead_pose
        from shapegrasp.sim.scene_builder import build_world, pose_tuple, random_object_pose, settle

        p = self.params
        seed = self.context.seed if p.seed is None else p.seed
        spec, name, task = self._object(seed)
        handle = SimulationHandle(object_spec=spec, object_pose=(0, 0, 0, 1, 0, 0, 0), seed=seed, task=p.task,
                                  accepted_parts=list(task.accepted_parts) if task else [])
        rng = np.random.default_rng(seed)
        pose = random_object_pose(rng, handle.table_center_xy, handle.table_top_z, p.max_offset_m, drop_m=0.0005)
        if not p.random_yaw:
            pose.set_q([1.0, 0.0, 0.0, 0.0])
        try:
            world = build_world(spec, pose, timestep=handle.timestep, table_half_size=handle.table_half_size,
                                table_center_xy=handle.table_center_xy, table_top_z=handle.table_top_z,
                                table_color=handle.table_color, render=True)
            settle(world)
            handle.object_pose = pose_tuple(world.body.entity_pose)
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
                             f"reduce scene.max_offset_m or raise scene.camera_height_m")
        depth, sensor_counts = frame.depth, {}
        if p.depth_model == "stereo":
            depth, sensor_counts = self._stereo(frame.depth, part_ids, spec, cam, c2w, handle.table_top_z, seed)
        if p.depth_noise_m > 0:
            noise_rng = np.random.default_rng([seed, 1])
            scale = (np.nan_to_num(depth, nan=0.0) / p.camera_height_m) ** 2
            depth = (depth + noise_rng.normal(0.0, p.depth_noise_m, depth.shape) * scale).astype(np.float32)
        attrs = list(p.object_attributes) or (list(task.attributes) if task else [])
        obs = Observation(
            rgb=frame.rgb, depth=depth, intrinsics=cam.intrinsics, in_points=interior_points(mask, p.n_in_points),
            object_name=name, task=p.task, object_attributes=attrs, given_mask=mask, camera_to_world=c2w,
            ground_truth=GroundTruthParts(part_ids=part_ids, part_names={i + 1: n for i, n in
                                                                          enumerate(spec.part_names())},
                                          object_id=spec.object_id),
            source={"simulator": "sapien", "object_id": spec.object_id, "seed": seed,
                    "object_pose": list(handle.object_pose), "accepted_parts": handle.accepted_parts,
                    "depth_model": p.depth_model, **sensor_counts})
        path = self.picture_path("sim_rgb.png")
        if path is not None:
            cv2.imwrite(str(path), cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2BGR))
        return {"observation": obs, "simulation": handle}

    def _stereo(self, depth, part_ids, spec, cam, c2w, table_top_z: float, seed: int):
        from shapegrasp.sim.camera import StereoSensor, stereo_depth
        from shapegrasp.sim.object_spec import MATERIALS

        p = self.params
        sensor = StereoSensor(dropout_glossy=p.dropout_glossy, dropout_metal=p.dropout_metal,
                              dropout_glass=p.dropout_glass, glass_see_through=p.glass_see_through,
                              baseline_m=p.stereo_baseline_m, blob_px=p.dropout_blob_px)
        material_of_part = np.array([0] + [MATERIALS.index(part.material) for part in spec.parts])
        return stereo_depth(depth, material_of_part[part_ids], sensor, intrinsics=cam.intrinsics,
                            camera_to_world=c2w, table_top_z=table_top_z, rng=np.random.default_rng([seed, 2]))

    def _object(self, seed: int):
        try:
            from shapegrasp.objects import catalog
        except ImportError as exc:
            raise StageError(f"the object catalog could not be imported: {exc}") from None
        spec = catalog.make_object(self.params.object, seed=seed)
        name = catalog.object_name(spec.object_id)
        wanted = " ".join(self.params.task.lower().split())
        task = next((t for t in catalog.load_tasks()
                     if t.object_id == spec.object_id and " ".join(t.task.lower().split()) == wanted), None)
        return spec, name, task
