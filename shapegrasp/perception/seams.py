"""Which regions next to the in-points' regions belong to the object: growth over the graph of
colour/depth-coherent segments (see :func:`grow_object` for the rule).

The settings ``s`` are :class:`.depth_plane_settings.DepthPlaneSettings`.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np
from scipy.ndimage import find_objects

from ..artifacts import CameraIntrinsics
from .bled_depth import bled_onto_background
from .depth_plane_settings import DepthPlaneSettings
from .regions import colour_distance, core_sizes, segment_means


@dataclass(frozen=True)
class Seam:
    """Where two segments meet (within a few pixels, across the edge band between them)."""

    step_m: float  # median |depth step| across the boundary, m
    pixels: np.ndarray  # flat indices of both sides' boundary pixels facing the other with a step < depth_step
    concave_share: float = 0.0  # share of the facing pixel pairs across it on a concave crease
    convexity: float = 0.0  # median local convexity across it (surface.convexity): < 0 concave
    continuous_share: float = 1.0  # share of the facing pixel pairs across it without a depth step


@dataclass
class Surface:
    """The frame's geometry the growth needs: camera depth (gaps filled), height above the
    support plane, the intrinsics and the plane's unit normal (camera frame)."""

    depth: np.ndarray
    height: np.ndarray
    intrinsics: CameraIntrinsics
    normal: np.ndarray

    def plane_extent(self, flat_idx: np.ndarray) -> float:
        """How far the pixels' 3D points spread along the support plane (m): the range of
        their projections onto the plane along its principal direction (2% trimmed)."""
        v, u = np.divmod(flat_idx, self.depth.shape[1])
        pts = self.intrinsics.deproject(u, v, self.depth[v, u])
        pts = pts - np.outer(pts @ self.normal, self.normal)
        pts -= pts.mean(axis=0)
        if len(pts) < 2:
            return 0.0
        axis = np.linalg.eigh(pts.T @ pts)[1][:, -1]
        t = pts @ axis
        lo, hi = np.percentile(t, [2, 98]) if len(t) > 50 else (t.min(), t.max())
        return float(hi - lo)


def _boundary(labels: np.ndarray) -> np.ndarray:
    pad = np.pad(labels, 1, constant_values=-1)
    c = pad[1:-1, 1:-1]
    return (labels >= 0) & ((pad[:-2, 1:-1] != c) | (pad[2:, 1:-1] != c) | (pad[1:-1, :-2] != c) | (pad[1:-1, 2:] != c))


