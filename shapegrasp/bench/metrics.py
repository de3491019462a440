"""Benchmark metrics: score one run against the simulator's ground truth, then aggregate.

Per item (``score_run``): every graph node gets the ground-truth part covering most of
its object pixels (``Observation.ground_truth.part_ids``); its label is right when it
names that part (the synonyms tables, ``objects/data/synonyms.yaml`` and the test split's).

Part Selection is judged where the fingers close: the two planned finger contacts of the
grasp (``GraspPose.finger_contacts_camera_m``), projected into the image, must both lie on
pixels of accepted parts (:func:`contact_parts`). Without a planned grasp (``planner=none``)
the reasoner's top node counts by the part covering most of its pixels; that node-majority
figure is kept for every item as ``part_selection_node``.

Lift Success is strict: at the end of the hold the object rose at least the executor's
``success_rise_m`` (5 cm) and is pinched between the thumb and a finger, and the pads of
both sides press on an accepted part and no pad on an avoided part. The lenient figure
(lifted, the hand still touching, and some finger touched an accepted part at some moment)
is ``lift_success_lenient``.

Aggregates (``aggregate``): Part Identification over all labelled nodes and over the
nodes on target (accepted) parts, micro-averaged over nodes; Part Selection and Lift
Success over items, a failed item (an error) counting as a failure; median times.
"""
from __future__ import annotations

import re
from types import SimpleNamespace
from functools import lru_cache
from typing import Any

import cv2
import numpy as np
from shapegrasp.errors import InputError


@lru_cache(maxsize=None)
def _synonyms() -> dict[str, Any]:
    from shapegrasp.objects.taskset import part_synonyms

    return part_synonyms()


def _norm(text: str) -> str:
    text = re.sub(r"\(.*?\)", " ", text.lower())
    text = re.sub(r"[^a-z0-9 ]+", " ", text.replace("_", " ").replace("-", " "))
    return " ".join(w for w in text.split() if w not in ("the", "a", "an"))


def accepted_labels(gt_part: str, category: str = "") -> set[str]:
    """All labels that count as naming ``gt_part`` on an object of ``category``."""
    syn = _synonyms()
    names = {_norm(gt_part)}
    names.update(_norm(s) for s in (syn.get("global") or {}).get(gt_part, []))
    cat = (syn.get("categories") or {}).get(category) or {}
    names.update(_norm(s) for s in cat.get(gt_part, []))
    return names


def _candidates(label: str) -> list[str]:
    text = _norm(label)
    if " of " in f" {text} ":
        text = text.split(" of ")[0].strip() or text
    words = text.split()
    out = [" ".join(words[i:]) for i in range(len(words))]
    out += [c[:-1] for c in out if c.endswith("s")]
    return out


def label_matches(label: str | None, gt_part: str | None, category: str = "") -> bool:
    """True when a node's label names its ground-truth part (see module docstring)."""
    if not label or not gt_part:
        return False
    ok = accepted_labels(gt_part, category)
    return any(c in ok for c in _candidates(label))


def node_ground_truth(polygon_px: list[tuple[float, float]] | list[list[float]], part_ids: np.ndarray,
                      part_names: dict[int, str]) -> tuple[str | None, float]:
    """The ground-truth part covering most of a node's object pixels, and that share (0..1).

    Parts with the same name (a mug handle made of three boxes) count together. Returns
    (None, 0.0) when the polygon covers no object pixel.
    """
    h, w = part_ids.shape
    canvas = np.zeros((h, w), np.uint8)
    poly = np.round(np.asarray(polygon_px, dtype=np.float64)).astype(np.int32).reshape(-1, 1, 2)
    if len(poly) >= 3:
        cv2.fillPoly(canvas, [poly], 1)
    else:
        for u, v in poly.reshape(-1, 2):
            if 0 <= u < w and 0 <= v < h:
                canvas[v, u] = 1
    ids = part_ids[canvas.astype(bool)]
    ids = ids[ids > 0]
    if ids.size == 0:
        return None, 0.0
    counts: dict[str, int] = {}
    for pid, n in zip(*np.unique(ids, return_counts=True)):
        name = part_names.get(int(pid), f"part{int(pid)}")
        counts[name] = counts.get(name, 0) + int(n)
    best = max(counts, key=lambda k: counts[k])
    return best, counts[best] / float(ids.size)


