"""report.html beside report.md: one row per item with its pictures, filters by split, category,
tag and outcome, and the headline figures with the baselines beside them (the cells of report.md)."""
from __future__ import annotations

from html.parser import HTMLParser
from pathlib import Path

from shapegrasp.bench.html_report import NO_PICTURE, outcome_tokens
from shapegrasp.bench.results_store import ResultsLog
from shapegrasp.bench.suites import suite_variants
from shapegrasp.bench.summary import write_outputs

COMP = {"llm": {"plugin": "offline", "title": "offline rule-based reasoner (no LLM)", "knowledge_sha256": "c" * 64}}


def _rec(item: str, category: str, tags: list[str], ok: bool = True, variant: str = "main", **kw) -> dict:
    """A record with the fields a real run writes (runner.run_item + metrics.score_run)."""
    rec = {"variant": variant, "item_id": item, "index": 0, "split": "dev", "group": item.split("#")[0],
           "phrasing": int(item.split("#")[1]), "tags": tags, "camera": "top-down",
           "object_id": f"{category}_01", "category": category, "object": category,
           "task": f"use the {category}", "attributes": [], "accepted_parts": ["handle"], "avoid_parts": ["blade"],
           "variant_overrides": [], "user_overrides": [], "seed": 0, "executor_enabled": False,
           "nodes": [{"id": "rect0", "gt_part": "handle", "label_correct": True}], "labels_available": True,
           "selected": {"id": "rect0", "label": "handle", "gt_part": "handle" if ok else "blade",
                        "contact_parts": ["handle", "handle"] if ok else ["blade", "blade"]},
           "part_selection": ok, "lift": None, "lift_success": None, "lift_success_lenient": None,
           "baselines": {"largest": {"part_selection": False}, "random": {"part_selection": 0.25},
                         "oracle": {"part_selection": True}},
           "decomposition": {"source": "2d", "gamma": 0.05, "n_parts": 2, "reason": "2d"},
           "timings_s": {"scene": 0.4, "segmenter": 0.01, "reasoner": 0.02, "planner": 0.03, "total": 0.46},
           "backend": "offline", "llm_stats": {"calls": 4}, "components": COMP, "status": "ok", "wall_s": 0.6}
    rec.update(kw)
    return rec


class _Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.rows: list[dict] = []
        self.selects: dict[str, list[str]] = {}
        self.tags: list[str] = []
        self.srcs: list[str] = []
        self.tables: list[list[list[str]]] = []
        self._select: str | None = None
        self._cell: list[str] | None = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "tr" and a.get("class") == "item":
            self.rows.append(a)
        elif tag == "select":
            self._select = a["id"]
            self.selects[a["id"]] = []
        elif tag == "option" and self._select:
            self.selects[self._select].append(a["value"])
        elif tag == "input" and a.get("class") == "tag":
            self.tags.append(a["value"])
        elif tag in ("img",):
            self.srcs.append(a["src"])
        elif tag == "table":
            self.tables.append([])
        elif tag == "tr" and self.tables:
            self.tables[-1].append([])
        elif tag in ("td", "th"):
            self._cell = []

    def handle_endtag(self, tag):
        if tag == "select":
            self._select = None
        elif tag in ("td", "th") and self._cell is not None and self.tables and self.tables[-1]:
            self.tables[-1][-1].append("".join(self._cell).strip())
            self._cell = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell.append(data)


