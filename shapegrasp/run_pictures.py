"""Pictures every run gets, whatever plugins it used: the mask, the overlay and the 3D view."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np


def write_run_pictures(run_dir: Path, artifacts: dict[str, Any]) -> list[str]:
    """Write mask.png, overlay.png and the 3D view (scene3d.glb, scene3d.png: a run with object
    points, a graph and a grasp) from the run's artifacts; return the files written."""
    import cv2

    written: list[str] = []
    obs = artifacts.get("observation")
    mask = artifacts.get("mask")
    if obs is not None and mask is not None:
        tint = obs.rgb.copy()
        m = mask.mask
        tint[~m] = (tint[~m] * 0.3).astype(np.uint8)
        contours, _ = cv2.findContours(m.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        cv2.drawContours(tint, contours, -1, (255, 255, 0), 1)
        for u, v in obs.in_points:
            cv2.circle(tint, (int(u), int(v)), max(2, obs.width // 160), (255, 0, 0), -1)
        cv2.imwrite(str(run_dir / "mask.png"), cv2.cvtColor(tint, cv2.COLOR_RGB2BGR))
        written.append("mask.png")
    graph = artifacts.get("graph")
    if obs is not None and graph is not None:
        from .drawing import draw_overlay

        img = draw_overlay(obs, graph, artifacts.get("reasoning"), artifacts.get("grasp"))
        cv2.imwrite(str(run_dir / "overlay.png"), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
        written.append("overlay.png")
    from .scene3d import write_scene3d

    written += write_scene3d(run_dir, artifacts)
    return written
