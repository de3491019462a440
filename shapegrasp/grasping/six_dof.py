"""6-DoF grasp candidates on the chosen part, ranked: the paper's top-down grasp first, then
approaches sampled around the part's visible surface normals and from the camera's side.

For each node of the reasoner's ranking (falling back to the next when none of a node's
candidates passes): the `centroid_pca` grasp on the node (:mod:`.top_down`), and the sampled
approaches (:mod:`.approach_samples`), each checked against the observed scene cloud
(:mod:`.scene_cloud`, :mod:`.hand_volume`) and scored. A candidate passes when its swept hand
hits no observed point and not the table, the gripper opens wide enough, no pad lands on an
avoided part (a node the reasoner scored at most ``avoid_score_fraction`` of the best, not of
the chosen part's name) or a neighbouring object, and the arm can come from there (not from
below; with a known robot base, within ``reach_m`` of it and not from its far side). Score
(0..1): a weighted sum of the pads on the chosen part, clearance, reachability, how square the
closing direction is to the camera ray (the far side of a part is unseen) and spare opening;
a candidate that fails a check has its score multiplied by ``FAILED_FACTOR``. Order: passing
candidates first, the top-down one first among them, then by score.

Its settings, each with its default, are :class:`SixDofSettings` (the ``six_dof`` grasp planner
plugin's ``Params``): the top-down grasp's (:class:`.top_down_settings.TopDownSettings`) and the
sampling, checks and reach of the other candidates.
"""
from __future__ import annotations

from dataclasses import dataclass
import numpy as np
from pydantic import ConfigDict, Field

from ..artifacts import GraspPose, ObjectMask, ObjectPoints, Observation, PartReasoning, ShapeGraph
from ..errors import StageError
from ..plugin import RobotSpec
from ..shapes.metric import support_frame
from ..shapes.primitives import image_angle
from .approach_samples import Approach, Sampling, camera_side, normal_cone
from .hand_volume import Check, HandGeometry, check_candidate
from .scene_cloud import OBJECT, SceneCloud, observed_scene
from .top_down import plan_top_down_grasp
from .top_down_settings import TopDownSettings

FAILED_FACTOR = 0.3
WEIGHTS = {"pads_on_part": 0.4, "clearance": 0.2, "reach": 0.15, "view": 0.15, "spare_opening": 0.1}


