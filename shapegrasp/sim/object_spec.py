"""Objects made of labelled primitive parts: the common language of the simulator and the benchmark.

An object is a list of rigid parts glued together. Each part is a box, cylinder or
capsule (or a convex mesh given by vertices), has a semantic name ("handle", "blade"),
a pose relative to the object frame (z up, object resting on z = 0), an RGB colour, a
density and a surface material (what the simulated stereo depth sensor makes of it, see
:mod:`shapegrasp.sim.camera`). The simulator builds one rigid body with one
collision/visual shape per part and labels each part's pixels in the segmentation image,
so metrics can tell which part a pixel (and a finger contact) belongs to.
"""
from __future__ import annotations

from typing import Literal, get_args

from pydantic import BaseModel, ConfigDict, Field

Material = Literal["matte", "glossy", "metal", "glass"]
MATERIALS: tuple[str, ...] = get_args(Material)


class PartSpec(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str = Field(description="semantic part name, e.g. 'handle'")
    shape: Literal["box", "cylinder", "capsule", "convex"]
    size: tuple[float, ...] = Field(
        description="box: half extents (x, y, z); cylinder/capsule: (radius, half_length) "
                    "along the part's local x axis; convex: unused")
    vertices: list[tuple[float, float, float]] | None = Field(
        None, description="convex: hull vertices in the part frame, metres")
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rotation_xyzw: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    color: tuple[float, float, float] = (0.5, 0.5, 0.5)  # RGB in 0..1
    density: float = 500.0  # kg/m^3
    material: Material = Field(
        "matte", description="surface finish, for the depth sensor model: matte (wood, rubber, "
                             "plastic), glossy (glazed ceramic, lacquer), metal (polished), glass")


class ObjectSpec(BaseModel):
    model_config = ConfigDict(extra="forbid")

    object_id: str = Field(description="unique id, e.g. 'hammer_01'")
    category: str = Field(description="e.g. 'hammer', the name given to the pipeline")
    parts: list[PartSpec]
    friction: float = 1.0

    def part_names(self) -> list[str]:
        return [p.name for p in self.parts]


class TaskSpec(BaseModel):
    """One object-task pair with the parts a correct grasp may use."""

    model_config = ConfigDict(extra="forbid")

    object_id: str
    task: str
    accepted_parts: list[str]
    avoid_parts: list[str] = []
    attributes: list[str] = []  # object attributes for the prompt, e.g. ["hot"]
    gripper_max_width_cm: float | None = None  # override for width-constrained tasks
