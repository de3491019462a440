"""The oracle row: an upper bound that ranks the graph's nodes by the item's accepted parts, scored
like a baseline, shown labelled in the report and never counted as the best baseline."""
from __future__ import annotations

import cv2
import numpy as np
from omegaconf import OmegaConf
from support.graph_factory import graph, part

from shapegrasp.artifacts import CameraIntrinsics, ObjectMask, Observation
from shapegrasp.artifacts.observation import GroundTruthParts
from shapegrasp.bench.baselines import rank_largest, rank_oracle, score_baselines
from shapegrasp.bench.report import render_report
from shapegrasp.bench.results_store import ResultsLog
from shapegrasp.bench.suites import suite_variants
from shapegrasp.bench.summary import build_metrics

NAMES = {1: "handle", 2: "blade", 3: "bolster"}


def _knife():
    """A knife-like graph on a 10 px/cm image: a big blade, a small handle, a bolster between them,
    with the simulator's part labels rasterised from the nodes' outlines."""
    g = graph([part("rect0", "rectangle", (30, 20), 16, 4, 0, "silver"),  # blade: the largest
               part("rect1", "rectangle", (10, 20), 10, 2, 0, "black"),  # handle
               part("rect2", "rectangle", (20.5, 20), 1, 2.5, 0, "gray")],  # bolster
              [("rect0", "rect2", 2.0), ("rect2", "rect1", 2.0)])
    ids = np.zeros((400, 500), np.int32)
    for node, pid in zip(g.nodes, (2, 1, 3)):
        cv2.fillPoly(ids, [np.round(np.asarray(node.polygon_px)).astype(np.int32)], pid)
    return g, ids


def test_the_oracle_ranks_accepted_parts_first_and_avoided_parts_last():
    g, ids = _knife()
    assert rank_oracle(g, ids, NAMES, ["handle"], ["blade"]) == ["rect1", "rect2", "rect0"]
    assert rank_oracle(g, ids, NAMES, ["blade"], ["handle"]) == ["rect0", "rect2", "rect1"]
    assert rank_largest(g, None)[0] == "rect0"  # the task-blind rule picks the blade


def test_score_baselines_adds_the_oracle_beside_the_baselines():
    g, ids = _knife()
    obs = Observation(rgb=np.zeros((400, 500, 3), np.uint8), depth=np.full((400, 500), 0.6, np.float32),
                      intrinsics=CameraIntrinsics(fx=500, fy=500, cx=250, cy=200), in_points=[(100, 200)],
                      object_name="knife", task="hand over",
                      ground_truth=GroundTruthParts(part_ids=ids, part_names=NAMES))
    artifacts = {"graph": g, "observation": obs, "mask": ObjectMask(mask=ids > 0, method="test")}
    cfg = OmegaConf.create({"planner": {"plugin": "none"}})
    out = score_baselines(artifacts, cfg, ["handle"], ["blade"])
    assert out["oracle"] == {"part_selection": True, "node": "rect1"}
    assert out["largest"]["part_selection"] is False


def _rec(k: int, ok: bool) -> dict:
    return {"variant": "main", "item_id": f"dev.knife_01.hand#{k}", "split": "dev", "status": "ok",
            "category": "knife", "group": "dev.knife_01.hand", "tags": ["grip"], "accepted_parts": ["handle"],
            "part_selection": ok, "nodes": [], "labels_available": False,
            "selected": {"gt_part": "handle", "contact_parts": ["handle", "handle"]},
            "components": {"llm": {"plugin": "offline", "knowledge_sha256": "c" * 64}}, "timings_s": {"total": 0.1},
            "baselines": {"largest": {"part_selection": False}, "random": {"part_selection": 0.25},
                          "oracle": {"part_selection": True}}}


def test_the_report_shows_the_oracle_labelled_and_never_as_the_best_baseline(tmp_path):
    log = ResultsLog(tmp_path / "results.jsonl")
    for k, ok in enumerate([True, False, False, True]):
        log.append(_rec(k, ok))
    report = render_report(build_metrics(log, suite_variants("headline"), {}, {"split": "dev", "test_log": None}))
    # the margin is over the best task-blind baseline (random, 0.25), not over the oracle (1.00)
    assert "**Margin over the best baseline (Part Selection): +0.25** (ShapeGrasp 0.50 vs random node (expected) 0.25)" \
        in report
    assert "| oracle (accepted part; upper bound, not a baseline) | 1.00 |" in report
    rows = [line for line in report.splitlines() if line.startswith("| ")]
    assert not any(line.startswith("| ShapeGrasp") and "oracle" in line for line in rows)
