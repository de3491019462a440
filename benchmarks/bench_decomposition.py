"""Time mask -> parts for the 2D and 3D decomposers on a 1280x800 frame, cache off.

The frames are synthetic, ray-cast into a depth image with 1 mm noise: a hammer-like T (a
28 cm handle 2.5 cm tall, a 12 cm head 4 cm tall) on a table tilted 25 degrees towards a
camera 65 cm away; a screwdriver (12 cm handle 3 cm tall, 13 cm shaft 8 mm thick), where
the search needs several thresholds; a convex block (15 x 8 x 5 cm), also with the table
tilted 55 degrees (an oblique view); a hollow mug (9.5 cm, open top, C-shaped handle) at 25
and 45 degrees. Prints the median seconds per step (meshing, CoACD, projection) over the
runs and the speed-up over the official ShapeGrasp code (22 s 2D, 89 s 3D).

    .venv/bin/python benchmarks/bench_decomposition.py [--runs 5] [--scene mug]
"""
from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from shapegrasp.artifacts import CameraIntrinsics, ObjectMask, ObjectPoints, Observation
from shapegrasp.plugin import PluginContext
from shapegrasp.registry import registry
from shapegrasp.shapes.ray_solids import box_interval, cylinder_interval

OFFICIAL_S = {"2d": 22.0, "3d": 89.0}


# Primitives in table metres: ("box", x0, x1, y0, y1, top[, bottom]) or ("cup", cx, cy, radius, wall,
# height, floor): an open cylindrical cup (its inside is hollow down to a floor `floor` thick).
HAMMER = (("box", -0.16, 0.12, -0.0125, 0.0125, 0.025), ("box", 0.10, 0.14, -0.06, 0.06, 0.04))
SCREWDRIVER = (("box", -0.12, 0.0, -0.015, 0.015, 0.03), ("box", 0.0, 0.13, -0.004, 0.004, 0.008))
BLOCK = (("box", -0.075, 0.075, -0.04, 0.04, 0.05),)  # convex: no search needed
MUG = (("cup", -0.01, 0.0, 0.042, 0.005, 0.095, 0.008),  # a hollow mug with a C-shaped handle
       ("box", 0.03, 0.07, -0.006, 0.006, 0.085, 0.07), ("box", 0.03, 0.07, -0.006, 0.006, 0.03, 0.015),
       ("box", 0.058, 0.07, -0.006, 0.006, 0.085, 0.015))
# scene -> (primitives, table tilt towards the camera in degrees; 90 - tilt is the camera's elevation)
SCENES = {"hammer": (HAMMER, 25.0), "screwdriver": (SCREWDRIVER, 25.0), "block": (BLOCK, 25.0),
          "block_oblique": (BLOCK, 55.0), "mug": (MUG, 25.0), "mug_oblique": (MUG, 45.0)}






def _hit(o, d, prim):
    """Ray parameter of the first surface of one primitive (inf where the ray misses it)."""
    if prim[0] == "box":
        x0, x1, y0, y1, top = prim[1:6]
        bottom = prim[6] if len(prim) > 6 else 0.0
        t0, t1 = box_interval(o, d, np.array([x0, y0, bottom]), np.array([x1, y1, top]))
        return np.where((t1 >= t0) & (t0 > 0), t0, np.inf)
    _, cx, cy, r, wall, hh, floor = prim
    a0, a1 = cylinder_interval(o, d, cx, cy, r, 0.0, hh)
    b0, b1 = cylinder_interval(o, d, cx, cy, r - wall, floor, hh + 1.0)  # the cavity, open at the top
    outer = (a1 >= a0) & (a0 > 0)
    in_cavity = (b1 >= b0) & (a0 >= b0) & (a0 <= b1)
    t = np.where(in_cavity, np.where(b1 < a1, b1, np.inf), a0)
    return np.where(outer, t, np.inf)


