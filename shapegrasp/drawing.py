"""Pictures of the shape graph, the reasoning and the grasp (like the paper's Fig. 2).

``draw_shapes`` is the graph builder's ``shapes.png``; ``draw_overlay`` is the run's
``overlay.png``: parts filled and outlined with their primitives, ids and labels, the
selected part in a distinct colour, the grasp (centre, and a bar across the part as wide as
the opening, with finger ticks at its ends and the opening in cm), the approach (an arrow from
behind the grasp to its centre; a circled cross when it runs along the view ray), the finger
contacts with the parts they lie on outlined dashed, and the in-points. Fonts and lines scale
with the image; titles and legends: :mod:`shapegrasp.picture_titles`.
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Sequence

import numpy as np

from .picture_grasp import approach_arrow, contact_node_ids, contact_pixels, grasp_bar
from .picture_titles import CONTACT_COLOR, mark_in_points

if TYPE_CHECKING:  # pragma: no cover
    from shapegrasp.artifacts import GraspPose, Observation, PartReasoning, ShapeGraph, ShapeNode

# distinct, fairly dark colours for the parts (RGB); the selection and the grasp have their own
PART_COLORS: tuple[tuple[int, int, int], ...] = (
    (31, 119, 180), (255, 127, 14), (148, 103, 189), (23, 190, 207), (227, 119, 194),
    (140, 86, 75), (188, 189, 34), (127, 127, 127), (214, 39, 40), (44, 160, 44))
SELECTED_COLOR = (0, 255, 0)
GRASP_COLOR = (255, 0, 255)


def _style(shape: Sequence[int]) -> tuple[float, int]:
    """Font scale and line thickness for an image of this (H, W, ...) shape."""
    side = float(min(shape[0], shape[1]))
    return float(np.clip(side / 900.0, 0.3, 1.2)), max(1, int(round(side / 300.0)))


def _canvas(rgb: np.ndarray, min_side: int | None) -> tuple[np.ndarray, int]:
    """A copy of the image, enlarged by an integer factor so its short side is >= min_side
    (small frames stay legible); returns the canvas and the factor."""
    import cv2

    img = np.ascontiguousarray(rgb, dtype=np.uint8)
    k = 1
    if min_side:
        k = int(np.clip(np.ceil(min_side / float(min(img.shape[:2]))), 1, 4))
    if k > 1:
        return cv2.resize(img, (img.shape[1] * k, img.shape[0] * k), interpolation=cv2.INTER_NEAREST), k
    return img.copy(), 1


def _to_canvas(pts: Sequence[Sequence[float]] | np.ndarray, k: int) -> np.ndarray:
    """Pixel coordinates (pixel centres) of the original image on a k-times canvas."""
    return np.asarray(pts, dtype=np.float64) * k + (k - 1) / 2.0


def primitive_outline(node: "ShapeNode") -> np.ndarray:
    """(K, 2) float points outlining a node's primitive, in pixels."""
    from shapegrasp.shapes.primitives import ellipse_outline

    prm = node.primitive
    if node.shape == "circle":
        r = float(prm["radius"])
        return ellipse_outline(prm["center"], (2 * r, 2 * r), 0.0)
    if node.shape == "ellipse":
        return ellipse_outline(prm["center"], prm["axes"], float(prm["angle_deg"]))
    if node.shape == "rectangle":
        return np.asarray(prm["corners"], dtype=np.float64)
    if node.shape == "triangle":
        return np.asarray(prm["vertices"], dtype=np.float64)
    return np.asarray(node.polygon_px, dtype=np.float64)


def _poly(img: np.ndarray, pts: np.ndarray, color: tuple[int, int, int], thickness: int) -> None:
    import cv2

    q = np.round(np.asarray(pts, dtype=np.float64) * 16).astype(np.int32).reshape(-1, 1, 2)
    cv2.polylines(img, [q], True, color, thickness, cv2.LINE_AA, shift=4)


