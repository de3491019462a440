"""Settings shared by the CoACD decompositions: the threshold search, the mask outline,
CoACD's options, the cache. Each decomposition extends them with its own settings class
(:class:`~shapegrasp.decomposition.mask_decomposition.MaskDecompositionSettings`,
:class:`~shapegrasp.decomposition.point_decomposition.PointDecompositionSettings`), which
its decomposer plugin takes as its ``Params``: each parameter and its default is written
once, in the library."""
from __future__ import annotations

from typing import Any, Literal

from pydantic import ConfigDict, Field

from ..plugin import Params


class CoacdSearchParams(Params):
    """Threshold search, CoACD options and caching; both decompositions' settings extend this.
    The schedule's defaults are the 2D branch's; the 3D settings set a coarser one."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    gamma_start: float = Field(0.15, gt=0, le=1, description="first CoACD concavity threshold tried")
    gamma_step: float = Field(0.025, gt=0, description="how much gamma is lowered per try")
    gamma_floor: float = Field(0.01, gt=0, le=1, description="lowest gamma tried")
    min_parts: int = Field(2, ge=1, description="stop once this many meaningful parts are found")
    min_part_fraction: float = Field(0.02, ge=0, lt=1, description=(
        "a part is meaningful when its image area is at least this fraction of the object's; "
        "smaller parts are merged into the neighbour they touch most (dropped if isolated)"))
    preprocess_mode: Literal["off", "auto", "on"] = Field("off", description=(
        "CoACD manifold preprocessing; the meshes built here are already watertight, so off"))
    preprocess_resolution: int = Field(30, ge=10, description="CoACD remeshing resolution when preprocessing")
    resolution: int = Field(2000, ge=100, description="CoACD surface samples for the concavity metric")
    mcts_iterations: int = Field(60, ge=10, description="CoACD tree-search iterations per cut")
    mcts_max_depth: int = Field(2, ge=1, description="CoACD tree-search depth")
    mcts_nodes: int = Field(10, ge=2, description="CoACD candidate cut planes per search node")
    max_convex_hull: int = Field(-1, description="cap on CoACD's part count (-1: none)")
    simplify_px: float = Field(2.0, gt=0, description="tolerance of the simplified mask outline (cv2.approxPolyDP), pixels")
    min_hole_fraction: float = Field(0.01, ge=0, description=(
        "holes of the mask outline at least this fraction of the object's area are kept (e.g. a mug "
        "handle loop); smaller ones are filled"))
    seed: int = Field(0, description="CoACD random seed (fixed so results are reproducible and cacheable)")
    cache: bool = Field(True, description="reuse CoACD results stored under cache_dir/decomposition")

    def coacd_options(self) -> dict[str, Any]:
        """The keyword arguments for ``coacd.run_coacd`` (threshold excluded)."""
        return {"preprocess_mode": self.preprocess_mode, "preprocess_resolution": self.preprocess_resolution,
                "resolution": self.resolution, "mcts_iterations": self.mcts_iterations,
                "mcts_max_depth": self.mcts_max_depth, "mcts_nodes": self.mcts_nodes,
                "max_convex_hull": self.max_convex_hull, "seed": self.seed}

    def search_kwargs(self) -> dict[str, Any]:
        return {"gamma_start": self.gamma_start, "step": self.gamma_step, "floor": self.gamma_floor,
                "min_parts": self.min_parts, "min_part_fraction": self.min_part_fraction}
