"""report.html: the benchmark's items to browse, beside report.md (static, no server, no framework).

One row per record of ``results.jsonl`` (item and variant): split and camera, category, tags,
the task, what was grasped, the outcome, the time, and the item's pictures from its run folder
(``overlay.png``; ``lift.gif`` where the executor ran), linked by paths relative to the output
folder. Select boxes and checkboxes (a small inline script) filter the rows by split, variant,
category, tag and outcome. Above the rows, the headline figures with the baselines beside them,
the same cells report.md prints (:func:`.report_headline.headline_tables`).
"""
from __future__ import annotations

from html import escape
from pathlib import Path
from typing import Any, Iterable

from .items import run_subdir, split_key
from .report_headline import HEADLINE_TEXT, headline_tables
from .report_time import time_contents
from .sampling import selection_text

NO_PICTURE = "no picture (run with --pictures)"
# outcome filter: value -> label; a row carries every value that applies to it
OUTCOMES = {"sel-ok": "part selection correct", "sel-miss": "part selection wrong",
            "lift-ok": "lift succeeded (strict)", "lift-fail": "lift failed (strict)",
            "lift-none": "lift not run", "error": "error (item failed)"}

_STYLE = """body{font-family:sans-serif;margin:1em 2em;color:#222}table{border-collapse:collapse;margin:.5em 0}
td,th{border:1px solid #ccc;padding:3px 6px;vertical-align:top;font-size:13px}th{background:#eee}
tr.item td.ok{background:#e5f5e0}tr.item td.bad{background:#fde0dd}.filters label{margin-right:1em}
img{max-width:180px;max-height:140px}.muted{color:#888}"""

_SCRIPT = """
function applyFilters(){
  var sel=function(id){return document.getElementById(id).value;};
  var tags=[].slice.call(document.querySelectorAll('input.tag:checked')).map(function(c){return c.value;});
  var rows=document.querySelectorAll('tr.item'), shown=0;
  for(var i=0;i<rows.length;i++){
    var r=rows[i], d=r.dataset, rt=d.tags?d.tags.split(' '):[];
    var ok=(!sel('f-split')||d.split===sel('f-split'))&&(!sel('f-variant')||d.variant===sel('f-variant'))
      &&(!sel('f-category')||d.category===sel('f-category'))
      &&(!sel('f-outcome')||d.outcome.split(' ').indexOf(sel('f-outcome'))>=0)
      &&(!tags.length||tags.some(function(t){return rt.indexOf(t)>=0;}));
    r.style.display=ok?'':'none'; if(ok){shown++;}
  }
  document.getElementById('n-shown').textContent=shown;
}
document.addEventListener('DOMContentLoaded',function(){
  var inputs=document.querySelectorAll('.filters select, .filters input');
  for(var i=0;i<inputs.length;i++){inputs[i].addEventListener('change',applyFilters);}
  applyFilters();
});
"""


def _e(x: Any) -> str:
    return escape("" if x is None else str(x), quote=True)


def outcome_tokens(rec: dict[str, Any]) -> list[str]:
    """The outcome filter's values that apply to a record (see :data:`OUTCOMES`)."""
    if rec.get("status") != "ok":
        return ["error", "sel-miss", "lift-fail" if rec.get("executor_enabled") else "lift-none"]
    out = ["sel-ok" if rec.get("part_selection") else "sel-miss"]
    if rec.get("lift") is None and not rec.get("executor_enabled"):
        out.append("lift-none")
    else:
        out.append("lift-ok" if rec.get("lift_success") else "lift-fail")
    return out


def pictures(rec: dict[str, Any], out_dir: Path) -> dict[str, str]:
    """The record's pictures that exist, by name, as paths relative to ``out_dir``."""
    sub = run_subdir(str(rec.get("variant")), str(rec.get("item_id")))
    return {name: f"{sub}/{name}" for name in ("overlay.png", "lift.gif", "scene3d.png", "result.json")
            if (out_dir / sub / name).is_file()}


