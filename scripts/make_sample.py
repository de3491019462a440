#!/usr/bin/env python
"""Regenerate the bundled sample frame in shapegrasp/data/sample/ (deterministic).

A 320x240 RGB-D frame, camera ~0.6 m above a table and tilted ~10 degrees, of a hammer:
wooden handle and a taller grey steel head. Depth is a 16-bit PNG in millimetres with
range-dependent noise, holes (0) and flying pixels at edges. Also writes camera.json,
request.json (object, task, in-points, part names) and parts.png (ground-truth part ids).

    python scripts/make_sample.py [--out DIR] [--seed N]
"""
from __future__ import annotations

import argparse
from pathlib import Path

import cv2
import numpy as np

from shapegrasp.io.camera import json_lines, write_camera
from shapegrasp.perception.synthetic import sample_hammer_frame

DEFAULT_OUT = Path(__file__).resolve().parents[1] / "shapegrasp" / "data" / "sample"


def write_sample(out: Path, seed: int = 0) -> list[Path]:
    """Render and write the sample files into ``out``; returns the paths written."""
    out.mkdir(parents=True, exist_ok=True)
    frame, request = sample_hammer_frame(seed=seed)
    depth_mm = np.nan_to_num(frame.depth * 1000.0, nan=0.0).round().clip(0, 65535).astype(np.uint16)
    paths = [out / n for n in ("rgb.png", "depth.png", "parts.png", "camera.json", "request.json")]
    cv2.imwrite(str(paths[0]), cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_PNG_COMPRESSION, 9])
    cv2.imwrite(str(paths[1]), depth_mm, [cv2.IMWRITE_PNG_COMPRESSION, 9])
    cv2.imwrite(str(paths[2]), frame.part_ids.astype(np.uint8), [cv2.IMWRITE_PNG_COMPRESSION, 9])
    k = frame.intrinsics
    k = type(k)(fx=round(k.fx, 4), fy=round(k.fy, 4), cx=k.cx, cy=k.cy)
    write_camera(paths[3], k, depth_scale=0.001, width=frame.rgb.shape[1], height=frame.rgb.shape[0],
                 camera_to_world=np.round(frame.camera_to_world, 6))
    request = {"object": request["object"], "task": request["task"], "in_points": request["in_points"],
               "object_id": "sample_hammer", "part_names": request["part_names"]}
    paths[4].write_text(json_lines(request))
    return paths


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT, help="folder to write (default: the bundled sample)")
    ap.add_argument("--seed", type=int, default=0, help="noise seed")
    args = ap.parse_args()
    paths = write_sample(args.out, args.seed)
    total = sum(p.stat().st_size for p in paths)
    print(f"wrote {len(paths)} files to {args.out} ({total / 1024:.0f} KiB)")


if __name__ == "__main__":
    main()
