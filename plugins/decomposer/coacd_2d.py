"""2D convex decomposition: the mask's outline as a thin slab mesh, split by CoACD."""
from __future__ import annotations

import time

import numpy as np
from pydantic import Field

from shapegrasp.artifacts import Decomposition, ObjectMask, Observation
from shapegrasp.decomposition.cached_coacd import CachedCoacd
from shapegrasp.decomposition.mask_polygon import mask_to_polygon
from shapegrasp.decomposition.part_polygons import Candidate, image_polygon
from shapegrasp.decomposition.pictures import write_parts_picture
from shapegrasp.decomposition.settings import CoacdSearchParams
from shapegrasp.decomposition.slab_mesh import slab_mesh
from shapegrasp.decomposition.threshold_search import search_threshold
from shapegrasp.errors import InputError
from shapegrasp.registry import register
from shapegrasp.stages import Decomposer2D


@register("coacd_2d")
class Coacd2D(Decomposer2D):
    """C2D: outline the mask (simplified polygon with its real holes), extrude it into a
    slab of unit size, run CoACD down the threshold schedule, and map each part's hull
    back to an image polygon clipped to the object."""

    class Params(CoacdSearchParams):
        gamma_start: float = Field(0.15, gt=0, le=1, description="first CoACD concavity threshold tried")
        simplify_px: float = Field(2.0, gt=0, description="cv2.approxPolyDP tolerance for the outline, pixels")
        min_hole_fraction: float = Field(0.01, ge=0, description=(
            "holes at least this fraction of the object's area are kept (e.g. a mug handle loop); "
            "smaller ones are filled"))
        thickness: float = Field(0.05, gt=0, description="slab thickness relative to the object's longer side")

    last_timings: dict[str, float]  # seconds per step of the last run (read by the benchmark)

    def run(self, observation: Observation, mask: ObjectMask) -> Decomposition:
        p = self.params
        m = np.asarray(mask.mask, dtype=bool)
        if m.shape != (observation.height, observation.width):
            raise InputError(f"mask is {m.shape[1]}x{m.shape[0]} but the image is "
                             f"{observation.width}x{observation.height} (width x height)")
        t0 = time.perf_counter()
        shape = mask_to_polygon(m, p.simplify_px, p.min_hole_fraction)
        slab = slab_mesh(shape, p.thickness)
        t1 = time.perf_counter()
        folder = self.context.cache_dir / "decomposition" if p.cache else None
        coacd_fn = CachedCoacd(slab.vertices, slab.faces, p.coacd_options(), folder)
        timing = {"mesh_s": t1 - t0, "coacd_s": 0.0, "projection_s": 0.0}

        def decompose(gamma: float):
            ta = time.perf_counter()
            hulls, hit = coacd_fn(gamma)
            tb = time.perf_counter()
            cands = []
            for hull in hulls:
                poly = image_polygon(slab.to_pixels(hull), shape)
                if poly is not None:
                    cands.append(Candidate(poly))
            timing["coacd_s"] += tb - ta
            timing["projection_s"] += time.perf_counter() - tb
            return cands, len(hulls), hit

        out = search_threshold(decompose, object_area=shape.area, shape=shape, **p.search_kwargs())
        self.last_timings = timing
        result = Decomposition(source="2d", parts=out.parts, gamma=out.gamma, trials=out.trials,
                               reason=out.reason, cached=out.cached)
        write_parts_picture(self.picture_path("parts_2d.png"), observation.rgb, result.parts,
                            f"2D: {result.n_parts} parts, gamma {out.gamma:g}")
        return result
