"""Time the geometry half of the pipeline, mask -> shape graph, per stage, per scene and image size.

Stages: pointcloud (masked_depth), decomposer_2d (coacd_2d), decomposer_3d (coacd_3d),
selector (heuristic), graph (shape_graph), each with its default parameters and the CoACD
cache off, on the synthetic frames of bench_decomposition.py: a hammer-like T, a
screwdriver, a convex block (top-down-ish and oblique), a hollow mug with a handle (top-
down-ish and at 45 degrees). Prints the median seconds per stage over the runs, then the
geometry time per scene: 2D = decomposer_2d (mask -> parts), 3D = decomposer_3d (points
-> parts), 3D + pc = the point cloud stage plus decomposer_3d (depth -> parts), and the
part counts of both branches. The machine's load is printed first: figures scale with it.

    .venv/bin/python benchmarks/bench_pipeline.py [--runs 3] [--scene mug ...] [--size 1280x800 ...]
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_decomposition import SCENES, scene_frame  # noqa: E402

from shapegrasp.plugin import PluginContext  # noqa: E402
from shapegrasp.registry import registry  # noqa: E402

STAGES = (("pointcloud", "pointcloud", "masked_depth", {}),
          ("decomposer_2d", "decomposer", "coacd_2d", {"cache": False}),
          ("decomposer_3d", "decomposer", "coacd_3d", {"cache": False}),
          ("selector", "selector", "heuristic", {}),
          ("graph", "graph", "shape_graph", {}))
SIZES = ("640x480", "1280x800")


def build_stages(ctx: PluginContext) -> dict:
    out = {}
    for slot, kind, name, params in STAGES:
        out[slot] = registry(kind).build({"plugin": name, **params}, ctx, slot=slot)
    return out


def run_once(stages: dict, obs, mask) -> tuple[dict[str, float], tuple]:
    """One pass mask -> graph; returns the seconds per stage and the artifacts."""
    t: dict[str, float] = {}

    def timed(slot, **kw):
        t0 = time.perf_counter()
        out = stages[slot].run(**kw)
        t[slot] = time.perf_counter() - t0
        return out

    points = timed("pointcloud", observation=obs, mask=mask)
    p2 = timed("decomposer_2d", observation=obs, mask=mask)
    p3 = timed("decomposer_3d", observation=obs, mask=mask, object_points=points)
    parts = timed("selector", parts_2d=p2, parts_3d=p3, object_points=points)
    graph = timed("graph", observation=obs, mask=mask, object_points=points, parts=parts)
    t["total"] = sum(t.values())
    return t, (points, p2, p3, parts, graph)


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must be WIDTHxHEIGHT, e.g. 1280x800 (got {text!r})") from None
    if w < 64 or h < 48:
        raise argparse.ArgumentTypeError(f"size {text} is too small (at least 64x48)")
    return w, h


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--scene", choices=sorted(SCENES), action="append",
                    help="which synthetic object (repeatable; default: all)")
    ap.add_argument("--size", type=_size, action="append",
                    help=f"image size WIDTHxHEIGHT (repeatable; default: {' and '.join(SIZES)})")
    args = ap.parse_args()
    sizes = args.size or [_size(s) for s in SIZES]
    scenes = args.scene or sorted(SCENES)
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores; median of {args.runs} runs")
    tmp = Path(tempfile.mkdtemp(prefix="bench_pipeline_"))
    ctx = PluginContext(run_dir=tmp, cache_dir=tmp, write_pictures=False)
    stages = build_stages(ctx)
    slots = [s[0] for s in STAGES] + ["total"]
    summary = []
    for w, h in sizes:
        print(f"\n{w}x{h}\n{'scene':14s}" + "".join(f"{s:>15s}" for s in slots))
        for scene in scenes:
            obs, mask, _ = scene_frame(scene, w, h)
            rows: dict[str, list[float]] = {s: [] for s in slots}
            for _ in range(args.runs):
                t, (points, p2, p3, parts, graph) = run_once(stages, obs, mask)
                for k, v in t.items():
                    rows[k].append(v)
            med = {k: statistics.median(v) for k, v in rows.items()}
            print(f"{scene:14s}" + "".join(f"{med[s]:15.3f}" for s in slots))
            print(f"{'':14s}  mask {mask.area_px} px, {points.n_points} points; 2D {p2.n_parts} parts, "
                  f"3D {p3.n_parts} parts; {parts.source} chosen; graph of {len(graph.nodes)} nodes")
            summary.append((f"{w}x{h}", scene, med, p2.n_parts, p3.n_parts, max(rows["decomposer_3d"])))
    print("\ngeometry per scene (median s): 2D = mask -> parts, 3D = points -> parts, 3D+pc = depth -> parts")
    print(f"{'size':10s}{'scene':15s}{'2D':>8s}{'3D':>8s}{'3D max':>8s}{'3D+pc':>8s}{'2D parts':>10s}{'3D parts':>10s}")
    for size, scene, med, n2, n3, worst in summary:
        print(f"{size:10s}{scene:15s}{med['decomposer_2d']:8.3f}{med['decomposer_3d']:8.3f}{worst:8.3f}"
              f"{med['pointcloud'] + med['decomposer_3d']:8.3f}{n2:10d}{n3:10d}")


if __name__ == "__main__":
    main()
