"""The result log survives interruptions; the runner resumes; the report renders."""
from __future__ import annotations

import json

import pytest

from shapegrasp.bench import runner as runner_mod
from shapegrasp.bench.report import render_report
from shapegrasp.bench.results_store import ResultsLog
from shapegrasp.bench.items import merge_overrides, select_items
from shapegrasp.bench.runner import run_variants
from shapegrasp.bench.settings import BenchSettings
from shapegrasp.bench.suites import Variant, suite_variants, threshold_variants
from shapegrasp.bench.summary import build_metrics, write_outputs
from shapegrasp.errors import InputError, MissingDependencyError
from shapegrasp.objects import load_tasks, task_id


def _record(variant: str, item: str, **kw) -> dict:
    base = {"variant": variant, "item_id": item, "status": "ok", "category": "hammer",
            "object_id": "hammer_01", "accepted_parts": ["handle"], "part_selection": True,
            "reasoner_top_correct": True, "labels_available": True,
            "nodes": [{"id": "n0", "gt_part": "handle", "label_correct": True}],
            "lift": None, "lift_success": None, "timings_s": {"scene": 0.5, "total": 0.5},
            "decomposition": {"source": "2d", "n_parts": 3}, "backend": "offline",
            "variant_overrides": [], "user_overrides": [], "seed": 0, "executor_enabled": False}
    base.update(kw)
    return base


def test_truncated_last_line_is_dropped_and_the_rest_kept(tmp_path):
    path = tmp_path / "results.jsonl"
    log = ResultsLog(path)
    log.append(_record("main", "a"))
    log.append(_record("main", "b"))
    whole = path.read_bytes()
    path.write_bytes(whole + b'{"variant": "main", "item_id": "c", "sta')  # killed mid-write
    log2 = ResultsLog(path)
    assert log2.repaired_bytes > 0
    assert set(k[1] for k in log2.records) == {"a", "b"}
    assert path.read_bytes() == whole  # repaired on disk
    log2.append(_record("main", "c"))
    assert [json.loads(line)["item_id"] for line in path.read_text().splitlines()] == ["a", "b", "c"]


def test_complete_last_record_without_newline_is_kept(tmp_path):
    path = tmp_path / "results.jsonl"
    path.write_text(json.dumps(_record("main", "a")) + "\n" + json.dumps(_record("main", "b")))
    log = ResultsLog(path)
    assert len(log) == 2 and log.repaired_bytes == 0
    log.append(_record("main", "c"))
    assert len(ResultsLog(path)) == 3


def test_garbage_in_the_middle_stops_reading_there(tmp_path):
    path = tmp_path / "results.jsonl"
    path.write_text(json.dumps(_record("main", "a")) + "\nnot json\n" + json.dumps(_record("main", "b")) + "\n")
    log = ResultsLog(path)
    assert list(k[1] for k in log.records) == ["a"]


def test_select_items():
    tasks = load_tasks()
    assert len(select_items("all")) == 49
    assert [it.index for it in select_items("all", 3)] == [0, 1, 2]
    assert [it.index for it in select_items("7,2")] == [2, 7]
    assert [it.object_id for it in select_items("hammer_01")] == ["hammer_01", "hammer_01"]
    (five,) = select_items(task_id(5, tasks[5]))
    assert (five.index, five.task, five.item_id) == (5, tasks[5], task_id(5, tasks[5]))
    with pytest.raises(InputError, match="no item 'toaster_01'"):
        select_items("toaster_01")


def test_merge_overrides_later_groups_win():
    merged = merge_overrides(["scene=sim", "executor=none", "task='a'"], ["llm=starling", "executor=jaco_sim"],
                             ["llm=gpt4"])
    assert merged == ["scene=sim", "task='a'", "executor=jaco_sim", "llm=gpt4"]


def test_runner_resumes_after_an_interruption(tmp_path, monkeypatch):
    """Items already in results.jsonl are not run again; a truncated record is."""
    calls: list[str] = []

    def fake_run_item(item, variant, settings, session):  # stands in for the whole pipeline
        calls.append(item.item_id)
        if item.index == 1:
            return {**_record(variant.name, item.item_id), "status": "error", "error": "boom",
                    "variant_overrides": list(variant.overrides), "user_overrides": settings.overrides}
        return {**_record(variant.name, item.item_id), "variant_overrides": list(variant.overrides),
                "user_overrides": settings.overrides}

    monkeypatch.setattr(runner_mod, "run_item", fake_run_item)
    settings = BenchSettings(out_dir=tmp_path, first=4)
    log, _ = run_variants([Variant("main")], settings, progress=False)
    assert len(calls) == 4 and len(log) == 4
    # an interruption cut the last record in half
    path = tmp_path / "results.jsonl"
    lines = path.read_bytes().splitlines(keepends=True)
    path.write_bytes(b"".join(lines[:3]) + lines[3][:20])
    calls.clear()
    log, _ = run_variants([Variant("main")], settings, progress=False)
    assert calls == [task_id(3, load_tasks()[3])]  # only the lost item
    assert len(log) == 4
    calls.clear()
    run_variants([Variant("main")], BenchSettings(out_dir=tmp_path, first=4, retry_failed=True), progress=False)
    assert calls == [task_id(1, load_tasks()[1])]  # the failed item, on request
    with pytest.raises(InputError, match="other settings"):
        run_variants([Variant("main")], BenchSettings(out_dir=tmp_path, first=4, overrides=["decomp=2d"]),
                     progress=False)