def _run(tmp_path: Path, pictures: bool = True) -> tuple[str, str, _Page]:
    log = ResultsLog(tmp_path / "results.jsonl")
    recs = [_rec("dev.mug_01.hot_handover#0", "mug", ["handover", "non_grip"]),
            _rec("dev.mug_01.hot_handover#1", "mug", ["handover", "non_grip"], ok=False),
            _rec("dev.hammer_01.nail#0", "hammer", ["use", "grip"]),
            _rec("dev.knife_01.cut#0", "knife", ["use"], status="error", error="CoACD failed",
                 error_type="DecompositionError"),
            _rec("dev.mug_01.hot_handover#0", "mug", ["handover", "non_grip"], ok=False, variant="heuristic_no_obj")]
    for r in recs:
        log.append(r)
    if pictures:  # as --pictures writes them: runs/<variant>/<item id, '#' -> '_'>/overlay.png
        for r in recs[:3]:
            d = tmp_path / "runs" / r["variant"] / r["item_id"].replace("#", "_")
            d.mkdir(parents=True)
            (d / "overlay.png").write_bytes(b"\x89PNG\r\n\x1a\n")
    write_outputs(tmp_path, log, suite_variants("headline"), {},
                  {"split": "dev", "camera": "top-down", "suite": "headline", "seed": 0, "sample": 5,
                   "tasks": "all", "test_log": None, "executor": False})
    page = _Page()
    html = (tmp_path / "report.html").read_text(encoding="utf-8")
    page.feed(html)
    return html, (tmp_path / "report.md").read_text(encoding="utf-8"), page


def test_one_row_per_item_with_filters_by_split_category_tag_and_outcome(tmp_path):
    html, _, page = _run(tmp_path)
    assert len(page.rows) == 5
    assert [r["data-category"] for r in page.rows if r["data-variant"] == "main"] == ["mug", "mug", "hammer", "knife"]
    assert page.rows[0]["data-tags"] == "handover non_grip" and page.rows[0]["data-split"] == "dev"
    assert page.rows[1]["data-outcome"] == "sel-miss lift-none"
    assert "error" in page.rows[3]["data-outcome"].split()
    assert page.selects["f-split"] == ["", "dev"]
    assert page.selects["f-category"] == ["", "hammer", "knife", "mug"]
    assert page.selects["f-variant"] == ["", "main", "heuristic_no_obj"]
    assert page.selects["f-outcome"] == ["", "sel-ok", "sel-miss", "lift-ok", "lift-fail", "lift-none", "error"]
    assert page.tags == ["grip", "handover", "non_grip", "use"]
    assert "function applyFilters" in html and "<script src" not in html  # inline, no framework
    assert "5 of all items, sampled round-robin over categories" in html


def test_thumbnails_link_pictures_inside_the_output_folder(tmp_path):
    html, _, page = _run(tmp_path)
    assert page.srcs == ["runs/main/dev.mug_01.hot_handover_0/overlay.png",
                         "runs/main/dev.mug_01.hot_handover_1/overlay.png", "runs/main/dev.hammer_01.nail_0/overlay.png"]
    assert all((tmp_path / s).is_file() for s in page.srcs)
    assert html.count(NO_PICTURE) == 2  # the knife (failed) and the name-withheld run have none
    (tmp_path / "bare").mkdir()
    html2, _, page2 = _run(tmp_path / "bare", pictures=False)
    assert page2.srcs == [] and html2.count(NO_PICTURE) == 5 + 1  # every row, and the note above them


def test_the_headline_figures_are_the_cells_report_md_prints(tmp_path):
    html, md, page = _run(tmp_path)
    headline = next(t for t in page.tables if t and t[0][:2] == ["Method", "Part Sel."])
    for row in headline[1:]:
        assert "| " + " | ".join(row) + " |" in md
    titles = [row[0] for row in headline[1:]]
    assert titles[0].startswith("ShapeGrasp") and "object name withheld" in titles
    assert "random node (expected)" in titles and "largest node" in titles
    assert "Margin over the best baseline (Part Selection): +0.25" in html
    assert "no LLM call (offline rule-based reasoner)" in html
    assert "GraspGPT (paper baseline)" not in md  # no empty rows


def test_outcome_tokens_of_an_executed_item():
    rec = _rec("dev.mug_01.a#0", "mug", [], executor_enabled=True, lift={"success": False},
               lift_success=False, lift_success_lenient=False)
    assert outcome_tokens(rec) == ["sel-ok", "lift-fail"]
    assert outcome_tokens({**rec, "lift_success": True}) == ["sel-ok", "lift-ok"]