class SixDofSettings(TopDownSettings):
    """The top-down grasp's settings (it is the first candidate) and the other candidates' sampling,
    checks, ranking and reach."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    max_candidates: int = Field(6, ge=1, le=50, description=(
        "ranked candidates kept per node (the grasp and its candidates)"))
    n_seeds: int = Field(6, ge=0, le=50, description="seed points on the part whose surface normals give approaches")
    cone_deg: float = Field(25.0, ge=0, le=80, description=(
        "half-angle of the cone of approaches round a normal, degrees"))
    cone_samples: int = Field(4, ge=0, le=16, description=(
        "tilted approaches per seed on the cone (besides the normal)"))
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


@dataclass(frozen=True)
class Reach:
    """Where the arm can come from: ``base`` the robot base (camera frame, None: unknown),
    ``reach_m`` how far from it the pinch point may be, ``max_up`` the largest upward component
    an approach may have (0 = horizontal)."""

    base: np.ndarray | None = None
    reach_m: float = 0.8
    max_up: float = 0.2


def robot_reach(observation: Observation, p: SixDofSettings,
                simulated_base_world: tuple[float, float, float] | None = None) -> Reach:
    """The :class:`Reach` of the settings: the robot base ``p.robot_base_world_m`` (else
    ``simulated_base_world``, where the simulated arm stands; both world frame) in the camera
    frame (unknown without the observation's camera_to_world), ``p.reach_m`` from it."""
    base_w = p.robot_base_world_m or simulated_base_world
    base = None
    if base_w is not None and observation.camera_to_world is not None:
        t = np.asarray(observation.camera_to_world, dtype=np.float64)
        base = t[:3, :3].T @ (np.asarray(base_w, dtype=np.float64) - t[:3, 3])
    return Reach(base=base, reach_m=p.reach_m)


@dataclass
class Scored:
    approach: Approach
    check: Check
    terms: dict[str, float]
    score: float
    top_down: GraspPose | None = None

    @property
    def passes(self) -> bool:
        return not self.check.failures


def reach_terms(position: np.ndarray, rot: np.ndarray, up: np.ndarray, reach: Reach) -> tuple[float, list[str]]:
    """(reachability 0..1, why not) of an approach at ``position`` along ``rot``'s z column."""
    a = rot[:, 2]
    fails = []
    if a @ up > reach.max_up:
        fails.append("the hand would come from below")
    if reach.base is None:
        return 1.0, fails
    d = position - reach.base
    if np.linalg.norm(d) > reach.reach_m:
        fails.append(f"{np.linalg.norm(d):.2f} m from the robot base (reach {reach.reach_m:.2f} m)")
    a_flat, d_flat = a - (a @ up) * up, d - (d @ up) * up
    flat = float(np.linalg.norm(a_flat))
    if flat < 1e-6 or np.linalg.norm(d_flat) < 1e-6:
        return 1.0, fails
    cos = float(a_flat @ d_flat / (flat * np.linalg.norm(d_flat)))
    if flat > 0.5 and cos < -0.3:
        fails.append("the approach comes from the far side of the robot")
    return float(1.0 - flat * (1.0 - cos) / 2.0), fails


def score_candidate(scene: SceneCloud, local: np.ndarray, ap: Approach, g: HandGeometry, own: np.ndarray,
                    avoided: np.ndarray, reach: Reach, *, centre: bool = True,
                    opening: float | None = None) -> Scored:
    """Check and score one candidate (see the module docstring)."""
    chk = check_candidate(scene, local, ap.position, ap.rotation, g, own, avoided, centre=centre, opening=opening)
    pos = ap.position + ap.rotation[:, 0] * chk.centre_shift
    r, fails = reach_terms(pos, ap.rotation, scene.frame.n, reach)
    chk.failures += fails
    ray = pos / max(np.linalg.norm(pos), 1e-9)
    hits = chk.hits_fingers + chk.hits_palm
    terms = {"pads_on_part": chk.pads_on_part, "clearance": float(max(0.0, 1.0 - hits / (2.0 * g.min_hits))),
             "reach": r, "view": float(1.0 - abs(ap.rotation[:, 0] @ ray)),
             "spare_opening": float(np.clip(1.0 - chk.span / g.max_opening, 0.0, 1.0))}
    score = sum(WEIGHTS[k] * v for k, v in terms.items())
    if chk.failures:
        score *= FAILED_FACTOR
    return Scored(ap, chk, terms, float(score))


def hand_geometry(robot: RobotSpec, p: SixDofSettings) -> HandGeometry:
    """The open hand of ``robot`` with the planner's grasp depth, pre-grasp and clearance (m)."""
    return HandGeometry(max_opening=robot.gripper_max_width_cm / 100.0, margin=robot.grasp_margin_cm / 100.0,
                        finger_width=robot.finger_width_cm / 100.0, finger_thickness=robot.finger_thickness_cm / 100.0,
                        finger_spread=robot.finger_spread_cm / 100.0, grasp_depth=p.grasp_depth_cm / 100.0,
                        pregrasp=p.pregrasp_cm / 100.0, clearance=p.landing_clearance_cm / 100.0)


def sampling(p: SixDofSettings) -> Sampling:
    """How many candidates the planner draws and where, from its settings."""
    return Sampling(n_seeds=p.n_seeds, cone_deg=p.cone_deg, cone_samples=p.cone_samples,
                    closing_samples=p.closing_samples, side_min_height_m=p.side_min_height_cm / 100.0)


def plan_six_dof_grasps(observation: Observation, graph: ShapeGraph, reasoning: PartReasoning,
                        object_points: ObjectPoints, mask: ObjectMask | None, robot: RobotSpec,
                        p: SixDofSettings, reach: Reach) -> GraspPose:
    """The best passing candidate on the best node that has one, with its ranked ``candidates``
    and the next nodes' as ``alternatives`` (see the module docstring)."""
    if not reasoning.ranking:
        raise StageError("the reasoner ranked no nodes; nothing to grasp")
    frame = support_frame(object_points.support_plane)
    scene = observed_scene(observation, object_points, mask, graph, frame, voxel_m=p.voxel_cm / 100.0,
                           edge_margin_px=p.neighbour_margin_px)
    g, s = hand_geometry(robot, p), sampling(p)
    order = reasoning.ranking if p.fallback_to_next else reasoning.ranking[:1]
    tried: list[dict] = []
    chosen: tuple[str, list[Scored]] | None = None
    first: tuple[str, list[Scored]] | None = None
    alternatives: list[GraspPose] = []
    for node_id in order:
        if chosen is not None and len(alternatives) >= p.max_alternatives:
            break
        ranked = _node_candidates(node_id, observation, graph, reasoning, object_points, mask, robot, p, scene, g,
                                  s, reach)
        label = reasoning.labels.get(node_id) or graph.node(node_id).label
        if first is None and ranked:
            first = (node_id, ranked)
        if chosen is not None:
            if ranked and ranked[0].passes:
                alternatives.append(_with_candidates(node_id, ranked, label, observation, g, p,
                                                     [f"alternative: rank {reasoning.ranking.index(node_id) + 1}"]))
            continue
        if ranked and ranked[0].passes:
            chosen = (node_id, ranked)
            continue
        why = "; ".join(dict.fromkeys(ranked[0].check.failures)) if ranked else "no candidate (too few points)"
        tried.append({"node_id": node_id, "label": label, "reason": f"no candidate passes: {why}"})
    if chosen is None:
        if first is None:
            raise StageError(f"none of the nodes {order} has enough valid 3D points for a grasp candidate; "
                             "check the depth image and the point cloud (planner=none stops after the part selection)")
        node_id, ranked = first
        label = reasoning.labels.get(node_id) or graph.node(node_id).label
        pose = _with_candidates(node_id, ranked, label, observation, g, p,
                                [f"not feasible: no candidate on any ranked node passes; returning the best on {node_id}"])
        pose.tried = [t for t in tried if t["node_id"] != node_id]
        return pose
    node_id, ranked = chosen
    label = reasoning.labels.get(node_id) or graph.node(node_id).label
    notes = ([f"fell back from {reasoning.ranking[0]} to {node_id} (rank {reasoning.ranking.index(node_id) + 1}); "
              "see 'tried'"] if tried else [])
    pose = _with_candidates(node_id, ranked, label, observation, g, p, notes)
    pose.tried, pose.alternatives = tried, alternatives
    return pose


def _node_candidates(node_id: str, observation: Observation, graph: ShapeGraph, reasoning: PartReasoning,
                     object_points: ObjectPoints, mask: ObjectMask | None, robot: RobotSpec, p: SixDofSettings,
                     scene: SceneCloud, g: HandGeometry, s: Sampling, reach: Reach) -> list[Scored]:
    """Every candidate on one node, checked, scored and ordered."""
    idx = graph.node_ids.index(node_id)
    label = reasoning.labels.get(node_id) or graph.node(node_id).label
    names = {i: (reasoning.labels.get(n.id) or n.label) for i, n in enumerate(graph.nodes)}
    own = np.array([OBJECT] + [i for i, nm in names.items() if i == idx or (label and nm == label)])
    best = max((reasoning.scores.get(n, 0.0) for n in graph.node_ids), default=0.0)
    avoided = np.array([i for i, n in enumerate(graph.nodes) if i not in own
                        and reasoning.scores.get(n.id, 0.0) <= p.avoid_score_fraction * best] or [-99])
    part = scene.points[scene.labels == idx]
    if len(part) < p.min_points:
        return []
    centre = np.median(part, axis=0)
    local = scene.near(centre, float(np.ptp(part, axis=0).max()) / 2.0 + g.pregrasp + g.palm_gap + g.palm_length)
    out: list[Scored] = []
    td = _top_down(node_id, observation, graph, reasoning, object_points, mask, robot, p)
    if td is not None:
        rot = np.asarray(td.rotation_camera, dtype=np.float64)
        sc = score_candidate(scene, local, Approach(np.asarray(td.position_camera_m), rot, "top_down"), g, own,
                             avoided, reach, centre=False, opening=td.width_m)
        if not td.feasible:
            sc.check.failures.insert(0, "; ".join(n for n in td.notes if n.startswith("not feasible")) or "not feasible")
            sc.score = sc.score * FAILED_FACTOR if len(sc.check.failures) == 1 else sc.score
        sc.top_down = td
        out.append(sc)
    for ap in normal_cone(part, s, scene.frame.n, seed=p.seed) + camera_side(part, scene.frame, s):
        out.append(score_candidate(scene, local, ap, g, own, avoided, reach))
    out.sort(key=lambda c: (not c.passes, c.top_down is None, -c.score))
    return out


def _top_down(node_id: str, observation: Observation, graph: ShapeGraph, reasoning: PartReasoning,
              object_points: ObjectPoints, mask: ObjectMask | None, robot: RobotSpec,
              p: SixDofSettings) -> GraspPose | None:
    """The `centroid_pca` grasp on this node alone (None when the node has too few points)."""
    only = PartReasoning(labels=reasoning.labels, scores=reasoning.scores, ranking=[node_id], backend=reasoning.backend)
    q = p.model_copy(update={"fallback_to_next": False, "max_alternatives": 0})
    try:
        return plan_top_down_grasp(observation, graph, only, object_points, mask, robot, q)
    except StageError:
        return None


def _with_candidates(node_id: str, ranked: list[Scored], label: str | None, observation: Observation,
                     g: HandGeometry, p: SixDofSettings, notes: list[str]) -> GraspPose:
    """The first candidate as a GraspPose, with the next ones (up to ``p.max_candidates``) in ``candidates``."""
    poses = [_pose(node_id, c, label, observation, g) for c in ranked[:max(1, p.max_candidates)]]
    head = poses[0]
    head.notes = notes + head.notes
    head.candidates = poses[1:]
    return head


def _pose(node_id: str, c: Scored, label: str | None, observation: Observation, g: HandGeometry) -> GraspPose:
    terms = {**{k: round(v, 4) for k, v in c.terms.items()}, "failures": list(dict.fromkeys(c.check.failures)),
             "span_m": round(c.check.span, 4), "points_between": c.check.n_between,
             "pad_slant_deg": round(c.check.pad_slant_deg, 1),
             "hits_fingers": c.check.hits_fingers, "hits_palm": c.check.hits_palm}
    if c.top_down is not None:
        return c.top_down.model_copy(update={"strategy": "top_down", "score": round(c.score, 4), "score_terms": terms,
                                             "feasible": c.passes, "alternatives": [], "tried": []})
    rot = c.approach.rotation
    pos = c.approach.position + rot[:, 0] * c.check.centre_shift
    intr = observation.intrinsics
    pixel = intr.project(pos[None])[0]
    tip = intr.project((pos + rot[:, 1] * 0.01)[None])[0]
    pos_w = rot_w = None
    if observation.camera_to_world is not None:
        t = np.asarray(observation.camera_to_world, dtype=np.float64)
        pos_w = tuple(float(x) for x in t[:3, :3] @ pos + t[:3, 3])
        rot_w = (t[:3, :3] @ rot).tolist()
    width = min(c.check.span + g.margin, g.max_opening)
    contacts = [tuple(float(x) for x in pos + t * rot[:, 0]) for t in (c.check.part_lo, c.check.part_hi)]
    notes = [f"{c.approach.strategy} approach {np.round(rot[:, 2], 3).tolist()} (camera frame); "
             f"{c.check.span * 100:.1f} cm between the fingers"] + [f"not feasible: {f}" for f in terms["failures"]]
    return GraspPose(node_id=node_id, label=label, pixel=(float(pixel[0]), float(pixel[1])),
                     position_camera_m=tuple(float(x) for x in pos), rotation_camera=rot.tolist(),
                     yaw_deg=round(image_angle(*(tip - pixel)), 3), width_m=float(width),
                     part_width_m=float(c.check.part_hi - c.check.part_lo), feasible=c.passes,
                     position_world_m=pos_w, rotation_world=rot_w, finger_contacts_camera_m=contacts,
                     strategy=c.approach.strategy, score=round(c.score, 4), score_terms=terms, notes=notes)
