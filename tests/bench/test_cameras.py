"""`--camera oblique`: the overrides it composes, item ids that let both cameras' records share
one output folder (and resume), the report's side-by-side table and the protocol log's camera."""
from __future__ import annotations

import json

import pytest

from shapegrasp.bench.cli import bench_settings, parse_args
from shapegrasp.bench.items import (
    base_item_id,
    compose_item,
    item_overrides,
    select_items,
)
from shapegrasp.bench.protocol import protocol_status, record_test_run
from shapegrasp.bench.report import render_report
from shapegrasp.bench.results_store import ResultsLog
from shapegrasp.bench.runner import check_same_settings
from shapegrasp.bench.suites import main_variant, suite_variants
from shapegrasp.bench.summary import build_metrics
from shapegrasp.errors import InputError


def test_camera_oblique_composes_the_oblique_scene_with_clutter_and_stereo(tmp_path):
    settings = bench_settings(parse_args(["--split", "dev", "--camera", "oblique", "--out", str(tmp_path)]))
    assert settings.camera == "oblique" and settings.phrasings == "first"
    (item,) = select_items("all", 1, "dev", phrasings=settings.phrasings, camera=settings.camera)
    assert "scene=sim_oblique" in item_overrides(item.task, settings)
    scene = compose_item(item.task, settings, main_variant()).scene
    assert scene.plugin == "sim" and scene.camera_placement == "orbit" and scene.clutter == 2
    assert scene.camera_elevation_deg is None and scene.camera_azimuth_deg is None  # drawn per object
    assert list(scene.camera_elevation_range_deg) == [30.0, 75.0] and scene.depth_model == "stereo"
    top = bench_settings(parse_args(["--split", "dev", "--out", str(tmp_path)]))
    assert top.camera == "top-down" and top.phrasings == "all"
    top_scene = compose_item(item.task, top, main_variant()).scene
    assert top_scene.camera_placement == "overhead" and top_scene.clutter == 0
    both = bench_settings(parse_args(["--split", "dev", "--camera", "oblique", "--phrasings", "all",
                                      "scene.clutter=3", "--out", str(tmp_path)]))
    assert compose_item(item.task, both, main_variant()).scene.clutter == 3  # the user's overrides win


def test_oblique_items_are_the_first_phrasings_with_their_own_ids():
    top = select_items("all", None, "dev")
    obl = select_items("all", None, "dev", phrasings="first", camera="oblique")
    assert len(obl) == len({it.group for it in top}) and all(it.phrasing == 0 for it in obl)
    assert all(it.item_id.endswith("@oblique") and it.camera == "oblique" for it in obl)
    assert {base_item_id(it.item_id) for it in obl} <= {it.item_id for it in top}
    assert not {it.item_id for it in obl} & {it.item_id for it in top}
    assert [it.item_id for it in select_items("dev.mug_01.hot_handover", split="dev", camera="oblique")] == \
        [f"dev.mug_01.hot_handover#{k}@oblique" for k in range(4)]
    with pytest.raises(InputError, match="--camera"):
        select_items("all", 1, "dev", camera="sideways")
    with pytest.raises(InputError, match="--phrasings"):
        select_items("all", 1, "dev", phrasings="some")


def _rec(item_id: str, camera: str, part_sel: bool, lift: bool, *, variant="main", source="2d", total=1.0,
         executor=True, **kw) -> dict:
    base = {"variant": variant, "item_id": item_id, "split": "dev", "camera": camera, "status": "ok",
            "category": "mug", "object_id": "mug_01", "group": item_id.split("#")[0], "tags": ["use"],
            "accepted_parts": ["handle"], "part_selection": part_sel, "nodes": [], "labels_available": False,
            "selected": {"gt_part": "handle", "contact_parts": ["handle", "handle"]},
            "lift": {"success": lift}, "lift_success": lift, "lift_success_lenient": True,
            "executor_enabled": executor, "timings_s": {"total": total},
            "decomposition": {"source": source, "n_parts": 2}, "variant_overrides": [], "user_overrides": [],
            "seed": 0, "components": {"llm": {"plugin": "offline", "knowledge_sha256": "d" * 64}},
            "baselines": {"largest": {"part_selection": False}, "random": {"part_selection": 0.5}}}
    if camera == "oblique":
        base["view"] = {"placement": "orbit", "elevation_deg": 40.0 if part_sel else 70.0, "azimuth_deg": 10.0,
                        "clutter": ["marker_01", "clutter_box_1"]}
    return {**base, **kw}