CONTACT_INSET = 0.7  # judge a contact at this fraction of the way out from the grasp centre
CONTACT_RADIUS_PX = 2  # ... by the object pixels within this radius of it


def contact_parts(grasp: Any, observation: Any, part_ids: np.ndarray, part_names: dict[int, str]
                  ) -> list[str | None]:
    """The ground-truth part under each planned finger contact of ``grasp``.

    Each contact is taken ``CONTACT_INSET`` of the way from the grasp centre towards it (a
    pad closes on the part's side, whose outline pixel may lie just off the part) and judged
    by the part most object pixels within ``CONTACT_RADIUS_PX`` of it belong to (None when no
    object pixel is that close)."""
    contacts = np.asarray(getattr(grasp, "finger_contacts_camera_m", []) or [], dtype=np.float64)
    if contacts.size == 0:
        return []
    centre = np.asarray(grasp.position_camera_m, dtype=np.float64)
    pts = centre + CONTACT_INSET * (contacts.reshape(-1, 3) - centre)
    uv = observation.intrinsics.project(pts)
    h, w = part_ids.shape
    r = CONTACT_RADIUS_PX
    out: list[str | None] = []
    for u, v in uv:
        if not (np.isfinite(u) and np.isfinite(v)):
            out.append(None)
            continue
        u0, v0 = int(round(u)), int(round(v))
        win = part_ids[max(v0 - r, 0):min(v0 + r + 1, h), max(u0 - r, 0):min(u0 + r + 1, w)]
        ids = win[win > 0]
        if ids.size == 0:
            out.append(None)
            continue
        counts: dict[str, int] = {}
        for pid, n in zip(*np.unique(ids, return_counts=True)):
            name = part_names.get(int(pid), f"part{int(pid)}")
            counts[name] = counts.get(name, 0) + int(n)
        out.append(max(counts, key=lambda k: counts[k]))
    return out


def strict_lift(execution: Any, accepted_parts: list[str], avoid_parts: list[str], rise_m: float = 0.05
                ) -> tuple[bool, str]:
    """(strict lift success, why not) from an execution outcome (see the module docstring)."""
    if not execution.attempted:
        return False, "not attempted"
    if execution.lift_height_m < rise_m:
        return False, f"rose {execution.lift_height_m * 100:.1f} cm (< {rise_m * 100:.0f} cm)"
    pads = execution.pad_parts or {}
    thumb = set(pads.get("thumb") or [])
    fingers = set(pads.get("finger_1") or []) | set(pads.get("finger_2") or [])
    if not (thumb and fingers):
        return False, "not pinched between the thumb and a finger at the end of the hold"
    touched = thumb | fingers
    if touched & set(avoid_parts):
        return False, f"the pads press on an avoided part ({', '.join(sorted(touched & set(avoid_parts)))})"
    if not (thumb & set(accepted_parts) and fingers & set(accepted_parts)):
        return False, f"the pads press on {', '.join(sorted(touched))}, not an accepted part on both sides"
    return True, ""


