"""Where the grasp is in the picture: the opening's ends, the finger contacts and the parts they
lie on, the approach (pixels of the frame; drawn by :func:`shapegrasp.drawing.draw_overlay`)."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from shapegrasp.artifacts import GraspPose, Observation, ShapeGraph


def grasp_bar(observation: "Observation", grasp: "GraspPose") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The grasp centre and the two finger positions (opening width apart), in pixels."""
    pos = np.asarray(grasp.position_camera_m, dtype=np.float64)
    closing = np.asarray(grasp.rotation_camera, dtype=np.float64)[:, 0]
    ends = np.stack([pos - closing * grasp.width_m / 2.0, pos + closing * grasp.width_m / 2.0])
    px = observation.intrinsics.project(np.vstack([pos[None], ends]))
    return px[0], px[1], px[2]


def contact_pixels(observation: "Observation", grasp: "GraspPose") -> np.ndarray:
    """(N, 2) pixels where the finger pads meet the part (``finger_contacts_camera_m``; the
    finger positions of the opening when the planner gave none)."""
    if grasp.finger_contacts_camera_m:
        return observation.intrinsics.project(np.asarray(grasp.finger_contacts_camera_m, dtype=np.float64))
    return np.stack(grasp_bar(observation, grasp)[1:])


def contact_node_ids(observation: "Observation", graph: "ShapeGraph", grasp: "GraspPose",
                     tol_px: float = 2.0) -> list[str]:
    """The nodes the finger contacts lie on (within ``tol_px`` of the part's outline or inside it;
    the nearest node for a contact off every part), in graph order."""
    from shapely.geometry import Point, Polygon

    polys = [Polygon(n.polygon_px) for n in graph.nodes]
    hit: set[int] = set()
    for u, v in contact_pixels(observation, grasp):
        if not (np.isfinite(u) and np.isfinite(v)) or not polys:
            continue
        d = [p.distance(Point(float(u), float(v))) for p in polys]
        near = [i for i, x in enumerate(d) if x <= tol_px]
        hit.update(near or [int(np.argmin(d))])
    return [n.id for i, n in enumerate(graph.nodes) if i in hit]


def approach_arrow(observation: "Observation", grasp: "GraspPose",
                   length_m: float = 0.08) -> tuple[np.ndarray, np.ndarray, float]:
    """The approach as pixels (from ``length_m`` behind the grasp centre to the centre) and its
    angle to the camera's view ray through the centre (degrees; 0: straight into the picture)."""
    pos = np.asarray(grasp.position_camera_m, dtype=np.float64)
    a = np.asarray(grasp.approach_camera if grasp.approach_camera is not None
                   else np.asarray(grasp.rotation_camera)[:, 2], dtype=np.float64)
    a = a / max(float(np.linalg.norm(a)), 1e-12)
    back = pos - a * length_m
    if back[2] <= 1e-3:  # behind the camera: shorten to stay in front of it
        back = pos - a * max(0.0, (pos[2] - 1e-3) / max(a[2], 1e-9)) * 0.9
    px = observation.intrinsics.project(np.vstack([back, pos]))
    ray = pos / max(float(np.linalg.norm(pos)), 1e-12)
    angle = float(np.degrees(np.arccos(np.clip(abs(float(a @ ray)), 0.0, 1.0))))
    return px[0], px[1], angle
