"""Region tools for weight-free segmentation: colour/depth-coherent segments, blobs that
hold the in-points, hole filling."""
from __future__ import annotations

import cv2
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from ..errors import InputError


def lab_image(rgb: np.ndarray, smooth: int = 3, chroma_gain: float = 150.0) -> np.ndarray:
    """(H, W, 3) float32 colour features of a median-smoothed RGB uint8 image: CIE L (0..100)
    and the shading-invariant chromaticity r/(r+g+b), g/(r+g+b) scaled by ``chroma_gain``
    (so a dark side face and the lit top of one object stay close in colour)."""
    img = cv2.medianBlur(rgb, smooth) if smooth > 1 else rgb
    f = img.astype(np.float32)
    light = cv2.cvtColor(f / 255.0, cv2.COLOR_RGB2Lab)[..., 0]
    total = f.sum(axis=2) + 3.0
    return np.stack([light, chroma_gain * ((f[..., 0] + 1) / total - 1 / 3),
                     chroma_gain * ((f[..., 1] + 1) / total - 1 / 3)], axis=2)


def colour_distance(a: np.ndarray, b: np.ndarray, l_weight: float) -> np.ndarray:
    """Lab distance with the lightness difference scaled by ``l_weight`` (< 1 tolerates shading)."""
    diff = a - b
    diff[..., 0] *= l_weight
    return np.sqrt((diff ** 2).sum(axis=-1))


def _pairs(candidate: np.ndarray):
    """4-neighbour pixel pairs inside ``candidate``: (flat index a, flat index b, axis slices)."""
    h, w = candidate.shape
    idx = np.arange(h * w).reshape(h, w)
    out = []
    for sa, sb in (((slice(None), slice(0, -1)), (slice(None), slice(1, None))),
                   ((slice(0, -1), slice(None)), (slice(1, None), slice(None)))):
        both = candidate[sa] & candidate[sb]
        out.append((idx[sa][both], idx[sb][both], sa, sb, both))
    return out


def edge_barrier(lab: np.ndarray, height: np.ndarray | None, *, colour_tol: float, depth_step: float,
                 l_weight: float) -> np.ndarray:
    """Pixels on a colour or depth edge: the colour (or height) two pixels apart, across the
    pixel, differs by more than the tolerance. This catches gradual, blurred transitions and
    flying pixels between surfaces, which would otherwise bridge two objects."""
    h, w = lab.shape[:2]
    edge = np.zeros((h, w), bool) if height is None else depth_edges(height, depth_step)
    edge[:, 1:-1] |= colour_distance(lab[:, 2:], lab[:, :-2], l_weight) > colour_tol
    edge[1:-1, :] |= colour_distance(lab[2:, :], lab[:-2, :], l_weight) > colour_tol
    return edge


def depth_edges(height: np.ndarray, depth_step: float) -> np.ndarray:
    """Pixels whose two row or column neighbours differ in height by more than ``depth_step``."""
    edge = np.zeros(height.shape, bool)
    with np.errstate(invalid="ignore"):
        edge[:, 1:-1] |= np.abs(height[:, 2:] - height[:, :-2]) > depth_step
        edge[1:-1, :] |= np.abs(height[2:, :] - height[:-2, :]) > depth_step
    return edge


def coherent_segments(candidate: np.ndarray, lab: np.ndarray, height: np.ndarray | None, *,
                      colour_tol: float, depth_step: float, l_weight: float) -> np.ndarray:
    """Label pixels of ``candidate`` so that 4-neighbours share a label when their colour
    differs by less than ``colour_tol`` and (if ``height`` is given) their height by less than
    ``depth_step`` metres. Returns (H, W) int32 labels, -1 outside ``candidate``."""
    h, w = candidate.shape
    rows, cols = [], []
    for ia, ib, sa, sb, both in _pairs(candidate):
        ok = colour_distance(lab[sa][both], lab[sb][both], l_weight) < colour_tol
        if height is not None:
            ok &= np.abs(height[sa][both] - height[sb][both]) < depth_step
        rows.append(ia[ok])
        cols.append(ib[ok])
    r = np.concatenate(rows)
    c = np.concatenate(cols)
    graph = coo_matrix((np.ones(len(r), np.int8), (r, c)), shape=(h * w, h * w))
    _, labels = connected_components(graph, directed=False)
    labels = labels.reshape(h, w)
    out = np.full((h, w), -1, np.int32)
    _, out[candidate] = np.unique(labels[candidate], return_inverse=True)
    return out


def core_sizes(labels: np.ndarray) -> np.ndarray:
    """Per segment, the number of its pixels whose whole 3x3 neighbourhood is that segment
    (0 for one- or two-pixel-thin segments such as blurred edges)."""
    n = int(labels.max()) + 1
    if n <= 0:
        return np.zeros(0, np.int64)
    lab = labels.astype(np.float32)
    kernel = np.ones((3, 3), np.uint8)
    same = (cv2.erode(lab, kernel, borderType=cv2.BORDER_REPLICATE) == cv2.dilate(lab, kernel, borderType=cv2.BORDER_REPLICATE)) & (labels >= 0)
    return np.bincount(labels[same], minlength=n)