def segment_seams(labels: np.ndarray, depth: np.ndarray | None, *, gap: int, depth_step: float,
                  convexity: np.ndarray | None = None, crease_tol: float = 0.7) -> dict[tuple[int, int], Seam]:
    """Segment pairs (a < b) whose boundary pixels come within ``gap`` pixels of each other
    along a row or column: the median camera-depth step there and the boundary pixels (of
    both sides) that continue in depth (step < ``depth_step``). Depth, not height above the
    plane: two top faces at one height, one behind the other, are apart in depth."""
    h, w = labels.shape
    n = int(labels.max()) + 1
    if n <= 1:
        return {}
    edge = _boundary(labels)
    idx = np.arange(h * w, dtype=np.int64).reshape(h, w)
    xs, ys, ps, steps, convex = [], [], [], [], []
    # the lowest convexity next to each pixel (pixels on a crease are in no segment)
    near = (cv2.erode(np.nan_to_num(convexity, nan=0.0), np.ones((3, 3), np.uint8)) if convexity is not None
            else None)
    for k in range(1, gap + 1):
        lo, hi = (slice(None), slice(0, -k)), (slice(None), slice(k, None))
        up, down = (slice(0, -k), slice(None)), (slice(k, None), slice(None))
        for src, dst in ((lo, hi), (hi, lo), (up, down), (down, up)):
            a, b = labels[src], labels[dst]
            sel = edge[src] & (b >= 0) & (a != b)
            xs.append(a[sel])
            ys.append(b[sel])
            ps.append(idx[src][sel])
            steps.append(np.abs(depth[src][sel] - depth[dst][sel]) if depth is not None
                         else np.zeros(int(sel.sum()), np.float32))
            if near is not None:
                convex.append(np.minimum(near[src][sel], near[dst][sel]))
    x, y = np.concatenate(xs).astype(np.int64), np.concatenate(ys).astype(np.int64)
    p, st = np.concatenate(ps), np.concatenate(steps)
    if len(x) == 0:
        return {}
    key = np.minimum(x, y) * n + np.maximum(x, y)
    order = np.lexsort((st, key))
    key_s, st_s = key[order], st[order]
    uniq, start, count = np.unique(key_s, return_index=True, return_counts=True)
    median = st_s[start + (count - 1) // 2]
    cont_share = np.add.reduceat((st_s < depth_step).astype(np.float64), start) / count
    # the depth-continuous boundary pixels of each unordered pair, each pixel once
    cont = st < depth_step
    pix = np.unique(key[cont] * (h * w) + p[cont])
    pair_of = pix // (h * w)
    bounds = np.searchsorted(pair_of, uniq), np.searchsorted(pair_of, uniq, side="right")
    share, conv = np.zeros(len(uniq)), np.zeros(len(uniq))
    if convex:
        cv = np.concatenate(convex)[order]
        share = np.add.reduceat((cv < -crease_tol).astype(np.float64), start) / count
        order2 = np.lexsort((cv, key_s))
        conv = cv[order2][start + (count - 1) // 2]
    seams: dict[tuple[int, int], Seam] = {}
    for kk, m, i0, i1, sh, cx, cs in zip(uniq.tolist(), median.tolist(), *bounds, share.tolist(), conv.tolist(),
                                         cont_share.tolist()):
        seams[divmod(kk, n)] = Seam(step_m=float(m), pixels=pix[i0:i1] % (h * w), concave_share=sh,
                                    convexity=float(cx), continuous_share=float(cs))
    return seams


class _Shape:
    """Per segment, computed on demand: its thickness seen from above (the diameter of the
    largest circle inside its footprint on the support plane, m) and its top (95th
    percentile height above the plane, m)."""

    def __init__(self, labels: np.ndarray, surface: Surface) -> None:
        self.labels, self.surface = labels, surface
        self.boxes = find_objects(labels + 1)
        self.cache: dict[int, tuple[float, float]] = {}
        n = surface.normal / np.linalg.norm(surface.normal)
        e1 = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
        e1 /= np.linalg.norm(e1)
        self.plane_axes = np.stack([e1, np.cross(n, e1)], axis=1)  # (3, 2)

    def _footprint_thickness(self, v: np.ndarray, u: np.ndarray, z: np.ndarray) -> float:
        xy = self.surface.intrinsics.deproject(u, v, z) @ self.plane_axes
        cell = float(np.median(z)) / self.surface.intrinsics.fx * 1.5  # about one pixel's footprint, coarser
        ij = np.floor((xy - xy.min(axis=0)) / cell).astype(np.int64)
        grid = np.zeros(tuple(ij.max(axis=0) + 3), np.uint8)
        grid[ij[:, 0] + 1, ij[:, 1] + 1] = 1
        grid = cv2.morphologyEx(grid, cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8))
        grid = np.pad(grid, 1)  # the closing may fill the border: keep zeros around the footprint
        return 2.0 * float(cv2.distanceTransform(grid, cv2.DIST_L2, 5).max()) * cell

    def _get(self, k: int) -> tuple[float, float]:
        if k not in self.cache:
            box = self.boxes[k]
            vs, us = np.nonzero(self.labels[box] == k)
            vs, us = vs + box[0].start, us + box[1].start
            thick = self._footprint_thickness(vs, us, self.surface.depth[vs, us])
            self.cache[k] = (thick, float(np.percentile(self.surface.height[vs, us], 95)))
        return self.cache[k]

    def thickness(self, k: int) -> float:
        return self._get(k)[0]

    def top(self, k: int) -> float:
        return self._get(k)[1]


@dataclass
class Growth:
    kept: set[int]
    touching_px: list[int] = field(default_factory=list)  # sizes of the adjacent regions left out
    joined: list[Joined] = field(default_factory=list)  # the regions of another colour joined by depth
    smooth_px: list[int] = field(default_factory=list)  # sizes of the regions of another colour joined smoothly
    bled_px: list[int] = field(default_factory=list)  # sizes of the regions left out as background under bled depth


@dataclass(frozen=True)
class Joined:
    """A region of another colour taken in because it continues the object's surface."""

    label: int
    pixels: int
    box: tuple[int, int, int, int]  # u0, v0, u1, v1 (inclusive)
    seam_m: float  # how far its depth-continuous seam with the object spreads along the table
    thinner_m: float  # the thinner side's thickness (largest inscribed circle seen from above)
    top_step_m: float  # |its top - the object's top|

    def describe(self, ratio: float) -> str:
        u0, v0, u1, v1 = self.box
        return (f"{self.pixels} px at u {u0}-{u1}, v {v0}-{v1}: its seam with the object has no depth edge "
                f"and spreads {self.seam_m * 1000:.0f} mm along the table (>= {ratio:g} x the thinner side's "
                f"{self.thinner_m * 1000:.0f} mm), tops {self.top_step_m * 1000:.0f} mm apart")


def grow_object(labels: np.ndarray, seeds: set[int], lab: np.ndarray, depth: np.ndarray | None,
                surface: Surface | None, s: DepthPlaneSettings, l_weight: float, convexity: np.ndarray | None = None,
                background: np.ndarray | None = None) -> Growth:
    """Grow the in-points' segments (all kept) over their neighbours (``depth``: camera depth
    or None for colour only; ``surface``: the geometry, None without a support plane).

    A neighbour joins when

    - its colour is close to the segment it grows from (its seed's colour) and the median
      depth step across their boundary is small (``depth_step_m``), or it is a speck (colour
      alone; specks never pass the growth on, so they cannot bridge two objects); or
    - (``join_other_colours``, with a support plane) whatever its colour, it continues the
      object's surface: the part of their common boundary without a depth edge (step under
      ``depth_step_m`` between pixels facing each other across the edge band) spreads along
      the support plane over at least ``min_seam_ratio`` of the thinner side's thickness (the
      diameter of the largest circle inside it), and the two stand about as high (their
      tops, 95th percentile heights, differ by less than ``depth_step_m``).

    A part grows out of its object across its whole cross-section (a drill's grip from the
    barrel, a mug's handle from the wall) and at about its height. Objects that touch meet at
    a corner or along a vertical edge: seen from any side, that seam hardly spreads along the
    table. Or they stand at different heights: from above that shows as a depth step at the
    seam, and the top condition makes an oblique view, where the taller one's side face is
    seen rising from the contact, decide the same. Pixels on the support plane never belong
    to a segment, so nothing joins along the table. Creases (normal changes) are no cue:
    parts meet their object at creases. Neighbours of about the object's height touching it
    flush along a face are taken in (nothing in the geometry tells them apart).
    """
    n = int(labels.max()) + 1
    flat = labels.ravel()
    counts = np.bincount(flat[flat >= 0], minlength=n)
    core = core_sizes(labels)
    means = segment_means(labels, lab)
    seams = segment_seams(labels, depth, gap=s.edge_band_px, depth_step=s.depth_step_m, convexity=convexity,
                          crease_tol=s.crease_tol)
    crease = convexity
    neighbours: dict[int, list[tuple[int, Seam]]] = {}
    for (a, b), seam in seams.items():
        neighbours.setdefault(a, []).append((b, seam))
        neighbours.setdefault(b, []).append((a, seam))
    by_depth = surface is not None and s.join_other_colours
    shape = _Shape(labels, surface) if by_depth else None
    out = Growth(kept=set(seeds))
    root = {k: k for k in seeds}
    frontier = list(seeds)
    rejected: set[int] = set()

    def continues_surface(nb: int) -> Joined | None:
        touching = [(k, sm.pixels) for k, sm in neighbours[nb] if k in out.kept and len(sm.pixels)]
        if not touching:
            return None
        top_step = abs(shape.top(nb) - max(shape.top(k) for k, _ in touching))
        if top_step >= s.depth_step_m:
            return None
        thinner = min(shape.thickness(nb), max(shape.thickness(k) for k, _ in touching))
        seam = surface.plane_extent(np.concatenate([p for _, p in touching]))
        if seam < s.min_seam_ratio * thinner:
            return None
        rows, cols = shape.boxes[nb]
        sub = labels[rows, cols] == nb
        vs, us = np.nonzero(sub.any(axis=1))[0], np.nonzero(sub.any(axis=0))[0]
        box = (cols.start + int(us[0]), rows.start + int(vs[0]), cols.start + int(us[-1]), rows.start + int(vs[-1]))
        return Joined(nb, int(counts[nb]), box, seam, thinner, top_step)

    boxes = shape.boxes if shape is not None else find_objects(labels + 1)

    def bleeds(nb: int) -> bool:
        return background is not None and bled_onto_background(labels, nb, boxes[nb], background, lab, s, l_weight)

    while frontier:
        cur = frontier.pop()
        for nb, seam in neighbours.get(cur, []):
            if nb in out.kept:
                continue
            tiny = core[nb] <= s.small_segment_px
            close = colour_distance(means[nb][None], means[root[cur]][None], l_weight)[0] < s.colour_tol
            concave = crease is not None and seam.concave_share >= s.max_concave_share
            smooth = seam.step_m < s.depth_step_m and not concave
            if close and (tiny or smooth):
                root[nb] = root[cur]
            elif not tiny and bleeds(nb):
                out.bled_px.append(int(counts[nb]))
                rejected.add(nb)
                continue
            elif crease is not None and smooth and not tiny and s.join_other_colours and \
                    seam.convexity >= -s.other_colour_concavity:
                root[nb] = nb  # another colour on the same smooth surface (a label, a lid's rim)
                out.smooth_px.append(int(counts[nb]))
            elif not tiny and by_depth and not (crease is not None and seam.concave_share >= s.max_part_concave_share) \
                    and seam.continuous_share >= s.min_continuous_share and \
                    (joined := continues_surface(nb)) is not None:
                root[nb] = nb
                out.joined.append(joined)
            else:
                rejected.add(nb)
                continue
            out.kept.add(nb)
            rejected.discard(nb)
            if not tiny:
                frontier.append(nb)
    out.touching_px = [int(counts[r]) for r in rejected - out.kept if core[r] > s.small_segment_px]
    return out
