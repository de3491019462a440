"""Grasp planner `six_dof`: ranked 6-DoF grasp candidates on the chosen part, the paper's
top-down grasp first (the geometry: :mod:`shapegrasp.grasping.six_dof`)."""
from __future__ import annotations

from typing import ClassVar

from shapegrasp.artifacts import GraspPose, ObjectMask, ObjectPoints, Observation, PartReasoning, ShapeGraph
from shapegrasp.grasping.six_dof import SixDofSettings, plan_six_dof_grasps, robot_reach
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

    Params = SixDofSettings  # each parameter and its default: the library's settings class
    params: SixDofSettings

    def run(self, observation: Observation, graph: ShapeGraph, reasoning: PartReasoning,
            object_points: ObjectPoints, mask: ObjectMask | None = None,
            simulation: SimulationHandle | None = None) -> GraspPose:
        p = self.params
        reach = robot_reach(observation, p, simulation.robot_base_xyz if simulation is not None else None)
        return plan_six_dof_grasps(observation, graph, reasoning, object_points, mask, self.context.robot, p, reach)
