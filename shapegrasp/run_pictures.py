"""Pictures every run gets, whatever plugins it used: the mask, the overlay, the decompositions
with the graph's node ids, and the 3D view. Each is titled (object / task, what it shows) with a
legend and the in-points (:mod:`shapegrasp.picture_titles`)."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from .picture_titles import CONTACT_COLOR, IN_POINT_COLOR, LegendItem, Picture, framed, mark_in_points, object_task

MASK_OUTLINE_COLOR = (0, 200, 255)


def mask_picture(observation: Any, mask: Any) -> Picture:
    """``mask.png``: the image darkened outside the mask, its outline and the in-points."""
    import cv2

    tint = observation.rgb.copy()
    m = mask.mask
    tint[~m] = (tint[~m] * 0.3).astype(np.uint8)
    contours, _ = cv2.findContours(m.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    cv2.drawContours(tint, contours, -1, MASK_OUTLINE_COLOR, 1)
    mark_in_points(tint, observation.in_points)
    method = getattr(mask, "method", "")
    return framed(tint, [object_task(observation), f"object mask ({method}), {int(m.sum())} px"],
                  [("swatch", MASK_OUTLINE_COLOR, "mask outline"), ("dot", IN_POINT_COLOR, "in-points")])


def overlay_picture(artifacts: dict[str, Any]) -> Picture:
    """``overlay.png``: :func:`shapegrasp.drawing.draw_overlay`, titled with the object, the task,
    the grasp and the chosen decomposition, with a legend."""
    from .drawing import GRASP_COLOR, SELECTED_COLOR, approach_arrow, contact_node_ids, draw_overlay
    from .picture_titles import decomposition_words

    obs, graph = artifacts["observation"], artifacts["graph"]
    reasoning, grasp = artifacts.get("reasoning"), artifacts.get("grasp")
    img = draw_overlay(obs, graph, reasoning, grasp)
    k = img.shape[0] // obs.rgb.shape[0]
    lines = [object_task(obs)]
    legend: list[LegendItem] = []
    if grasp is not None:
        label = f" ({grasp.label})" if grasp.label else ""
        _, _, angle = approach_arrow(obs, grasp)
        touched = contact_node_ids(obs, graph, grasp)
        lines.append(f"grasp {grasp.node_id}{label}: opening {grasp.width_m * 100:.1f} cm "
                     f"(part {grasp.part_width_m * 100:.1f} cm wide), {grasp.strategy.replace('_', '-')} approach "
                     f"{angle:.0f} deg off the view ray{'' if grasp.feasible else ', NOT feasible'}")
        color = GRASP_COLOR if grasp.feasible else (255, 0, 0)
        legend += [("swatch", SELECTED_COLOR, f"grasped part {grasp.node_id}"),
                   ("line", color, f"fingers, {grasp.width_m * 100:.1f} cm apart"),
                   ("arrow", color, "approach (x: along the view ray)"),
                   ("dash", CONTACT_COLOR, f"finger contacts on {', '.join(touched) or 'no part'}")]
    elif reasoning is not None and reasoning.ranking:
        lines.append(f"no grasp; the reasoner chose {reasoning.top_id}")
        legend.append(("swatch", SELECTED_COLOR, f"chosen part {reasoning.top_id}"))
    lines.append(decomposition_words(artifacts.get("parts")))
    legend.append(("dot", IN_POINT_COLOR, "in-points"))
    return framed(img, lines, legend, k)


def write_run_pictures(run_dir: Path, artifacts: dict[str, Any]) -> list[str]:
    """Write mask.png, overlay.png, the decompositions' pictures the decomposers wrote again with
    the graph's node ids and the selection (parts_2d.png, parts_3d.png), and the 3D view
    (scene3d.glb, scene3d.png: a run with object points, a graph and a grasp) from the run's
    artifacts; return the files written."""
    from .drawing import save_png

    written: list[str] = []
    obs = artifacts.get("observation")
    mask = artifacts.get("mask")
    if obs is not None and mask is not None:
        save_png(run_dir / "mask.png", mask_picture(obs, mask).image)
        written.append("mask.png")
    graph = artifacts.get("graph")
    if obs is not None and graph is not None:
        save_png(run_dir / "overlay.png", overlay_picture(artifacts).image)
        written.append("overlay.png")
    selected = artifacts.get("parts")
    if obs is not None and selected is not None:
        from .picture_parts import decomposition_picture

        for key in ("parts_2d", "parts_3d"):
            decomposition, name = artifacts.get(key), f"{key}.png"
            if decomposition is not None and decomposition.available and (run_dir / name).exists():
                save_png(run_dir / name, decomposition_picture(obs, decomposition, selected, graph).image)
                written.append(name)
    from .scene3d import write_scene3d

    written += write_scene3d(run_dir, artifacts)
    return written
