"""Real RGB-D frames against hand annotations: per object the mask's IoU, its leak onto the
other annotated objects, the part count, whether the grasp lands on the accepted part region,
and the seconds per stage; then the medians.

Frames: the five RealSense frames of ``--frames`` (default ``../shared/data/uoc_demo``,
annotations in ``benchmarks/real_frames/uoc_demo.json``) and the knife frame the repo ships
(``benchmarks/real_frames/shapegrasp_knife.json``, against the authors' SAM mask). Each object
runs the whole default pipeline (``scene=rgbd``, the object's in-points, its task or "pick
up") unless ``--segment-only``. The machine's load is printed first: times scale with it.

    .venv/bin/python benchmarks/bench_real_frames.py --frames ../shared/data/uoc_demo
    .venv/bin/python benchmarks/bench_real_frames.py --segment-only [--only 000006] [segmenter.x=y ...]
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")

from omegaconf import open_dict  # noqa: E402

from shapegrasp.api import Session  # noqa: E402
from shapegrasp.errors import ShapeGraspError  # noqa: E402
from shapegrasp.perception.annotated_frames import AnnotatedFrame, iou, leak, load_annotations  # noqa: E402

ANNOTATIONS = ROOT / "benchmarks" / "real_frames"


def _values(fr: AnnotatedFrame, obj) -> dict:
    v = {"scene.rgb": str(fr.rgb), "scene.depth": str(fr.depth), "scene.camera": str(fr.camera),
         "scene.in_points": [list(p) for p in obj.in_points], "object": obj.category,
         "task": obj.task or "pick up"}
    if fr.confidence is not None:
        v["scene.confidence"] = str(fr.confidence)
    return v


def run_object(session: Session, overrides: list[str], fr: AnnotatedFrame, obj, segment_only: bool,
               run_dir: Path) -> dict:
    row = {"frame": fr.name, "object": obj.id, "task": obj.task, "part": obj.part}
    extra = ["scene=rgbd", *overrides]
    t0 = time.perf_counter()
    try:
        cfg = session.request_config(_values(fr, obj), extra)
        if segment_only:
            with open_dict(cfg):
                for slot in list(cfg.pipeline):
                    if slot not in ("scene", "segmenter"):
                        del cfg.pipeline[slot]
        out = session.run(cfg, run_dir / f"{fr.name}_{obj.id}", write_pictures=False)
    except ShapeGraspError as exc:
        row.update(error=str(exc).splitlines()[0], total_s=round(time.perf_counter() - t0, 3))
        return row
    mask = out.artifacts["mask"].mask
    row.update(iou=round(iou(mask, obj.mask), 3), leak=round(leak(mask, fr.others(obj)), 3),
               mask_px=int(mask.sum()), truth_px=int(obj.mask.sum()), stages_s=dict(out.timings_s),
               total_s=round(sum(out.timings_s.values()), 3))
    graph = out.artifacts.get("graph")
    if graph is not None:
        row["parts"] = len(graph.nodes)
    grasp = out.artifacts.get("grasp")
    if grasp is not None and obj.accepted is not None:
        u, v = (int(round(c)) for c in grasp.pixel)
        h, w = obj.accepted.shape
        row["on_part"] = bool(0 <= v < h and 0 <= u < w and obj.accepted[v, u])
        row["on_object"] = bool(0 <= v < h and 0 <= u < w and obj.mask[v, u])
    return row


def _fmt(row: dict) -> str:
    if "error" in row:
        return f"{row['frame']:>7} {row['object']:<15} ERROR {row['error'][:110]}"
    seg = row["stages_s"].get("segmenter", float("nan"))
    part = {True: "yes", False: "no"}.get(row.get("on_part"), "-")
    return (f"{row['frame']:>7} {row['object']:<15} {row['iou']:5.3f} {row['leak']:5.3f} {row['mask_px']:6d} "
            f"{row['truth_px']:6d} {row.get('parts', '-'):>5} {part:>7} {seg:6.2f} {row['total_s']:6.2f}")


def summary(rows: list[dict]) -> list[str]:
    ok = [r for r in rows if "error" not in r]
    lines = [f"objects {len(rows)}, errors {len(rows) - len(ok)}"]
    if ok:
        ious = [r["iou"] for r in ok]
        ious_all = ious + [0.0] * (len(rows) - len(ok))
        lines.append(f"median IoU {statistics.median(ious_all):.3f} (errors as 0; {statistics.median(ious):.3f} "
                     f"over the masks made), mean {statistics.mean(ious_all):.3f}")
        lines.append(f"IoU >= 0.9: {sum(i >= 0.9 for i in ious)}/{len(rows)}; leak > 5 %: "
                     f"{sum(r['leak'] > 0.05 for r in ok)}/{len(ok)}; median leak {statistics.median(r['leak'] for r in ok):.3f}")
        tasks = [r for r in rows if r.get("task")]
        on = [r for r in tasks if r.get("on_part")]
        if any("on_part" in r for r in tasks):
            lines.append(f"grasp on the accepted part: {len(on)}/{len(tasks)} part tasks")
        stages = sorted({s for r in ok for s in r["stages_s"]})
        lines.append("median s per stage: " + ", ".join(
            f"{s} {statistics.median(r['stages_s'][s] for r in ok if s in r['stages_s']):.3f}" for s in stages))
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", default=str(ROOT.parent / "shared" / "data" / "uoc_demo"),
                    help="folder of the uoc_demo frames (000004..000008-color/-depth.png)")
    ap.add_argument("--no-knife", action="store_true", help="leave out the knife frame")
    ap.add_argument("--segment-only", action="store_true", help="run only scene + segmenter")
    ap.add_argument("--only", action="append", help="frame name or frame:object (repeatable)")
    ap.add_argument("--json", help="write the rows to this file")
    ap.add_argument("overrides", nargs="*", help="config overrides for every run, e.g. segmenter=sam")
    args = ap.parse_args()
    if not Path(args.frames).is_dir():
        sys.exit(f"error: frames folder {args.frames} does not exist (the uoc_demo frames live in "
                 f"../shared/data/uoc_demo)")
    frames = load_annotations(ANNOTATIONS / "uoc_demo.json", args.frames)
    if not args.no_knife:
        frames += load_annotations(ANNOTATIONS / "shapegrasp_knife.json")
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cpus; overrides {args.overrides or '-'}")
    print(f"{'frame':>7} {'object':<15} {'IoU':>5} {'leak':>5} {'px':>6} {'truth':>6} {'parts':>5} "
          f"{'on part':>7} {'seg s':>6} {'all s':>6}")
    rows = []
    with Session() as session, tempfile.TemporaryDirectory() as tmp:
        for fr in frames:
            for obj in fr.objects:
                if args.only and fr.name not in args.only and f"{fr.name}:{obj.id}" not in args.only:
                    continue
                row = run_object(session, args.overrides, fr, obj, args.segment_only, Path(tmp))
                rows.append(row)
                print(_fmt(row), flush=True)
    for line in summary(rows):
        print(line)
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
