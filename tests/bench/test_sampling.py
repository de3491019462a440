"""``--sample N`` spreads the items over the categories (deterministic for a seed), ``--first N``
keeps its meaning, the report says which was used, and the console line never prints 'None'."""
from __future__ import annotations

import pytest

from shapegrasp.bench import runner as runner_mod
from shapegrasp.bench.aggregate import aggregate
from shapegrasp.bench.cli import bench_settings, console_line, parse_args
from shapegrasp.bench.items import select_items, split_items
from shapegrasp.bench.report import render_report
from shapegrasp.bench.results_store import ResultsLog
from shapegrasp.bench.runner import run_variants
from shapegrasp.bench.sampling import object_category
from shapegrasp.bench.suites import Variant, suite_variants
from shapegrasp.bench.summary import build_metrics
from shapegrasp.errors import InputError


def _cats(items):
    return [object_category(it.object_id) for it in items]


def test_first_takes_one_category_and_sample_spreads_over_them():
    first = select_items("all", 6, "dev")
    assert len(set(_cats(first))) == 1  # the first six are all mugs
    sample = select_items("all", split="dev", sample=6)
    assert len(sample) == 6 and len(set(_cats(sample))) == 6
    n_cats = len(set(_cats(split_items("dev"))))
    spread = select_items("all", split="dev", sample=n_cats)
    assert len(set(_cats(spread))) == n_cats  # one item of every category
    twice = select_items("all", split="dev", sample=2 * n_cats)
    assert all(_cats(twice).count(c) == 2 for c in set(_cats(twice)))
    # the second item of a category is another task of it where it has one
    n_tasks = {}
    for it in split_items("dev"):
        n_tasks.setdefault(object_category(it.object_id), set()).add(it.group)
    for cat in set(_cats(twice)):
        picked = {it.group for it in twice if object_category(it.object_id) == cat}
        assert len(picked) == min(2, len(n_tasks[cat]))
    paper = select_items("all", split="paper", sample=8)
    assert len(set(_cats(paper))) == 8


def test_sample_is_deterministic_for_a_seed_and_in_split_order():
    a = [it.item_id for it in select_items("all", split="dev", sample=8, seed=0)]
    assert a == [it.item_id for it in select_items("all", split="dev", sample=8, seed=0)]
    assert a != [it.item_id for it in select_items("all", split="dev", sample=8, seed=1)]
    order = {it.item_id: it.index for it in split_items("dev")}
    assert [order[i] for i in a] == sorted(order[i] for i in a)
    everything = select_items("all", split="dev", sample=10_000)
    assert [it.item_id for it in everything] == [it.item_id for it in split_items("dev")]


def test_sample_applies_after_the_other_selections():
    mugs = select_items("dev.mug_01.hot_handover,hammer_01", split="dev", sample=2,
                        phrasings="first", camera="oblique")
    assert len(mugs) == 2 and {object_category(it.object_id) for it in mugs} == {"mug", "hammer"}
    assert all(it.item_id.endswith("@oblique") and it.phrasing == 0 for it in mugs)
    with pytest.raises(InputError, match="--sample must be at least 1"):
        select_items("all", split="dev", sample=0)
    with pytest.raises(InputError, match="not both"):
        select_items("all", 3, "dev", sample=3)


def test_the_command_line_takes_first_or_sample_not_both(tmp_path, capsys):
    settings = bench_settings(parse_args(["--split", "dev", "--sample", "4", "--seed", "3", "--out", str(tmp_path)]))
    assert (settings.sample, settings.first, settings.seed) == (4, None, 3)
    with pytest.raises(SystemExit):
        parse_args(["--first", "2", "--sample", "2"])
    assert "not allowed with argument" in capsys.readouterr().err


def test_the_runner_runs_the_sampled_items(tmp_path, monkeypatch):
    calls = []

    def fake_run_item(item, variant, settings, session):
        calls.append(item.item_id)
        return {"variant": variant.name, "item_id": item.item_id, "status": "ok", "variant_overrides": [],
                "user_overrides": [], "seed": settings.seed, "executor_enabled": False}

    monkeypatch.setattr(runner_mod, "run_item", fake_run_item)
    settings = bench_settings(parse_args(["--split", "dev", "--sample", "5", "--out", str(tmp_path)]))
    run_variants([Variant("main")], settings, progress=False)
    assert calls == [it.item_id for it in select_items("all", split="dev", sample=5)]


def _rec(item, category, ok=True, **kw):
    rec = {"variant": "main", "item_id": item, "split": "dev", "status": "ok", "category": category,
           "group": item.split("#")[0], "tags": ["use"], "accepted_parts": ["handle"], "part_selection": ok,
           "nodes": [], "labels_available": False, "executor_enabled": False, "lift": None,
           "selected": {"gt_part": "handle", "contact_parts": ["handle", "handle"]},
           "timings_s": {"scene": 0.5, "reasoner": 0.1, "total": 0.6}, "backend": "offline",
           "components": {"llm": {"plugin": "offline", "title": "offline rule-based reasoner (no LLM)"}}}
    rec.update(kw)
    return rec


def test_console_line_says_what_was_not_run_instead_of_none():
    m = aggregate([_rec("dev.mug_01.a#0", "mug"), _rec("dev.hammer_01.b#0", "hammer", False)])
    line = console_line("dev", m)
    assert "None" not in line
    assert line == ("dev main: part selection 0.5, part id: n/a (no labelled node), lift: not run (no --executor), "
                    "0 errors, median 0.6 s/item")
    failed = aggregate([{"variant": "main", "item_id": "x", "status": "error", "error": "boom"}])
    assert "None" not in console_line("dev", failed) and "no item finished" in console_line("dev", failed)
    lifted = aggregate([_rec("dev.mug_01.a#0", "mug", executor_enabled=True, lift={"success": True},
                             lift_success=True, lift_success_lenient=True)])
    assert "lift 1.0 (strict), 1.0 (lenient)" in console_line("dev", lifted)


def test_the_report_says_which_selection_and_what_the_times_contain(tmp_path):
    log = ResultsLog(tmp_path / "results.jsonl")
    log.append(_rec("dev.mug_01.a#0", "mug"))
    settings = {"split": "dev", "test_log": None, "sample": 6, "seed": 2, "tasks": "all"}
    report = render_report(build_metrics(log, suite_variants("headline"), {}, settings))
    assert "- items: 6 of all items, sampled round-robin over categories (`--sample`, seed 2)" in report
    assert ("What each time contains: per item: scene render + part reasoning (sum of stage times), no LLM call "
            "(offline rule-based reasoner)") in report
    first = render_report(build_metrics(log, suite_variants("headline"), {}, {"split": "dev", "first": 5}))
    assert "the first 5 of all items (`--first`: in split order" in first
