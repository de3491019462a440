"""Trivial baselines, scored on the same items, the same graph nodes and the same planner.

A baseline ranks the item's graph nodes by a rule that ignores the task (and the object's
name); the configured planner then plans the grasp on that ranking exactly as it does on the
reasoner's (falling back to the next node when one is too wide), and the grasp is judged
where its fingers close, as the pipeline's is. So a baseline differs from the pipeline only
in who ranked the nodes.

- ``random``: the expected Part Selection of a uniformly random first node (each node first
  in turn, the others after it by size), averaged.
- ``largest``: the node with the largest image area.
- ``most_elongated``: the node with the highest aspect ratio.
- ``nearest_centroid``: the node whose centroid is nearest the object mask's centroid.

With the executor on, the deterministic baselines' grasps are also tried by the simulated
arm (strict and lenient Lift Success); an identical grasp (same scene, same node) is tried
once per process and reused across the phrasings of a task.

``oracle`` is not a baseline but a labelled upper bound for diagnosis ("oracle (accepted
part)"): it ranks the nodes by the item's ground truth (:func:`rank_oracle`: nodes on an
accepted part first, those on an avoided part last), so with the same planner and executor
it measures perception + planning + execution when the choice of part is right. It is never
a default of the pipeline, never one of its rows, and never the "best baseline".
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np

from shapegrasp.artifacts import PartReasoning, ShapeGraph

from .metrics import judge_selection, node_ground_truth, strict_lift

Ranker = Callable[[ShapeGraph, Any], list[str]]


def _by(graph: ShapeGraph, key: Callable[[Any], float]) -> list[str]:
    order = {n.id: i for i, n in enumerate(graph.nodes)}
    return [n.id for n in sorted(graph.nodes, key=lambda n: (key(n), order[n.id]))]


def rank_largest(graph: ShapeGraph, mask: Any) -> list[str]:
    return _by(graph, lambda n: -float(n.area_px))


def rank_most_elongated(graph: ShapeGraph, mask: Any) -> list[str]:
    return _by(graph, lambda n: -float(n.aspect_ratio))


def rank_nearest_centroid(graph: ShapeGraph, mask: Any) -> list[str]:
    v, u = np.nonzero(np.asarray(mask.mask))
    c = np.array([u.mean(), v.mean()]) if len(u) else np.zeros(2)
    return _by(graph, lambda n: float(np.hypot(*(np.asarray(n.centroid_px) - c))))


def rank_oracle(graph: ShapeGraph, part_ids: np.ndarray, names: dict[int, str], accepted: list[str],
                avoid: list[str]) -> list[str]:
    """The nodes by the item's ground truth: those whose majority part is accepted first (the
    larger share of their pixels on it first, then the larger), then the others, then those on
    an avoided part; ties keep graph order. Uses the simulator's labels: an upper bound only."""
    def key(n: Any) -> tuple:
        part, share = node_ground_truth(n.polygon_px, part_ids, names)
        tier = 0 if part in accepted else 2 if part in avoid else 1
        return tier, -share, -float(n.area_px)

    return _by(graph, key)


RANKERS: dict[str, Ranker] = {"largest": rank_largest, "most_elongated": rank_most_elongated,
                              "nearest_centroid": rank_nearest_centroid}
ORACLE = "oracle"
_LIFT_CACHE: dict[tuple, Any] = {}


def score_baselines(artifacts: dict[str, Any], cfg: Any, accepted: list[str], avoid: list[str]
                    ) -> dict[str, dict[str, Any]]:
    """Each baseline's Part Selection (and Lift Success with the executor) on this item."""
    graph, obs, mask = artifacts.get("graph"), artifacts.get("observation"), artifacts.get("mask")
    gt = getattr(obs, "ground_truth", None)
    if graph is None or not graph.nodes or gt is None:
        return {}
    part_ids = np.asarray(gt.part_ids)
    names = {int(k): str(v) for k, v in gt.part_names.items()}
    planner = _stage(cfg, "planner")
    executor = _stage(cfg, "executor") if "simulation" in artifacts else None

    def judge(ranking: list[str]) -> tuple[bool, Any, str]:
        grasp = _plan(planner, artifacts, graph, ranking) if planner is not None else None
        node_id = grasp.node_id if grasp is not None else ranking[0]
        node_part, _ = node_ground_truth(graph.node(node_id).polygon_px, part_ids, names)
        verdict = judge_selection(grasp, obs, part_ids, names, node_part, accepted, avoid)
        return bool(verdict["correct"]), grasp, node_id

    out: dict[str, dict[str, Any]] = {}
    rankings = {name: ranker(graph, mask) for name, ranker in RANKERS.items()}
    rankings[ORACLE] = rank_oracle(graph, part_ids, names, accepted, avoid)
    for name, ranking in rankings.items():
        ok, grasp, node_id = judge(ranking)
        entry: dict[str, Any] = {"part_selection": ok, "node": node_id}
        if executor is not None and grasp is not None:
            entry.update(_lift(executor, artifacts, grasp, node_id, accepted, avoid))
        out[name] = entry
    by_size = rank_largest(graph, mask)
    firsts = [judge([n] + [m for m in by_size if m != n])[0] for n in graph.node_ids]
    out["random"] = {"part_selection": round(sum(firsts) / len(firsts), 4), "n_nodes": len(firsts)}
    return out


def _stage(cfg: Any, slot: str) -> Any:
    """The configured stage of ``slot`` (None when it is switched off), built as a run builds it."""
    from shapegrasp.api import make_context
    from shapegrasp.registry import registry

    node = cfg.get(slot)
    if node is None or str(node.get("plugin", "none")) == "none":
        return None
    return registry(str(cfg.pipeline[slot])).build(node, make_context(cfg, _scratch_dir(), write_pictures=False),
                                                   slot=slot)


def _scratch_dir() -> Any:
    import tempfile
    from pathlib import Path

    return Path(tempfile.gettempdir()) / "shapegrasp-baselines"


def _plan(planner: Any, artifacts: dict[str, Any], graph: ShapeGraph, ranking: list[str]) -> Any:
    reasoning = PartReasoning(labels={n: "" for n in ranking}, scores={n: float(len(ranking) - i)
                                                                       for i, n in enumerate(ranking)},
                              ranking=ranking, backend="baseline")
    inputs = {**artifacts, "reasoning": reasoning, "graph": graph}
    try:
        return planner.run(**{k: inputs.get(k) for k in planner.inputs})
    except Exception:  # noqa: BLE001 - a node the planner cannot grasp: the baseline fails there
        return None


def _lift(executor: Any, artifacts: dict[str, Any], grasp: Any, node_id: str, accepted: list[str],
          avoid: list[str]) -> dict[str, Any]:
    sim = artifacts["simulation"]
    key = (sim.object_spec.object_id, sim.seed, tuple(sim.object_pose), node_id,
           tuple(np.round(grasp.position_camera_m, 5)))
    if key not in _LIFT_CACHE:
        if len(_LIFT_CACHE) > 512:
            _LIFT_CACHE.clear()
        inputs = {**artifacts, "grasp": grasp}
        try:
            _LIFT_CACHE[key] = executor.run(**{k: inputs.get(k) for k in executor.inputs})
        except Exception:  # noqa: BLE001
            _LIFT_CACHE[key] = None
    outcome = _LIFT_CACHE[key]
    if outcome is None:
        return {"lift_success": False, "lift_success_lenient": False}
    ok, _ = strict_lift(outcome, accepted, avoid)
    lenient = bool(outcome.success and set(outcome.touched_parts) & set(accepted))
    return {"lift_success": ok, "lift_success_lenient": lenient}