def _thumbs(rec: dict[str, Any], pics: dict[str, str]) -> str:
    cells = []
    for name in ("overlay.png", "lift.gif"):
        if name in pics:
            cells.append(f'<a href="{_e(pics[name])}"><img src="{_e(pics[name])}" alt="{_e(name)}" '
                         f'loading="lazy"></a>')
    if "overlay.png" not in pics:
        cells.append(f'<span class="muted">{NO_PICTURE}</span>')
    elif rec.get("executor_enabled") and "lift.gif" not in pics:
        cells.append('<span class="muted">no lift GIF</span>')
    links = [f'<a href="{_e(pics[n])}">{_e(n)}</a>' for n in ("scene3d.png", "result.json") if n in pics]
    return " ".join(cells) + (("<br>" + " ".join(links)) if links else "")


def _grasp(rec: dict[str, Any]) -> str:
    if rec.get("status") != "ok":
        return f'<span class="muted">{_e(rec.get("error_type"))}</span>: {_e(rec.get("error"))}'
    sel = rec.get("selected") or {}
    contacts = ", ".join(str(p) for p in sel.get("contact_parts") or []) or "-"
    return (f"node {_e(sel.get('id'))} labelled {_e(sel.get('label'))}, on {_e(sel.get('gt_part'))}; "
            f"fingers on {_e(contacts)}<br><span class=\"muted\">accepted {_e(', '.join(rec.get('accepted_parts') or []))}"
            f"; avoid {_e(', '.join(rec.get('avoid_parts') or []) or '-')}</span>")


def _result_cells(rec: dict[str, Any]) -> str:
    if rec.get("status") != "ok":
        return '<td class="bad">error</td><td>-</td>'
    sel = '<td class="ok">correct</td>' if rec.get("part_selection") else '<td class="bad">wrong</td>'
    if rec.get("lift") is None and not rec.get("executor_enabled"):
        return sel + '<td class="muted">not run (no --executor)</td>'
    strict, lenient = bool(rec.get("lift_success")), bool(rec.get("lift_success_lenient"))
    why = (rec.get("lift") or {}).get("strict_failure") or (rec.get("lift") or {}).get("cause")
    text = "lifted (strict)" if strict else ("lenient only" if lenient else "failed")
    return sel + f'<td class="{"ok" if strict else "bad"}">{_e(text)}{f"<br>{_e(why)}" if why and not strict else ""}</td>'


def item_row(rec: dict[str, Any], out_dir: Path) -> str:
    key = split_key(str(rec.get("split", "paper")), str(rec.get("camera") or "top-down"))
    tags = [str(t) for t in rec.get("tags") or []]
    dec = rec.get("decomposition") or {}
    total = (rec.get("timings_s") or {}).get("total")
    attrs = {"split": key, "variant": rec.get("variant"), "category": rec.get("category"),
             "tags": " ".join(tags), "outcome": " ".join(outcome_tokens(rec))}
    data = " ".join(f'data-{k}="{_e(v)}"' for k, v in attrs.items())
    cells = [f"<td><code>{_e(rec.get('item_id'))}</code><br>{_e(rec.get('variant'))}</td>",
             f"<td>{_e(key)}</td>", f"<td>{_e(rec.get('category'))}<br>{_e(rec.get('object_id'))}</td>",
             f"<td>{_e(', '.join(tags) or '-')}</td>", f"<td>{_e(rec.get('task'))}</td>",
             f"<td>{_grasp(rec)}</td>", _result_cells(rec),
             f"<td>{_e(dec.get('source') or '-')}, {_e(dec.get('n_parts') if dec.get('n_parts') is not None else '-')} parts</td>",
             f"<td>{f'{total:.2f}' if isinstance(total, (int, float)) else '-'}</td>",
             f"<td>{_thumbs(rec, pictures(rec, out_dir))}</td>"]
    return f'<tr class="item" {data}>' + "".join(cells) + "</tr>"