def test_missing_backend_skips_the_variant_without_recording(tmp_path, monkeypatch):
    def fake_run_item(item, variant, settings, session):
        if variant.name == "backend_gpt4":
            raise MissingDependencyError("no OPENAI_API_KEY in the environment")
        return _record(variant.name, item.item_id, variant_overrides=list(variant.overrides))

    monkeypatch.setattr(runner_mod, "run_item", fake_run_item)
    variants = [Variant("main"), Variant("backend_gpt4", ["llm=gpt4"], table="table2")]
    log, unavailable = run_variants(variants, BenchSettings(out_dir=tmp_path, first=3), progress=False)
    assert len(log.for_variant("main")) == 3 and not log.for_variant("backend_gpt4")
    assert "OPENAI_API_KEY" in unavailable["backend_gpt4"]


def test_report_renders_the_tables_with_the_papers_numbers(tmp_path):
    log = ResultsLog(tmp_path / "results.jsonl")
    for i in range(4):
        log.append(_record("main", f"i{i}", part_selection=i < 3))
        log.append(_record("2d_only", f"i{i}", part_selection=i < 2))
    log.append(_record("main", "i4", status="error", error="CoACD failed"))
    for v in threshold_variants():
        for obj in ("sunglasses_01", "screwdriver_01"):
            log.append(_record(v.name, f"{obj}_x", object_id=obj,
                               decomposition={"source": "2d", "n_parts": 3 if obj.startswith("sun") else 1}))
    variants = suite_variants("paper", ["gpt4"])
    metrics = write_outputs(tmp_path, log, variants, {"backend_gpt4": "no OPENAI_API_KEY in the environment"},
                            {"n_items": 5, "seed": 0, "segmenter": "mask", "executor": False, "overrides": []})
    report = (tmp_path / "report.md").read_text()
    assert metrics["variants"]["main"]["metrics"]["part_selection"] == 0.6
    assert "| This configuration (main run) | 0.60 | - |" in report
    assert "| 2D only (`decomp=2d`) | 0.50 | 0.86 |" in report
    assert "3D only (`decomp=3d`) | not run" in report
    assert "ShapeGrasp (GPT-4) | not run: no OPENAI_API_KEY" in report
    assert "ShapeGrasp, main run (`offline`) | 1.00 (1.00) | 0.60 | not run (no executor)" in report
    assert "0.84 (0.90) / 0.92 / 0.82 / 30" in report  # the paper's GPT-4 row beside ours
    assert "CoACD failed" in report
    assert (tmp_path / "threshold.png").stat().st_size > 1000
    series = metrics["threshold"]["2d"]
    assert all(p["success"] for p in series["sunglasses_01"])
    assert not any(p["success"] for p in series["screwdriver_01"])  # one part is a failure
    assert json.loads((tmp_path / "metrics.json").read_text())["paper"]["main"]["part_selection"] == 0.92
    assert "| neither reasoning stage | not run (needs --suite ablation) | 0.43 |" in report
    # rendering is a pure function of the metrics
    assert render_report(build_metrics(log, variants, {"backend_gpt4": "no OPENAI_API_KEY in the environment"},
                                       metrics["settings"])) == report


def test_item_overrides_compose_into_the_sim_scene(tmp_path):
    from shapegrasp.api import compose_config
    from shapegrasp.bench.items import item_overrides

    tasks = load_tasks()
    hot = next(t for t in tasks if t.attributes)
    narrow = next(t for t in tasks if t.gripper_max_width_cm)
    cfg = compose_config(item_overrides(hot, BenchSettings(out_dir=tmp_path, seed=3)))
    assert cfg.scene.plugin == "sim" and cfg.scene.object == hot.object_id and cfg.scene.seed == 3
    assert cfg.task == hot.task and list(cfg.object_attributes) == hot.attributes
    assert cfg.object == "soldering iron" and cfg.executor.plugin == "none" and cfg.segmenter.plugin == "mask"
    cfg = compose_config(item_overrides(narrow, BenchSettings(out_dir=tmp_path, executor=True)))
    assert cfg.robot.gripper_max_width_cm == narrow.gripper_max_width_cm and cfg.robot.tell_llm_gripper_width
    assert cfg.executor.plugin == "jaco_sim"


def test_paper_suite_has_every_table_variant():
    names = [v.name for v in suite_variants("paper", ["gpt4"])]
    for n in ("main", "2d_only", "3d_only", "heuristic_no_obj", "ablation_neither", "ablation_task_only",
              "ablation_part_id_only", "backend_gpt4", "gamma_2d_0.010", "gamma_3d_0.350"):
        assert n in names
    th = [v for v in suite_variants("threshold") if v.name == "gamma_2d_0.150"][0]
    picked = th.select(select_items())
    assert [it.object_id for it in picked] == ["screwdriver_01", "sunglasses_01"]
    assert "decomposer_2d.gamma_floor=0.15" in th.overrides


def test_an_unreachable_llm_server_skips_its_variant(tmp_path, monkeypatch):
    import socket

    from shapegrasp.api import Session
    from shapegrasp.bench.runner import variant_unavailable

    task = select_items()[0]
    settings = BenchSettings(out_dir=tmp_path)
    with socket.socket() as srv:
        srv.bind(("127.0.0.1", 0))
        srv.listen(1)
        port = srv.getsockname()[1]
        up = Variant("backend_starling", ["llm=starling", f"llm.api_base=http://127.0.0.1:{port}/v1"])
        with Session() as session:
            assert variant_unavailable(up, settings, task, session) is None
    with Session() as session:  # a new process: nothing built yet
        why = variant_unavailable(up, settings, task, session)
        assert why is not None and f"http://127.0.0.1:{port}/v1" in why
        assert variant_unavailable(Variant("main"), settings, task, session) is None  # offline: no server
