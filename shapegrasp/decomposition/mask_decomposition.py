"""C2D: the mask's outline as a thin slab mesh, split by CoACD down the threshold schedule.

Its settings are :class:`MaskDecompositionSettings` (the ``coacd_2d`` decomposer plugin's
``Params``).
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np
from pydantic import Field

from ..artifacts import Decomposition
from .cached_coacd import CachedCoacd
from .mask_polygon import mask_to_polygon
from .part_polygons import Candidate, image_polygon
from .settings import CoacdSearchParams
from .slab_mesh import slab_mesh
from .threshold_search import search_threshold


class MaskDecompositionSettings(CoacdSearchParams):
    """The 2D decomposition's settings: the shared search and CoACD settings, and the slab."""

    thickness: float = Field(0.05, gt=0, description="slab thickness relative to the object's longer side")


def decompose_mask(mask: np.ndarray, p: MaskDecompositionSettings, cache_dir: Path | None
                   ) -> tuple[Decomposition, dict[str, float]]:
    """Outline the mask (simplified polygon with its real holes), extrude it into a slab of
    unit size, run CoACD down the threshold schedule, and map each part's hull back to an
    image polygon clipped to the object. Returns the decomposition and seconds per step."""
    t0 = time.perf_counter()
    shape = mask_to_polygon(mask, p.simplify_px, p.min_hole_fraction)
    slab = slab_mesh(shape, p.thickness)
    t1 = time.perf_counter()
    coacd_fn = CachedCoacd(slab.vertices, slab.faces, p.coacd_options(), cache_dir)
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
    return Decomposition(source="2d", parts=out.parts, gamma=out.gamma, trials=out.trials,
                         reason=out.reason, cached=out.cached), timing
