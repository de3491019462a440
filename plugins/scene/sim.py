"""Scene `sim`: a SAPIEN table with one catalog object (and optional neighbours), seen by an
overhead or an oblique RGB-D camera (the scene itself: :mod:`shapegrasp.sim.catalog_scene`)."""
from __future__ import annotations

from typing import Any, ClassVar, Literal

import cv2
from pydantic import Field, model_validator

from shapegrasp.artifacts import Observation
from shapegrasp.errors import StageError
from shapegrasp.registry import register
from shapegrasp.sim.handle import SimulationHandle
from shapegrasp.stage_kinds import SceneSource


@register("sim")
class SimScene(SceneSource):
    """Renders one object from the catalog on a table in SAPIEN (CPU physics, Vulkan rendering).

    The object is placed with a seeded random yaw and offset and settles under gravity;
    the frame gives RGB, metric depth, the exact object mask and per-pixel ground-truth
    part labels. The camera is overhead (``camera_placement: overhead``, the default) or on a
    sphere around the object (``orbit``: elevation, azimuth, distance; world up is image up;
    elevation and azimuth drawn per seed and object when not given). ``clutter: N`` puts N
    neighbours (plain shapes or dev-split catalog objects) on the table touching the object:
    they are rendered and physical, but not in the mask or the part labels. The depth is what a passive stereo sensor would report
    (``depth_model: stereo``, :class:`shapegrasp.sim.camera.StereoSensor`): pixels of
    glossy, metal and glass parts go missing by material, glass may show the table behind
    it, the background beside near edges is occluded; then seeded Gaussian range noise.
    ``depth_model: ideal`` gives the renderer's depth (plus the noise). The ``simulation``
    output lets an executor rebuild the same world.
    """

    outputs: ClassVar[dict[str, type]] = {"observation": Observation, "simulation": SimulationHandle}

    class Params(SceneSource.Params):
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
        def _camera(self):
            lo, hi = self.camera_elevation_range_deg
            if not 0 < lo <= hi <= 90:
                raise ValueError(f"camera_elevation_range_deg must be [low, high] with 0 < low <= high <= 90, "
                                 f"got [{lo}, {hi}]")
            given = [k for k in ("camera_elevation_deg", "camera_azimuth_deg") if getattr(self, k) is not None]
            if given and self.camera_placement != "orbit":
                raise ValueError(f"{' and '.join(given)} place an orbit camera: add scene.camera_placement=orbit "
                                 f"(or scene=sim_oblique)")
            return self

    def run(self) -> dict[str, Any]:
        from shapegrasp.sim.catalog_scene import render_catalog_scene

        p = self.params
        seed = self.context.seed if p.seed is None else p.seed
        spec, name, task = catalog_object(p.object, p.task, seed)
        obs, handle, rgb = render_catalog_scene(spec, name, task, p, seed,
                                                neighbour_catalog=neighbour_catalog(seed) if p.clutter else None)
        path = self.picture_path("sim_rgb.png")
        if path is not None:
            cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
        return {"observation": obs, "simulation": handle}


def catalog_object(object_id: str, task_text: str, seed: int):
    """(object spec, the name given to the pipeline, the catalog task matching ``task_text`` or None)."""
    try:
        from shapegrasp.objects import catalog
    except ImportError as exc:
        raise StageError(f"the object catalog could not be imported: {exc}") from None
    spec = catalog.make_object(object_id, seed=seed)
    name = catalog.object_name(spec.object_id)
    wanted = " ".join(task_text.lower().split())
    task = next((t for t in catalog.load_tasks()
                 if t.object_id == spec.object_id and " ".join(t.task.lower().split()) == wanted), None)
    return spec, name, task


def neighbour_catalog(seed: int):
    """(the dev split's object ids, a builder): what catalog neighbours are drawn from (never
    the held-out test split's objects)."""
    from shapegrasp.objects import catalog
    from shapegrasp.objects.taskset import SPLIT_OBJECT_FILES

    ids = [i for path in SPLIT_OBJECT_FILES["dev"] for i in catalog.objects_in_file(path)]
    return ids, lambda object_id: catalog.make_object(object_id, seed=seed)
