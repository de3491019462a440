"""2D convex decomposition: the mask's outline as a thin slab mesh, split by CoACD."""
from __future__ import annotations

from shapegrasp.artifacts import Decomposition, ObjectMask, Observation
from shapegrasp.decomposition.mask_decomposition import MaskDecompositionSettings, decompose_mask
from shapegrasp.picture_parts import decomposition_picture, write_picture
from shapegrasp.registry import register
from shapegrasp.stage_kinds import Decomposer2D


@register("coacd_2d")
class Coacd2D(Decomposer2D):
    """C2D: outline the mask (simplified polygon with its real holes), extrude it into a
    slab of unit size, run CoACD down the threshold schedule, and map each part's hull
    back to an image polygon clipped to the object
    (:func:`shapegrasp.decomposition.mask_decomposition.decompose_mask`). Writes parts_2d.png."""

    Params = MaskDecompositionSettings  # each parameter and its default: the library's settings class
    params: MaskDecompositionSettings

    last_timings: dict[str, float]  # seconds per step of the last run (read by the benchmark)

    def run(self, observation: Observation, mask: ObjectMask) -> Decomposition:
        p = self.params
        folder = self.context.cache_dir / "decomposition" if p.cache else None
        result, self.last_timings = decompose_mask(mask.for_image(observation.width, observation.height), p, folder)
        path = self.picture_path("parts_2d.png")  # labelled "2D part i": the run names the nodes later
        if path is not None:
            write_picture(path, decomposition_picture(observation, result))
        return result