class _Labels:
    """Greedy label placement: each label goes at its anchor, or the nearest spot around it
    that overlaps no label placed before (with a leader line back to the anchor)."""

    def __init__(self, img: np.ndarray, scale: float) -> None:
        self.img, self.scale = img, scale
        self.th = max(1, int(round(scale * 1.5)))
        self.boxes: list[tuple[int, int, int, int]] = []

    def _box(self, x: float, y: float, tw: int, tht: int, base: int) -> tuple[int, int, int, int]:
        h, w = self.img.shape[:2]
        x0 = int(np.clip(x - tw / 2, 1, max(1, w - tw - 1)))
        y0 = int(np.clip(y - (tht + base) / 2, 1, max(1, h - tht - base - 1)))
        return x0, y0, x0 + tw, y0 + tht + base

    def _free(self, b: tuple[int, int, int, int]) -> bool:
        return all(b[2] < o[0] or b[0] > o[2] or b[3] < o[1] or b[1] > o[3] for o in self.boxes)

    def add(self, text: str, at: Sequence[float], color: tuple[int, int, int]) -> None:
        import cv2

        (tw, tht), base = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, self.scale, self.th)
        pad = self.th + 1
        tw, tht = tw + 2 * pad, tht + 2 * pad
        box = self._box(at[0], at[1], tw, tht, base)
        if not self._free(box):
            step = tht + base + 2
            spots = [(dx * (tw // 2 + 2), dy * step) for r in range(1, 8)
                     for dx, dy in ((0, -r), (0, r), (r, 0), (-r, 0), (r, -r), (-r, -r), (r, r), (-r, r))]
            for dx, dy in spots:
                cand = self._box(at[0] + dx, at[1] + dy, tw, tht, base)
                if self._free(cand):
                    box = cand
                    break
            centre = ((box[0] + box[2]) // 2, (box[1] + box[3]) // 2)
            cv2.line(self.img, (int(round(at[0])), int(round(at[1]))), centre, color, 1, cv2.LINE_AA)
        self.boxes.append(box)
        cv2.rectangle(self.img, box[:2], box[2:], (0, 0, 0), -1)
        cv2.putText(self.img, text, (box[0] + pad, box[3] - base - pad), cv2.FONT_HERSHEY_SIMPLEX,
                    self.scale, color, self.th, cv2.LINE_AA)


def keep_off(labels: _Labels, pixels: Sequence[Sequence[float]], k: int, th: int) -> None:
    """No label placed later covers these pixels of the frame (drawn on a k-times canvas)."""
    for u, v in pixels:
        x, y = _to_canvas((u, v), k)
        r = 3 * max(3, th)
        labels.boxes.append((int(x - r), int(y - r), int(x + r), int(y + r)))


def _fill(img: np.ndarray, polygon: Sequence[Sequence[float]], color: tuple[int, int, int], alpha: float) -> None:
    import cv2

    layer = img.copy()
    q = np.round(np.asarray(polygon, dtype=np.float64) * 16).astype(np.int32).reshape(-1, 1, 2)
    cv2.fillPoly(layer, [q], color, cv2.LINE_AA, shift=4)
    cv2.addWeighted(layer, alpha, img, 1.0 - alpha, 0.0, dst=img)


def draw_shapes(rgb: np.ndarray, graph: "ShapeGraph", *, min_side: int | None = 480,
                keep_clear: Sequence[Sequence[float]] = ()) -> np.ndarray:
    """Every node's primitive over the image, with its id at the centroid (RGB uint8); no label
    covers the pixels ``keep_clear`` (the in-points, drawn afterwards).

    Images whose short side is below ``min_side`` are enlarged by an integer factor first."""
    img, k = _canvas(rgb, min_side)
    scale, th = _style(img.shape)
    for i, node in enumerate(graph.nodes):
        color = PART_COLORS[i % len(PART_COLORS)]
        _fill(img, _to_canvas(node.polygon_px, k), color, 0.25)
        _poly(img, _to_canvas(primitive_outline(node), k), color, th)
    labels = _Labels(img, scale)
    keep_off(labels, keep_clear, k, th)
    for node in graph.nodes:
        labels.add(node.id, _to_canvas(node.centroid_px, k), (255, 255, 255))
    return img


def _dashed(img: np.ndarray, pts: np.ndarray, color: tuple[int, int, int], thickness: int, dash: float) -> None:
    import cv2

    q = np.vstack([pts, pts[:1]])
    for a, b in zip(q[:-1], q[1:]):
        n = max(1, int(np.linalg.norm(b - a) // dash))
        for j in range(0, n, 2):
            p0, p1 = a + (b - a) * j / n, a + (b - a) * min(j + 1, n) / n
            cv2.line(img, tuple(np.round(p0).astype(int)), tuple(np.round(p1).astype(int)), color, thickness,
                     cv2.LINE_AA)


def _grasp_marks(img: np.ndarray, observation: "Observation", grasp: "GraspPose", bar: tuple, k: int,
                 th: int, labels: "_Labels") -> None:
    """The opening bar with finger ticks and its width in cm, the approach arrow, the contacts."""
    import cv2

    centre, f0, f1 = bar
    color = GRASP_COLOR if grasp.feasible else (255, 0, 0)
    a, b = tuple(np.round(f0).astype(int)), tuple(np.round(f1).astype(int))
    cv2.line(img, a, b, color, th * 2, cv2.LINE_AA)
    d = (f1 - f0) / max(float(np.linalg.norm(f1 - f0)), 1e-9)
    tick = np.array([-d[1], d[0]]) * max(4.0, 6.0 * th)
    for end in (f0, f1):
        cv2.line(img, tuple(np.round(end - tick).astype(int)), tuple(np.round(end + tick).astype(int)),
                 color, th * 2, cv2.LINE_AA)
    start, tip, _ = approach_arrow(observation, grasp)
    start, tip = _to_canvas(start, k), _to_canvas(tip, k)
    c = tuple(np.round(centre).astype(int))
    if np.isfinite(np.vstack([start, tip])).all() and np.linalg.norm(tip - start) >= 10 * th:
        cv2.arrowedLine(img, tuple(np.round(start).astype(int)), c, color, th * 2, cv2.LINE_AA,
                        tipLength=min(0.4, 12.0 * th / float(np.linalg.norm(tip - start))))
    else:  # along the view ray: a circled cross (into the picture)
        r = int(max(6, 7 * th))
        cv2.circle(img, c, r, color, th, cv2.LINE_AA)
        q = int(r * 0.7)
        cv2.line(img, (c[0] - q, c[1] - q), (c[0] + q, c[1] + q), color, th, cv2.LINE_AA)
        cv2.line(img, (c[0] - q, c[1] + q), (c[0] + q, c[1] - q), color, th, cv2.LINE_AA)
    cv2.circle(img, c, max(2, 3 * th), color, -1, cv2.LINE_AA)
    for p in _to_canvas(contact_pixels(observation, grasp), k):
        if np.isfinite(p).all():
            q = tuple(np.round(p).astype(int))
            cv2.circle(img, q, max(3, 3 * th) + th, (0, 0, 0), -1, cv2.LINE_AA)
            cv2.circle(img, q, max(3, 3 * th), CONTACT_COLOR, -1)
    labels.add(f"{grasp.width_m * 100:.1f} cm", f1 + d * max(14.0, 12.0 * th), color)


def draw_overlay(observation: "Observation", graph: "ShapeGraph", reasoning: "PartReasoning | None" = None,
                 grasp: "GraspPose | None" = None, *, min_side: int | None = 480) -> np.ndarray:
    """The image with the parts, their primitives, ids and labels, the selection, the grasp
    (opening, approach, contacts and the parts they lie on) and the in-points (RGB).

    Images whose short side is below ``min_side`` are enlarged by an integer factor first."""
    img, k = _canvas(observation.rgb, min_side)
    scale, th = _style(img.shape)
    selected = reasoning.top_id if reasoning is not None and reasoning.ranking else None
    if grasp is not None:
        selected = grasp.node_id  # what was grasped (may differ after a fallback)
    for i, node in enumerate(graph.nodes):
        is_sel = node.id == selected
        color = SELECTED_COLOR if is_sel else PART_COLORS[i % len(PART_COLORS)]
        _fill(img, _to_canvas(node.polygon_px, k), color, 0.45 if is_sel else 0.2)
        _poly(img, _to_canvas(primitive_outline(node), k), color, th * 2 if is_sel else th)
    labels = _Labels(img, scale)
    bar = grasp_bar(observation, grasp) if grasp is not None else None
    if bar is not None:
        bar = tuple(_to_canvas(p, k) for p in bar)
        if not np.isfinite(np.vstack(bar)).all():
            bar = None
    if bar is not None:  # keep labels off the grasp
        q = np.vstack(bar)
        r = max(4.0, 6.0 * th)
        labels.boxes.append((int(q[:, 0].min() - r), int(q[:, 1].min() - r), int(q[:, 0].max() + r),
                             int(q[:, 1].max() + r)))
    keep_off(labels, observation.in_points, k, th)  # and off the in-points
    touched = contact_node_ids(observation, graph, grasp) if grasp is not None else []
    for node in graph.nodes:
        if node.id in touched:
            _dashed(img, _to_canvas(node.polygon_px, k), CONTACT_COLOR, th, max(6.0, 5.0 * th))
    for node in graph.nodes:
        text = node.id
        if reasoning is not None:
            label = reasoning.labels.get(node.id) or node.label
            score = reasoning.scores.get(node.id)
            if label:
                text += f" {label}"
            if score is not None:
                text += f" {score:g}"
        elif node.label:
            text += f" {node.label}"
        labels.add(text, _to_canvas(node.centroid_px, k), SELECTED_COLOR if node.id == selected else (255, 255, 255))
    if grasp is not None and bar is not None:
        _grasp_marks(img, observation, grasp, bar, k, th, labels)
    mark_in_points(img, observation.in_points, k)
    return img


def save_png(path: str | Path, rgb: np.ndarray) -> Path:
    """Write an RGB uint8 image as PNG (creating the folder); returns the path."""
    import cv2

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    arr = np.ascontiguousarray(rgb, dtype=np.uint8)
    bgr = cv2.cvtColor(arr, cv2.COLOR_RGB2BGR) if arr.ndim == 3 else arr
    if not cv2.imwrite(str(path), bgr):
        raise OSError(f"could not write the picture {path}")
    return path