def test_both_cameras_share_a_folder_and_the_report_sets_them_side_by_side(tmp_path):
    log = ResultsLog(tmp_path / "results.jsonl")
    ids = [it.item_id for it in select_items("all", 4, "dev", phrasings="first")]
    for k, i in enumerate(ids):
        log.append(_rec(i, "top-down", True, k != 3, total=1.0))
    for k, i in enumerate(ids[:3]):  # the oblique run stopped after three items
        log.append(_rec(i + "@oblique", "oblique", k != 0, k == 2, source="3d", total=2.0))
    again = ResultsLog(tmp_path / "results.jsonl")  # reopened: all seven records, none replaced
    assert len(again) == 7 and ("main", ids[0]) in again and ("main", ids[0] + "@oblique") in again
    for camera, done in (("top-down", 4), ("oblique", 3)):  # resume: each camera's own records count
        items = select_items("all", 6, "dev", phrasings="first", camera=camera)
        assert [("main", it.item_id) in again for it in items] == [True] * done + [False] * (6 - done)
    metrics = build_metrics(again, suite_variants("headline"), {}, {"split": "dev", "camera": "oblique",
                                                                  "test_log": None})
    assert metrics["splits"]["dev"]["variants"]["main"]["metrics"]["n_items"] == 4
    assert metrics["splits"]["dev@oblique"]["variants"]["main"]["metrics"]["n_items"] == 3
    side = metrics["cameras"]["dev"]
    assert side["n_common"]["main"] == 3 and side["only"] == {"top-down": 1, "oblique": 0}
    td, ob = side["variants"]["main"]["top-down"], side["variants"]["main"]["oblique"]
    assert (td["part_selection"], ob["part_selection"]) == (1.0, pytest.approx(2 / 3, abs=1e-4))
    assert (td["lift_success"], ob["lift_success"]) == (1.0, pytest.approx(1 / 3, abs=1e-4))
    assert (td["decomposition_3d_share"], ob["decomposition_3d_share"]) == (0.0, 1.0)
    report = render_report(metrics)
    assert "## Top-down vs oblique camera" in report
    assert "### dev split (task set; knowledge and rules may be developed on it): 3 items seen by both " \
           "cameras" in report
    assert "| ShapeGrasp | 1.00 | 0.67 | 1.00 | 0.33 | 1.00 | 1.00 |" in report
    assert "| random node (expected) | 0.50 | 0.50 |" in report and "| largest node | 0.00 | 0.00 |" in report
    assert ("Time per frame (median over the items of the summed stage times, scene render to lift, s): "
            "top-down 1.000, oblique 2.000") in report
    assert "3D decomposition for 0.00 (top-down) and 1.00 (oblique)" in report
    assert "Oblique views: elevation 40.0-70.0 degrees" in report and "2.0 neighbours" in report
    assert "oblique camera (scene=sim_oblique" in report and "camera `oblique`" in report
    assert "Left out (run by one camera only): top-down 1, oblique 0." in report


def test_the_settings_check_looks_at_the_records_of_its_own_camera(tmp_path):
    log = ResultsLog(tmp_path / "results.jsonl")
    log.append(_rec("dev.mug_01.t0#0", "top-down", True, True, executor=False))
    oblique = bench_settings(parse_args(["--split", "dev", "--camera", "oblique", "--executor", "--out", str(tmp_path)]))
    check_same_settings(log, main_variant(), oblique)  # the top-down record ran without the arm: fine
    log.append(_rec("dev.mug_01.t0#0@oblique", "oblique", True, True, executor=False))
    with pytest.raises(InputError, match="other settings"):
        check_same_settings(log, main_variant(), oblique)


def test_the_test_split_log_records_the_camera(tmp_path):
    path = tmp_path / "test_split_log.json"
    top = _rec("test.kettle_01.pour#0", "top-down", True, True, split="test")
    obl = _rec("test.kettle_01.pour#0@oblique", "oblique", True, True, split="test")
    record_test_run(path, [top], today="2026-12-16T10:00:00")
    record_test_run(path, [top, obl], today="2026-12-17T10:00:00")
    entries = json.loads(path.read_text())
    assert [(e["camera"], e["first_run"]) for e in entries] == [("top-down", "2026-12-16T10:00:00"),
                                                               ("oblique", "2026-12-17T10:00:00")]
    (v,) = protocol_status([top, obl], path)["versions"]
    assert v["first_run_on_test"] == "2026-12-16T10:00:00" and not v["seen_before"]
    assert v["first_run_per_camera"] == {"top-down": "2026-12-16T10:00:00", "oblique": "2026-12-17T10:00:00"}


@pytest.mark.slow
@pytest.mark.sim
def test_one_item_seen_by_both_cameras_end_to_end_then_resumed(tmp_path):
    from shapegrasp.bench.runner import run_variants
    from shapegrasp.bench.summary import write_outputs

    args = ["--split", "dev", "--first", "1", "--out", str(tmp_path), "--no-baselines", "scene.width=160",
            "scene.height=120"]
    variants = [main_variant()]
    for camera in ("top-down", "oblique"):
        log, _ = run_variants(variants, bench_settings(parse_args(args + ["--camera", camera])), progress=False)
    recs = {r["camera"]: r for r in log}
    assert set(recs) == {"top-down", "oblique"} and all(r["status"] == "ok" for r in recs.values())
    view = recs["oblique"]["view"]
    assert 30 <= view["elevation_deg"] <= 75 and len(view["clutter"]) == 2 and "view" not in recs["top-down"]
    assert (tmp_path / "runs" / "main" / (recs["oblique"]["item_id"].replace("#", "_"))).is_dir()
    before = (tmp_path / "results.jsonl").read_text()
    for camera in ("top-down", "oblique"):  # resumed: nothing runs again
        run_variants(variants, bench_settings(parse_args(args + ["--camera", camera])), progress=False)
    assert (tmp_path / "results.jsonl").read_text() == before
    metrics = write_outputs(tmp_path, log, variants, {}, {"split": "dev", "camera": "oblique", "test_log": None})
    assert metrics["cameras"]["dev"]["n_common"]["main"] == 1
    assert "## Top-down vs oblique camera" in (tmp_path / "report.md").read_text()
