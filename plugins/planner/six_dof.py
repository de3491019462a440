"""Grasp planner `six_dof`: ranked 6-DoF grasp candidates on the chosen part, the paper's
top-down grasp first (the geometry: :mod:`shapegrasp.grasping.six_dof`)."""
from __future__ import annotations

from typing import ClassVar

import numpy as np
from pydantic import Field

from shapegrasp.artifacts import GraspPose, ObjectMask, ObjectPoints, Observation, PartReasoning, ShapeGraph
from shapegrasp.grasping.six_dof import Reach, plan_six_dof_grasps
from shapegrasp.registry import register
from shapegrasp.sim.handle import SimulationHandle
from shapegrasp_plugins.planner.centroid_pca import CentroidPCAPlanner


@register("six_dof")
class SixDofPlanner(CentroidPCAPlanner):
    """The `centroid_pca` top-down grasp and sampled approaches on each ranked node, checked
    against the scene the camera observed and ranked by score.

    Candidates: the top-down grasp (every `centroid_pca` parameter applies to it), approaches
    in a ``cone_deg`` cone around the part's visible surface normals (``n_seeds`` seed points,
    ``cone_samples`` tilted directions each, ``closing_samples`` closing directions), and, on a
    part at least ``side_min_height_cm`` tall, side approaches from the camera's side. Each is
    checked for collision of the open hand swept in from ``pregrasp_cm`` back (the object's
    points and the depth image's other points, thinned to ``voxel_cm`` cubes; the table as the
    support plane), for the opening the material between the fingers needs, for where the pads
    land (on the chosen part; not on a node scored at most ``avoid_score_fraction`` of the best,
    nor on a neighbouring object) and for reachability (never from below; with a robot base,
    ``reach_m`` from it and not from its far side). The best passing candidate is the grasp,
    the next ``max_candidates - 1`` its ``candidates``, each with ``score`` and ``score_terms``;
    a node none of whose candidates passes gives way to the next (``tried`` says why).

    The robot base: ``robot_base_world_m`` (world frame, needs the observation's
    camera_to_world) or, in simulation, where the simulated arm stands.
    """

    inputs: ClassVar[dict[str, type]] = {**CentroidPCAPlanner.inputs, "simulation": SimulationHandle}
    optional_inputs = frozenset({"mask", "simulation"})

    class Params(CentroidPCAPlanner.Params):
        max_candidates: int = Field(6, ge=1, le=50, description="ranked candidates kept per node (the grasp and its candidates)")
        n_seeds: int = Field(6, ge=0, le=50, description="seed points on the part whose surface normals give approaches")
        cone_deg: float = Field(25.0, ge=0, le=80, description="half-angle of the cone of approaches round a normal, degrees")
        cone_samples: int = Field(4, ge=0, le=16, description="tilted approaches per seed on the cone (besides the normal)")
        closing_samples: int = Field(3, ge=1, le=12, description="closing directions tried about each approach")
        side_min_height_cm: float = Field(7.0, ge=0, description=(
            "a part at least this tall above the support plane also gets side approaches from the camera's side"))
        voxel_cm: float = Field(0.4, ge=0, description="the observed scene cloud keeps one point per cube of this size")
        grasp_depth_cm: float = Field(2.0, ge=0, description=(
            "the pinch point lies this far past the planned surface point (the jaco_sim executor's grasp_depth_m)"))
        pregrasp_cm: float = Field(10.0, ge=0, description=(
            "the hand comes in along the approach from this far back (the executor's pregrasp_m)"))
        avoid_score_fraction: float = Field(0.3, ge=0, le=1, description=(
            "a node of another name scored at most this fraction of the best node's score is avoided: no pad on it"))
        reach_m: float = Field(0.8, gt=0, description="farthest pinch point from the robot base, m")
        robot_base_world_m: tuple[float, float, float] | None = Field(None, description=(
            "the robot base in the world frame (null: the simulated arm's, else unknown)"))
        seed: int = Field(0, description="seed of the sampling (the cone's orientation)")

    def run(self, observation: Observation, graph: ShapeGraph, reasoning: PartReasoning,
            object_points: ObjectPoints, mask: ObjectMask | None = None,
            simulation: SimulationHandle | None = None) -> GraspPose:
        p = self.params
        base_w = p.robot_base_world_m or (simulation.robot_base_xyz if simulation is not None else None)
        base = None
        if base_w is not None and observation.camera_to_world is not None:
            t = np.asarray(observation.camera_to_world, dtype=np.float64)
            base = t[:3, :3].T @ (np.asarray(base_w, dtype=np.float64) - t[:3, 3])
        return plan_six_dof_grasps(observation, graph, reasoning, object_points, mask, self.context.robot, p,
                                   Reach(base=base, reach_m=p.reach_m))