def score_run(artifacts: dict[str, Any], *, accepted_parts: list[str], avoid_parts: list[str],
              category: str) -> dict[str, Any]:
    """Score one finished run from its artifacts (see module docstring)."""
    obs = artifacts.get("observation")
    gt = getattr(obs, "ground_truth", None)
    if gt is None:
        raise InputError("the observation has no ground-truth part labels: the benchmark needs a "
                         "scene that knows them (scene=sim)")
    part_ids = np.asarray(gt.part_ids)
    names = {int(k): str(v) for k, v in gt.part_names.items()}
    graph, reasoning = artifacts.get("graph"), artifacts.get("reasoning")
    grasp, execution = artifacts.get("grasp"), artifacts.get("execution")
    labels = dict(getattr(reasoning, "labels", {}) or {})
    nodes = []
    for node in getattr(graph, "nodes", []) or []:
        part, share = node_ground_truth(node.polygon_px, part_ids, names)
        label = labels.get(node.id, node.label)
        nodes.append({"id": node.id, "label": label, "gt_part": part, "gt_share": round(share, 3),
                      "area_px": round(float(node.area_px), 1),
                      "label_correct": label_matches(label, part, category) if label else None})
    by_id = {n["id"]: n for n in nodes}
    top_id = reasoning.top_id if reasoning is not None and reasoning.ranking else None
    selected_id = grasp.node_id if grasp is not None else top_id
    sel = by_id.get(selected_id or "", {})
    top = by_id.get(top_id or "", {})
    selection = judge_selection(grasp, obs, part_ids, names, sel.get("gt_part"), accepted_parts, avoid_parts)
    record: dict[str, Any] = {
        "nodes": nodes,
        "labels_available": any(n["label"] for n in nodes),
        "selected": {"id": selected_id, "label": sel.get("label"), "gt_part": sel.get("gt_part"),
                     "contact_parts": selection["contact_parts"]},
        "reasoner_top": {"id": top_id, "gt_part": top.get("gt_part")},
        "part_selection": selection["correct"],
        "selection_by": selection["by"],
        "part_selection_node": sel.get("gt_part") in accepted_parts,
        "reasoner_top_correct": top.get("gt_part") in accepted_parts,
        "selected_avoided_part": selection["avoided"],
        "task_not_placed": any(str(n).lower().startswith("task not placed:")
                               for n in getattr(reasoning, "notes", []) or []),
        "lift": None,
        "lift_success": None,
        "lift_success_lenient": None,
    }
    if execution is not None and getattr(execution, "executor", "none") != "none":
        tries = [SimpleNamespace(**a) for a in execution.attempts] or [execution]
        first = tries[0]
        touched = list(first.touched_parts)
        ok, why = strict_lift(first, accepted_parts, avoid_parts)
        record["lift"] = {"attempted": first.attempted, "success": first.success,
                          "touched_parts": touched, "reason": first.reason,
                          "lift_height_m": first.lift_height_m, "pad_parts": dict(first.pad_parts),
                          "pinched": first.pinched, "strict_failure": why,
                          "touched_avoid": sorted(set(touched) & set(avoid_parts)),
                          "attempts": len(tries),
                          # what the episode says happened (jaco_sim's details; the attempt's own in a retry list)
                          "cause": getattr(first, "cause", None) or (getattr(first, "details", None) or {}).get("cause"),
                          "neighbours_moved_m": getattr(first, "neighbours_moved_m", None)
                          or (getattr(first, "details", None) or {}).get("neighbours_moved_m"),
                          "n_tried": len(getattr(execution, "tried", None) or [])}
        record["lift_success"] = ok
        record["lift_success_lenient"] = bool(first.success and set(touched) & set(accepted_parts))
        record["lift_success_within_2"] = any(strict_lift(t, accepted_parts, avoid_parts)[0] for t in tries[:2])
    return record


def judge_selection(grasp: Any, observation: Any, part_ids: np.ndarray, names: dict[int, str],
                    node_part: str | None, accepted_parts: list[str], avoid_parts: list[str]) -> dict[str, Any]:
    """Whether a grasp (or, without one, a node's majority part) is on an accepted part."""
    parts = contact_parts(grasp, observation, part_ids, names) if grasp is not None else []
    if parts:
        return {"correct": all(p in accepted_parts for p in parts), "by": "finger_contacts",
                "contact_parts": parts, "avoided": any(p in avoid_parts for p in parts)}
    return {"correct": node_part in accepted_parts, "by": "node_majority", "contact_parts": [],
            "avoided": node_part in avoid_parts}
