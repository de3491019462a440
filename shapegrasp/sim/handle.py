"""The `simulation` artifact: everything needed to rebuild the simulated world exactly."""
from __future__ import annotations

from typing import Any

from pydantic import BaseModel, Field

from ..artifacts.base import Artifact
from .object_spec import ObjectSpec


class PlacedObject(BaseModel):
    """A neighbour object (clutter) at rest on the table: what it is and where (world pose
    x, y, z, qw, qx, qy, qz)."""

    spec: ObjectSpec
    pose: tuple[float, float, float, float, float, float, float]


class SimulationHandle(Artifact):
    """A recipe for the world the `sim` scene rendered, so an executor can rebuild it.

    The rebuild is deterministic: the same object (parts, colours, densities), resting at
    ``object_pose`` (the pose after settling, world frame, position + quaternion wxyz) on
    the same table, with the same physics settings, and the neighbour objects (``clutter``)
    where they settled. The world frame has z up and the
    table top at z = ``table_top_z``.
    """

    object_spec: ObjectSpec
    object_pose: tuple[float, float, float, float, float, float, float] = Field(
        description="settled object pose in the world: x, y, z, qw, qx, qy, qz")
    table_top_z: float = 0.0
    table_half_size: tuple[float, float, float] = (0.45, 0.45, 0.02)
    table_center_xy: tuple[float, float] = (0.0, 0.0)
    table_color: tuple[float, float, float] = (0.62, 0.55, 0.45)
    robot_base_xyz: tuple[float, float, float] = (-0.5, 0.0, 0.0)
    robot_base_yaw: float = 0.0
    timestep: float = 1.0 / 250.0
    camera: dict[str, Any] = {}  # width, height, fovy_deg, camera_to_world (OpenCV, 4x4 list)
    seed: int = 0
    accepted_parts: list[str] = []  # parts a correct grasp may use for the task, when known
    task: str = ""
    clutter: list[PlacedObject] = []  # neighbour objects (physical, not the target's ground truth)

    def result_fields(self) -> dict[str, Any]:
        return {"simulation": {"object_id": self.object_spec.object_id,
                               "category": self.object_spec.category,
                               "parts": self.object_spec.part_names(),
                               "object_pose": list(self.object_pose), "seed": self.seed,
                               "accepted_parts": list(self.accepted_parts),
                               **({"clutter": [c.spec.object_id for c in self.clutter]} if self.clutter else {})}}
