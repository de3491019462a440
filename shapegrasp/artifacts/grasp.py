"""Grasp pose and execution outcome (SPEC steps 9 and 10)."""
from __future__ import annotations

from typing import Any

from .base import Artifact


class GraspPose(Artifact):
    """A grasp on one node (top-down by the paper's planner; any approach with planner=six_dof).

    ``rotation_camera`` is the 3x3 rotation (row-major) of the gripper frame in the
    camera frame: its z axis is the approach direction, its x axis the closing direction
    (across the part), so the fingers close across the part's principal axis.
    """

    node_id: str
    label: str | None = None
    pixel: tuple[float, float]
    position_camera_m: tuple[float, float, float]
    rotation_camera: list[list[float]]
    yaw_deg: float  # rotation of the part's principal axis about the approach axis
    width_m: float  # opening needed: part width + margin
    part_width_m: float
    feasible: bool = True  # False when the part is wider than the gripper opens
    position_world_m: tuple[float, float, float] | None = None
    rotation_world: list[list[float]] | None = None
    # where the finger pads are planned to meet the chosen part: where the closing line through the
    # grasp centre crosses the part's own outline (camera frame, m); with the hand fitted to the whole
    # object (planner.fit_hand) the fingers may close on more material than the part (width_m)
    finger_contacts_camera_m: list[tuple[float, float, float]] = []
    # feasible grasps on the next nodes of the ranking, best first, for a retry after a failed lift
    alternatives: list["GraspPose"] = []
    tried: list[dict[str, Any]] = []  # nodes tried before this one (fallback), with the reason
    notes: list[str] = []
    # 6-DoF candidates (planner=six_dof): how this grasp was made ("top_down", "normal_cone",
    # "camera_side"), the approach direction (= rotation_camera's z column, into the object), its
    # score (0..1, higher is better; None: not scored) with the terms it came from, and the other
    # ranked candidates on the same node, best first (this grasp is rank 1): an executor tries
    # this grasp, then ``candidates`` in order, then ``alternatives`` (the next nodes), each with
    # its own ``candidates``
    strategy: str = "top_down"
    approach_camera: tuple[float, float, float] | None = None
    score: float | None = None
    score_terms: dict[str, Any] = {}
    candidates: list["GraspPose"] = []

    def model_post_init(self, __context: Any) -> None:
        if self.approach_camera is None and len(self.rotation_camera) == 3:
            self.approach_camera = tuple(float(row[2]) for row in self.rotation_camera)  # the z column

    def result_fields(self) -> dict[str, Any]:
        return {"grasp": self.model_dump()}


class ExecutionOutcome(Artifact):
    """What happened when a robot (real or simulated) tried the grasp."""

    executor: str
    attempted: bool
    success: bool
    lift_height_m: float = 0.0
    touched_parts: list[str] = []  # ground-truth part names the fingers touched, at any moment
    # at the end of the hold: the parts each side's finger pads press on (thumb / finger_1 / finger_2),
    # and whether the object is pinched between the thumb and a finger (opposite sides)
    pad_parts: dict[str, list[str]] = {}
    pinched: bool = False
    # every attempt in order (node, outcome, pads) when the executor retried at the next part;
    # the fields above are the last attempt's
    attempts: list[dict[str, Any]] = []
    reason: str = ""
    # grasps passed over before the one tried (node, candidate rank, strategy, why: no collision-free path)
    tried: list[dict[str, Any]] = []
    # the joint trajectory the arm followed (planned motion): joint names, phases with waypoints and durations
    trajectory: dict[str, Any] = {}
    artifacts: dict[str, str] = {}  # file names written into the run dir (frames, GIF)
    details: dict[str, Any] = {}

    def result_fields(self) -> dict[str, Any]:
        return {"execution": self.model_dump()}
