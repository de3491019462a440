"""result.json: what every artifact reports, which plugins ran, and which node was grasped.

``decomposition.part_node_ids`` names the graph node of each part of the chosen decomposition
(the index its candidates evidence and the graph's notes use). ``reasoner_choice`` is the
reasoner's top-ranked node; ``grasped`` the node the planner
planned the grasp on (a planner may fall back to the next node, e.g. when the first is
wider than the gripper). ``selected`` is the node the run settled on (the grasped node,
or the reasoner's choice when no planner ran) with ``differs_because`` when the two differ.
"""
from __future__ import annotations

from typing import Any

from .artifacts import to_jsonable
from .dag import Pipeline, PipelineRun
from .grasping.poses import grasp_pose_fields


def _plain(node: Any) -> dict[str, Any] | None:
    """A config section (DictConfig or dict) as a plain dict."""
    if node is None:
        return None
    from omegaconf import DictConfig, OmegaConf

    return OmegaConf.to_container(node, resolve=True) if isinstance(node, DictConfig) else dict(node)


def selection(artifacts: dict[str, Any]) -> dict[str, Any]:
    """``reasoner_choice``, ``grasped`` and ``selected`` for result.json (see module docstring)."""
    reasoning, grasp = artifacts.get("reasoning"), artifacts.get("grasp")
    out: dict[str, Any] = {}
    choice = None
    if reasoning is not None and reasoning.ranking:
        top = reasoning.top_id
        choice = {"id": top, "label": reasoning.labels.get(top), "score": reasoning.scores.get(top)}
        out["reasoner_choice"] = choice
    if grasp is None:
        if choice is not None:
            out["selected"] = {**choice, "by": "reasoner (no grasp planned)"}
        return out
    rank = reasoning.ranking.index(grasp.node_id) + 1 if reasoning and grasp.node_id in reasoning.ranking else None
    grasped = {"id": grasp.node_id, "label": grasp.label, "rank": rank,
               "score": reasoning.scores.get(grasp.node_id) if reasoning else None,
               "feasible": grasp.feasible}
    out["grasped"] = grasped
    selected = {**grasped, "by": "planner"}
    if choice is not None and choice["id"] != grasp.node_id:
        passed = [f"{t['node_id']}: {t['reason']}" for t in grasp.tried]
        selected["differs_because"] = (
            f"the planner passed over the reasoner's choice {choice['id']} ({choice['label'] or 'unlabelled'})"
            + (f": {'; '.join(passed)}" if passed else ""))
    out["selected"] = selected
    return out


def assemble_result(pipeline: Pipeline, run: PipelineRun, components: dict[str, Any],
                    frames: Any = None) -> dict[str, Any]:
    """The JSON-ready content of result.json.

    ``frames`` (the config's ``frames`` section: frame ids, ``camera_to_base``) adds
    ``grasp_pose``, the grasp in robot conventions (:mod:`shapegrasp.grasping.poses`).
    """
    result: dict[str, Any] = {}
    for artifact in run.artifacts.values():
        fields = getattr(artifact, "result_fields", None)
        if fields is not None:
            result.update(fields())
    result.update(selection(run.artifacts))
    parts, graph = run.artifacts.get("parts"), run.artifacts.get("graph")
    if parts is not None and graph is not None and isinstance(result.get("decomposition"), dict):
        from .picture_parts import part_node_ids

        # the chosen decomposition's part i is graph node part_node_ids[i] (None: a part the graph skipped)
        result["decomposition"]["part_node_ids"] = part_node_ids(parts.parts, graph)
    result.update(grasp_pose_fields(to_jsonable(result), _plain(frames)))
    result["plugins"] = {slot: st.plugin_name for slot, st in pipeline.stages.items()}
    result["components"] = components
    result["timings_s"] = dict(run.timings_s)
    result["timings_s"]["total"] = round(sum(run.timings_s.values()), 4)
    return to_jsonable(result)
