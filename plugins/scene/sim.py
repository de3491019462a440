"""Scene `sim`: a SAPIEN table with one catalog object (and optional neighbours), seen by an
overhead or an oblique RGB-D camera (the scene itself: :mod:`shapegrasp.sim.catalog_scene`)."""
from __future__ import annotations

from typing import Any, ClassVar

import cv2

from shapegrasp.artifacts import Observation
from shapegrasp.errors import StageError
from shapegrasp.registry import register
from shapegrasp.sim.catalog_scene import CatalogSceneSettings, render_catalog_scene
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

    Params = CatalogSceneSettings  # each parameter and its default: the library's settings class
    params: CatalogSceneSettings

    def run(self) -> dict[str, Any]:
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