def segment_means(labels: np.ndarray, values: np.ndarray) -> np.ndarray:
    """(n_segments, C) mean of ``values`` (H, W, C) over each segment of ``labels``."""
    n = int(labels.max()) + 1
    flat = labels.ravel()
    ok = flat >= 0
    counts = np.maximum(np.bincount(flat[ok], minlength=n), 1)
    vals = values.reshape(len(flat), -1)[ok]
    return np.stack([np.bincount(flat[ok], weights=vals[:, c], minlength=n) for c in range(vals.shape[1])], 1) / counts[:, None]


def segment_at(labels: np.ndarray, u: int, v: int, radius: int) -> int | None:
    """The segment at pixel (u, v), else the nearest one within ``radius`` pixels, else None."""
    if labels[v, u] >= 0:
        return int(labels[v, u])
    h, w = labels.shape
    v0, v1, u0, u1 = max(0, v - radius), min(h, v + radius + 1), max(0, u - radius), min(w, u + radius + 1)
    win = labels[v0:v1, u0:u1]
    ys, xs = np.nonzero(win >= 0)
    if len(ys) == 0:
        return None
    d2 = (ys + v0 - v) ** 2 + (xs + u0 - u) ** 2
    i = int(np.argmin(d2))
    if d2[i] > radius * radius:
        return None
    return int(win[ys[i], xs[i]])


def fill_holes(mask: np.ndarray, fillable: np.ndarray | None = None, max_area: int | None = None) -> tuple[np.ndarray, int]:
    """Fill enclosed holes of ``mask`` (regions of ~mask not touching the image border).

    A hole is filled when its area is at most ``max_area`` or when most of its pixels are
    ``fillable`` (e.g. no depth, not on the support plane). Returns (mask, pixels added)."""
    n, lab, stats, _ = cv2.connectedComponentsWithStats((~mask).astype(np.uint8), connectivity=4)
    h, w = mask.shape
    out = mask.copy()
    added = 0
    for k in range(1, n):
        x, y, bw, bh, area = stats[k]
        if x == 0 or y == 0 or x + bw == w or y + bh == h:
            continue
        hole = lab == k
        small = max_area is not None and area <= max_area
        if small or (fillable is not None and fillable[hole].mean() > 0.5):
            out |= hole
            added += int(area)
    return out, added


def keep_blobs_with_points(mask: np.ndarray, in_points: list[tuple[int, int]], radius: int,
                           what: str = "mask") -> tuple[np.ndarray, list[str]]:
    """Keep the connected blob(s) of ``mask`` that hold (or lie within ``radius`` px of) an
    in-point. Raises InputError when no in-point is on the mask; notes name what was dropped."""
    n, lab = cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)
    if n <= 1:
        raise InputError(f"the {what} is empty: no object pixels to work with")
    keep: set[int] = set()
    off: list[tuple[int, int]] = []
    for u, v in in_points:
        k = segment_at(lab.astype(np.int32) - 1, u, v, radius)
        if k is None:
            off.append((u, v))
        else:
            keep.add(k + 1)
    if not keep:
        pts = ", ".join(f"[{u}, {v}]" for u, v in off)
        raise InputError(f"in-point(s) {pts} are not on the {what} (nor within {radius} px of it): "
                         f"click on the object")
    notes: list[str] = []
    if off:
        notes.append(f"in-point(s) {', '.join(f'[{u}, {v}]' for u, v in off)} are off the {what}; used the others")
    dropped = n - 1 - len(keep)
    out = np.isin(lab, sorted(keep))
    if dropped:
        lost = int(mask.sum() - out.sum())
        notes.append(f"the {what} had {n - 1} separate blobs: kept the {len(keep)} holding the in-points, "
                     f"dropped {dropped} ({lost} px)")
    return out, notes


def check_mask_area(mask: np.ndarray, *, min_area_px: int, what: str, hint: str,
                    max_area_fraction: float | None = None) -> None:
    """The one mask-size check of every segmenter: an InputError naming ``what`` (e.g. "the
    SAM mask") and ``hint`` (what to do) when the mask is under ``min_area_px`` pixels or
    over ``max_area_fraction`` of the image (it leaked into the background)."""
    area = int(mask.sum())
    if area < min_area_px:
        raise InputError(f"{what} has only {area} px (< min_area_px={min_area_px}): {hint}")
    if max_area_fraction is not None and area > max_area_fraction * mask.size:
        raise InputError(f"{what} covers {area / mask.size:.0%} of the image (> max_area_fraction="
                         f"{max_area_fraction}): it leaked into the background; give a mask "
                         f"(scene.mask=...) or use segmenter=sam")