def _table(header: list[str], rows: Iterable[list[str]]) -> str:
    head = "".join(f"<th>{_e(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{_e(c)}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def headline_html(metrics: dict[str, Any]) -> str:
    """The headline figures, the baselines beside each: the cells report.md prints."""
    out = [f"<h2>Headline: the pipeline beside its baselines</h2><p>{_e(HEADLINE_TEXT)}</p>"]
    for t in headline_tables(metrics):
        out.append(f"<h3>{_e(t['title'])}: {_e(t['n'])} runs</h3><p><b>Margin over the best baseline "
                   f"(Part Selection): {_e(t['margin'])}</b> (ShapeGrasp {_e(t['ours'])} vs "
                   f"{_e(t['best_name'])} {_e(t['best'])}).</p>" + _table(t["header"], t["rows"]))
        for what in ("category", "tag"):
            b = t[f"per_{what}"]
            if b:
                out.append(f"<details><summary>Per {what}</summary>{_table(b['header'], b['rows'])}</details>")
    return "".join(out)


def _select(fid: str, label: str, values: Iterable[str], labels: dict[str, str] | None = None,
            default: str = "") -> str:
    opts = ['<option value="">all</option>'] + [
        f'<option value="{_e(v)}"{" selected" if v == default else ""}>{_e((labels or {}).get(v, v))}</option>'
        for v in values]
    return f'<label>{_e(label)} <select id="{fid}">{"".join(opts)}</select></label>'


def render_html(records: list[dict[str, Any]], metrics: dict[str, Any], out_dir: Path) -> str:
    """The page's text (``out_dir``: where the run folders are, for the pictures' links)."""
    s = metrics.get("settings") or {}
    recs = [r for r in records if not str(r.get("variant", "")).startswith("gamma_")]

    def uniq(key: str) -> list[str]:
        return sorted({str(v) for r in recs for v in (r.get("tags") or [] if key == "tags" else [r.get(key)])
                       if v is not None})

    splits = sorted({split_key(str(r.get("split", "paper")), str(r.get("camera") or "top-down")) for r in recs})
    variants = list(dict.fromkeys(str(r.get("variant")) for r in recs))
    run_main = (((metrics.get("splits") or {}).get(split_key(s.get("split", "paper"), s.get("camera", "top-down")))
                 or {}).get("variants") or {}).get("main")
    any_pics = any(pictures(r, out_dir).get("overlay.png") for r in recs)
    filters = [_select("f-split", "split", splits), _select("f-variant", "variant", variants,
                                                            default="main" if "main" in variants else ""),
               _select("f-category", "category", uniq("category")), _select("f-outcome", "outcome", OUTCOMES, OUTCOMES)]
    tag_boxes = "".join(f'<label><input type="checkbox" class="tag" value="{_e(t)}"> {_e(t)}</label>'
                        for t in uniq("tags"))
    header = ["Item / variant", "Split", "Category / object", "Tags", "Task", "Grasp", "Part Sel.", "Lift",
              "Decomposition", "Time (s)", "Pictures"]
    rows = "".join(item_row(r, out_dir) for r in recs)
    return "\n".join([
        "<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
        "<title>ShapeGrasp benchmark report</title>", f"<style>{_STYLE}</style>", f"<script>{_SCRIPT}</script>",
        "</head><body>", "<h1>ShapeGrasp benchmark (simulation)</h1>",
        f"<p>Last run: split <code>{_e(s.get('split', 'paper'))}</code>, camera <code>{_e(s.get('camera', 'top-down'))}"
        f"</code>, suite <code>{_e(s.get('suite'))}</code>, seed {_e(s.get('seed'))}, executor "
        f"{'jaco_sim (lift attempted)' if s.get('executor') else 'off'}; items: {_e(selection_text(s))}.</p>",
        f"<p>Time: {_e(time_contents(run_main) if run_main else 'n/a')}. Tables, time and protocol: "
        f'<a href="report.md">report.md</a>; figures: <a href="metrics.json">metrics.json</a>.</p>',
        headline_html(metrics), "<h2>Items</h2>",
        "" if any_pics else f'<p class="muted">{NO_PICTURE}</p>',
        f'<div class="filters">{"".join(filters)}</div>',
        f'<div class="filters">tags (any of): {tag_boxes or "<span class=muted>none</span>"}</div>',
        f'<p><span id="n-shown">{len(recs)}</span> of {len(recs)} rows shown</p>',
        _table_head(header) + rows + "</table>", "</body></html>", ""])


def _table_head(header: list[str]) -> str:
    return '<table id="items"><tr>' + "".join(f"<th>{_e(h)}</th>" for h in header) + "</tr>"


def write_html(out_dir: Path, records: list[dict[str, Any]], metrics: dict[str, Any]) -> Path:
    path = Path(out_dir) / "report.html"
    path.write_text(render_html(records, metrics, Path(out_dir)), encoding="utf-8")
    return path