def scene_frame(scene: str = "hammer", w: int = 1280, h: int = 800, noise_m: float = 0.001, seed: int = 0):
    """Ray-cast one of SCENES standing on a table tilted towards a camera 65 cm away;
    returns (obs, mask, points) with the true support plane."""
    prims, tilt_deg = SCENES[scene]
    intr = CameraIntrinsics(fx=0.9 * w, fy=0.9 * w, cx=(w - 1) / 2, cy=(h - 1) / 2)
    t = np.radians(tilt_deg)
    n = np.array([0.0, -np.sin(t), -np.cos(t)])  # table normal, towards the camera
    p0 = np.array([0.0, 0.0, 0.65])  # a table point on the optical axis
    e1 = np.array([1.0, 0.0, 0.0])
    e2 = np.cross(n, e1)
    u, v = np.meshgrid(np.arange(w), np.arange(h))
    d = np.stack([(u - intr.cx) / intr.fx, (v - intr.cy) / intr.fy, np.ones_like(u, float)], -1)
    dl = np.stack([d @ e1, d @ e2, d @ n], -1)  # ray directions in the table frame
    ol = np.broadcast_to(np.array([-p0 @ e1, -p0 @ e2, -p0 @ n]), dl.shape)
    depth = np.full((h, w), (p0 @ n) / (d @ n), dtype=np.float64)  # t of the table hit (z = t)
    hit_obj = np.zeros((h, w), bool)
    for prim in prims:
        tp = _hit(ol, dl, prim)
        hit = tp < depth
        depth[hit] = tp[hit]
        hit_obj |= hit
    rng = np.random.default_rng(seed)
    depth = (depth + rng.normal(0, noise_m, depth.shape)).astype(np.float32)
    vv, uu = np.nonzero(hit_obj)
    pts = intr.deproject(uu, vv, depth[vv, uu])
    rgb = np.full((h, w, 3), 180, np.uint8)
    rgb[hit_obj] = (120, 70, 30)
    obs = Observation(rgb=rgb, depth=depth, intrinsics=intr, in_points=[(int(uu[0]), int(vv[0]))],
                      object_name=scene, task="hand over")
    n_mask = int(hit_obj.sum())
    op = ObjectPoints(points=pts, pixels=np.stack([uu, vv], 1).astype(np.int32), depth_confidence=1.0,
                      n_mask_pixels=n_mask, n_invalid=0, n_outliers=0,
                      support_plane=[*n.tolist(), float(-n @ p0)])
    return obs, ObjectMask(mask=hit_obj, method="synthetic"), op


def _match(parts, ref_parts) -> list[float]:
    from shapely.geometry import Polygon

    out = []
    for p in parts:
        a = Polygon(p.polygon_px)
        out.append(round(max((a.intersection(Polygon(r.polygon_px)).area / a.union(Polygon(r.polygon_px)).area
                              for r in ref_parts), default=0.0), 3))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--reference", action="store_true",
                    help="also run once with CoACD's library defaults (slower) and compare the parts")
    ap.add_argument("--scene", choices=sorted(SCENES), action="append",
                    help="which synthetic object (repeatable; default: all)")
    args = ap.parse_args()
    for scene in args.scene or sorted(SCENES):
        obs, mask, op = scene_frame(scene)
        print(f"{scene}: frame {obs.width}x{obs.height}, mask {mask.area_px} px, {op.n_points} points")
        bench(obs, mask, op, args)


def bench(obs, mask, op, args) -> None:
    tmp = Path(tempfile.mkdtemp(prefix="bench_decomp_"))
    ctx = PluginContext(run_dir=tmp, cache_dir=tmp, write_pictures=False)
    for src, name in (("2d", "coacd_2d"), ("3d", "coacd_3d")):
        stage = registry("decomposer").build({"plugin": name, "cache": False}, ctx, slot=f"decomposer_{src}")
        kw = {"observation": obs, "mask": mask}
        if src == "3d":
            kw["object_points"] = op
        rows: dict[str, list[float]] = {"mesh_s": [], "coacd_s": [], "projection_s": [], "total_s": []}
        for _ in range(args.runs):
            t0 = time.perf_counter()
            result = stage.run(**kw)
            rows["total_s"].append(time.perf_counter() - t0)
            for k in ("mesh_s", "coacd_s", "projection_s"):
                rows[k].append(stage.last_timings[k])
        med = {k: statistics.median(v) for k, v in rows.items()}
        trials = ", ".join(f"{t.gamma:g}:{t.n_meaningful}/{t.n_parts}" if t.gamma is not None else t.note
                           for t in result.trials)
        gamma = "no CoACD run" if result.gamma is None else f"gamma {result.gamma:g}"
        print(f"{src}: {result.n_parts} parts at {gamma} (trials gamma:meaningful/all {trials})")
        print(f"    median over {args.runs} runs: mesh {med['mesh_s']:.3f} s, CoACD {med['coacd_s']:.3f} s, "
              f"projection {med['projection_s']:.3f} s, total {med['total_s']:.3f} s; "
              f"official {OFFICIAL_S[src]:.0f} s -> {OFFICIAL_S[src] / med['total_s']:.0f}x faster")
        print("    part areas (px):", [round(p.area_px) for p in result.parts])
        if args.reference:
            ref_node = {"plugin": name, "cache": False, "preprocess_mode": "auto", "preprocess_resolution": 50,
                        "resolution": 2000, "mcts_iterations": 150, "mcts_max_depth": 3, "mcts_nodes": 20}
            t0 = time.perf_counter()
            ref = registry("decomposer").build(ref_node, ctx, slot=f"decomposer_{src}").run(**kw)
            dt = time.perf_counter() - t0
            print(f"    CoACD library defaults: {ref.n_parts} parts at gamma {ref.gamma} in {dt:.3f} s; "
                  f"best IoU of each part with a reference part: {_match(result.parts, ref.parts)}")


if __name__ == "__main__":
    main()
