"""3D convex decomposition: the object's points as a voxel-column mesh on the support
plane, split by CoACD, each part mapped back to the image region where it is seen."""
from __future__ import annotations

import time
from typing import Literal

import numpy as np
from pydantic import Field

from shapegrasp.artifacts import Decomposition, ObjectMask, ObjectPoints, Observation
from shapegrasp.decomposition.cached_coacd import CachedCoacd
from shapegrasp.decomposition.height_field import height_field_mesh
from shapegrasp.decomposition.mask_polygon import mask_to_polygon
from shapegrasp.decomposition.part_polygons import Candidate, image_polygon
from shapegrasp.decomposition.pictures import write_parts_picture
from shapegrasp.decomposition.settings import CoacdSearchParams
from shapegrasp.decomposition.threshold_search import search_threshold
from shapegrasp.decomposition.visible_parts import subsample_grid, visible_polygons
from shapegrasp.errors import InputError
from shapegrasp.registry import register
from shapegrasp.stages import Decomposer3D


@register("coacd_3d")
class Coacd3D(Decomposer3D):
    """C3D: grid the object's points over the support plane (camera axis when there is
    none), close the top surface down to the plane as a watertight voxel-column mesh, run
    CoACD down the threshold schedule, and give each part the image region where the camera
    sees it (``part_outline``), clipped to the mask; ``vertices_m`` keeps its 3D hull.
    Too few valid points gives ``available=False`` with the reason instead of an error."""

    class Params(CoacdSearchParams):
        gamma_start: float = Field(0.2, gt=0, le=1, description="first CoACD concavity threshold tried")
        voxel_size_m: float = Field(0.0, ge=0, description=(
            "voxel edge in metres; 0 = the footprint's longer side / grid_cells"))
        grid_cells: int = Field(40, ge=4, description="cells along the footprint's longer side when voxel_size_m is 0")
        max_grid_cells: int = Field(160, ge=8, description="the voxel is coarsened so no side has more cells")
        min_points: int = Field(50, ge=4, description="fewer valid object points than this: 3D unavailable")
        simplify_px: float = Field(2.0, gt=0, description="tolerance of the mask outline parts are clipped to, pixels")
        part_outline: Literal["visible", "projected"] = Field("visible", description=(
            "visible: a part's image polygon is the hull of the pixels whose points lie in it; "
            "projected: the hull of its 3D hull projected through the intrinsics (a part under "
            "another then also covers the one on top)"))
        max_assign_points: int = Field(20000, ge=100, description=(
            "object points (on a regular pixel lattice) used to find which part each pixel sees"))

    last_timings: dict[str, float]  # seconds per step of the last run (read by the benchmark)

    def run(self, observation: Observation, mask: ObjectMask, object_points: ObjectPoints) -> Decomposition:
        p = self.params
        m = np.asarray(mask.mask, dtype=bool)
        if m.shape != (observation.height, observation.width):
            raise InputError(f"mask is {m.shape[1]}x{m.shape[0]} but the image is "
                             f"{observation.width}x{observation.height} (width x height)")
        pts = np.asarray(object_points.points, dtype=np.float64).reshape(-1, 3)
        pix = np.asarray(object_points.pixels).reshape(-1, 2)
        ok = np.isfinite(pts).all(axis=1) & (pts[:, 2] > 0)
        pts, pix = pts[ok], pix[ok]
        if len(pts) < p.min_points:
            what = "no valid depth on the object" if len(pts) == 0 else \
                f"only {len(pts)} valid 3D points on the object (need {p.min_points})"
            return Decomposition(source="3d", available=False, reason=what)
        t0 = time.perf_counter()
        shape = mask_to_polygon(m, p.simplify_px, min_hole_fraction=0.01)
        hf = height_field_mesh(pts, object_points.support_plane, p.voxel_size_m, p.grid_cells, p.max_grid_cells)
        unit = float(np.max(hf.vertices.max(axis=0) - hf.vertices.min(axis=0)))
        t1 = time.perf_counter()
        folder = self.context.cache_dir / "decomposition" if p.cache else None
        coacd_fn = CachedCoacd(hf.vertices / unit, hf.faces, p.coacd_options(), folder)
        timing = {"mesh_s": t1 - t0, "coacd_s": 0.0, "projection_s": 0.0}
        intr = observation.intrinsics
        sub, stride = subsample_grid(pix, p.max_assign_points)
        sub_pts, sub_pix = pts[sub], pix[sub]

        def decompose(gamma: float):
            ta = time.perf_counter()
            hulls, hit = coacd_fn(gamma)
            tb = time.perf_counter()
            cams = [hf.to_camera(hull * unit) for hull in hulls]
            if p.part_outline == "visible":
                polys = visible_polygons(cams, sub_pts, sub_pix, shape, stride)
            else:
                polys = [image_polygon(intr.project(c[c[:, 2] > 1e-6]), shape) for c in cams]
            cands = [Candidate(poly, cam) for poly, cam in zip(polys, cams) if poly is not None]
            timing["coacd_s"] += tb - ta
            timing["projection_s"] += time.perf_counter() - tb
            return cands, len(hulls), hit

        out = search_threshold(decompose, object_area=shape.area, shape=shape, **p.search_kwargs())
        self.last_timings = timing
        reason = out.reason
        if hf.notes:
            reason += "; " + "; ".join(hf.notes)
        result = Decomposition(source="3d", parts=out.parts, gamma=out.gamma, trials=out.trials,
                               reason=reason, cached=out.cached)
        write_parts_picture(self.picture_path("parts_3d.png"), observation.rgb, result.parts,
                            f"3D: {result.n_parts} parts, gamma {out.gamma:g}")
        return result
