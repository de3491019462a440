"""Weight-free object segmentation: remove the support plane, keep the coherent regions that
hold the in-points and the regions that continue them (same colour, or another colour
joined without a depth edge: :func:`shapegrasp.perception.seams.grow_object`), refine the
edges on colour (SPEC step 2's offline default).

The settings ``s``, each with its default, are :class:`.depth_plane_settings.DepthPlaneSettings`
(the ``depth_plane`` segmenter plugin's ``Params``).
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, field

import cv2
import numpy as np

from ..artifacts import CameraIntrinsics
from ..errors import InputError
from .click_checks import plane_under_click, small_mask_warning
from .depth_plane_settings import DepthPlaneSettings
from .edge_refine import grabcut_outline
from .flat_seed import flat_region
from .plane import PlaneFit, fit_planes, height_map, support_plane_under
from .regions import (
    check_mask_area,
    coherent_segments,
    colour_distance,
    core_sizes,
    edge_barrier,
    fill_holes,
    keep_blobs_with_points,
    lab_image,
    segment_at,
    segment_means,
)
from .seams import Surface, grow_object
from .surface import concave_crease_lines, convexity, depth_steps, grazing, point_map, surface_normals


@dataclass
class SegmentResult:
    mask: np.ndarray
    method: str
    notes: list[str] = field(default_factory=list)
    plane: PlaneFit | None = None


def _seed_labels(labels, in_points, radius, what_is_there) -> tuple[set[int], list[str]]:
    """The segments at the in-points. For an in-point on none, ``what_is_there(u, v)`` says why,
    or returns "" after it has made a segment there (a flat object lying on the plane)."""
    seeds: set[int] = set()
    problems: list[str] = []
    for u, v in in_points:
        k = segment_at(labels, u, v, radius)
        if k is None:
            why = what_is_there(u, v)
            k = None if why else segment_at(labels, u, v, radius)
            if k is None:
                problems.append(f"[{u}, {v}] {why}")
                continue
        seeds.add(k)
    return seeds, problems


def _grow_fringe(mask: np.ndarray, allowed: np.ndarray, lab: np.ndarray, object_colours: np.ndarray,
                 competitors: np.ndarray, s: DepthPlaneSettings) -> tuple[np.ndarray, int]:
    """Extend the mask over neighbouring ``allowed`` pixels (no depth, flying pixels, blurred
    edges) whose colour is nearer the object's colours than the background's and the other
    objects' (``competitors``, (k, 3)). Works in the mask's box grown by the iterations."""
    out = mask.copy()
    ys, xs = np.nonzero(mask)
    if len(ys) == 0 or s.grow_invalid_iters == 0:
        return out, 0
    m = s.grow_invalid_iters + 1
    box = (slice(max(ys.min() - m, 0), ys.max() + m + 1), slice(max(xs.min() - m, 0), xs.max() + m + 1))
    sub = lab[box]
    d_obj = np.min([colour_distance(sub, c[None, None, :], s.colour_l_weight) for c in object_colours], axis=0)
    close = allowed[box] & (d_obj < 2 * s.colour_tol)
    for c in competitors:
        close &= d_obj < colour_distance(sub, c[None, None, :], s.colour_l_weight)
    grown_box = out[box]
    kernel = np.ones((3, 3), np.uint8)
    for _ in range(s.grow_invalid_iters):
        grown = (cv2.dilate(grown_box.astype(np.uint8), kernel) > 0) & close & ~grown_box
        if not grown.any():
            break
        grown_box |= grown
    return out, int(out.sum() - mask.sum())


def fill_depth_gaps(depth: np.ndarray, iterations: int = 2, min_neighbours: int = 3) -> np.ndarray:
    """Fill no-depth pixels with the median of their valid 3x3 neighbours (when at least
    ``min_neighbours`` are valid), ``iterations`` times: closes scattered dropouts only."""
    out = depth.astype(np.float32).copy()
    h, w = out.shape
    for _ in range(iterations):
        gaps = ~np.isfinite(out)
        if not gaps.any():
            break
        pad = np.pad(out, 1, constant_values=np.nan)
        stack = np.sort(np.stack([pad[dy:dy + h, dx:dx + w][gaps] for dy in range(3) for dx in range(3)]), axis=0)
        count = np.isfinite(stack).sum(axis=0)  # NaNs sort last: the median of the first ``count``
        cols = np.arange(stack.shape[1])
        lo, hi = np.maximum(count - 1, 0) // 2, count // 2
        med = 0.5 * (stack[lo, cols] + stack[np.minimum(hi, 8), cols])
        out[gaps] = np.where(count >= min_neighbours, med, np.nan)
    return out


def _check_area(mask: np.ndarray, s: DepthPlaneSettings, how: str) -> None:
    check_mask_area(mask, min_area_px=s.min_area_px, max_area_fraction=s.max_area_fraction,
                    what=f"the object mask from {how}",
                    hint="move the in-points onto the object or lower segmenter.min_area_px")


def _refine(mask: np.ndarray, labels: np.ndarray, kept: set[int], lab: np.ndarray, allowed: np.ndarray,
            extra_competitors: list[np.ndarray], s: DepthPlaneSettings) -> tuple[np.ndarray, np.ndarray, int]:
    """Grow the kept segments over edge bands and pixels without depth, coloured like them and
    unlike the other regions. Returns (mask, other big regions, pixels added)."""
    sizes = core_sizes(labels)  # thin fringes (blurred edges, flying pixels) have no core
    big = sizes > s.small_segment_px
    others = [k for k in np.nonzero(big)[0] if k not in kept]
    big_other = np.isin(labels, others)
    means = segment_means(labels, lab)
    colours = [means[k] for k in sorted(kept) if big[k]] or [lab[mask].mean(axis=0)]
    competitors = np.array([means[k] for k in others] + list(extra_competitors)).reshape(-1, 3)
    grown_mask, grown = _grow_fringe(mask, allowed & ~big_other, lab, np.array(colours), competitors, s)
    return grown_mask, big_other, grown


def _surface_barrier(depth: np.ndarray, intrinsics: CameraIntrinsics, candidate: np.ndarray, s: DepthPlaneSettings
                     ) -> tuple[np.ndarray, np.ndarray | None, str]:
    """The local convexity map (:func:`shapegrasp.perception.surface.convexity`; None without
    surface cues), the pixels no region may cross besides depth steps (concave creases when
    ``crease_cuts_regions``: two convex surfaces meeting, objects touching or standing on each
    other; surfaces seen edge-on when ``edge_on_cuts_regions``: flying pixels) and a note."""
    cues = (f"depth steps over {s.depth_step_m * 1000:.0f} mm + {s.depth_noise_per_m2 * 1000:.0f} mm x z^2"
            + (", colour edges" if s.split_on_colour else ""))
    barrier = np.zeros_like(candidate)
    if not s.surface_cues:
        return barrier, None, cues
    pts = point_map(depth, intrinsics)
    normals = surface_normals(depth, intrinsics, span_px=s.normal_span_px, where=candidate)
    conv = convexity(pts, normals, span=s.normal_span_px)
    crease = concave_crease_lines(conv, s.crease_tol) & candidate
    cues += f"; joins judged on the local convexity ({int(crease.sum())} px on concave creases)"
    if s.crease_cuts_regions:
        barrier |= crease
        cues += ", which also cut regions"
    if s.edge_on_cuts_regions:
        edge_on = grazing(pts, normals, min_cos=s.grazing_cos) & candidate
        barrier |= edge_on
        cues += f", surfaces seen edge-on cut regions ({int(edge_on.sum())} px)"
    return barrier, conv, cues


def segment_by_colour(rgb: np.ndarray, in_points: list[tuple[int, int]], s: DepthPlaneSettings) -> SegmentResult:
    """Colour-only region from the in-points (used when there is no valid depth)."""
    lab = lab_image(rgb)
    everything = np.ones(rgb.shape[:2], bool)
    barrier = edge_barrier(lab, None, colour_tol=s.colour_tol, depth_step=np.inf, l_weight=1.0)
    labels = coherent_segments(~barrier, lab, None, colour_tol=s.colour_tol, depth_step=np.inf, l_weight=1.0)
    seeds, problems = _seed_labels(labels, in_points, s.seed_radius_px, lambda u, v: "is on a colour edge")
    if not seeds:
        raise InputError(f"in-point {problems[0]}: click inside the object")
    kept = grow_object(labels, seeds, lab, None, None, s, 1.0).kept
    mask = np.isin(labels, sorted(kept))
    mask, _, _ = _refine(mask, labels, kept, lab, everything, [], s)
    mask, _ = fill_holes(mask, max_area=max(s.max_hole_px, int(0.05 * mask.sum())))
    mask, notes = keep_blobs_with_points(mask, in_points, s.seed_radius_px, what="colour region")
    _check_area(mask, s, "colour-only segmentation")
    notes.insert(0, "no valid depth: segmented on colour only, growing from the in-points; "
                    "the 3D branch will be unavailable")
    return SegmentResult(mask=mask, method="depth_plane/colour_only", notes=notes)


def segment_by_depth_plane(rgb: np.ndarray, depth: np.ndarray, intrinsics: CameraIntrinsics,
                           in_points: list[tuple[int, int]], s: DepthPlaneSettings, *, seed: int = 0) -> SegmentResult:
    """Support-plane removal + the colour/depth-coherent region holding the in-points."""
    valid = np.isfinite(depth)
    if valid.mean() < s.min_valid_depth_fraction:
        res = segment_by_colour(rgb, in_points, s)
        res.notes[0] = (f"only {valid.mean():.1%} of the pixels have valid depth "
                        f"(< min_valid_depth_fraction={s.min_valid_depth_fraction}): " + res.notes[0])
        return res
    notes: list[str] = []
    planes = fit_planes(depth, intrinsics, threshold=s.plane_threshold_m, max_planes=s.max_planes,
                        min_fraction=s.min_plane_fraction, seed=seed)
    plane, plane_why = support_plane_under(planes, depth, intrinsics, in_points, threshold=s.plane_threshold_m,
                                           max_height_m=s.max_object_height_m, below_tol_m=s.min_height_m,
                                           window_m=s.support_window_m, min_window_share=s.min_support_share)
    lab = lab_image(rgb)
    depth = fill_depth_gaps(depth)  # for segmenting only: scattered dropouts must not cut regions apart
    valid = np.isfinite(depth)
    if plane is not None:
        height = height_map(depth, intrinsics, plane)
        candidate = valid & (height > s.min_height_m)
        on_plane = valid & (np.abs(height) <= s.min_height_m)
        notes.append(f"support plane removed (RANSAC, {len(planes)} plane(s) in view; {plane_why}; inliers within "
                     f"{s.plane_threshold_m * 1000:.0f} mm)")
    else:
        height = depth.astype(np.float32)
        candidate = valid.copy()
        on_plane = np.zeros_like(valid)
        notes.append(f"no support plane under the in-points ({plane_why}): segmented on depth continuity "
                     f"and colour only")
    # continuity in camera depth (a face behind another at the same height is apart in depth)
    depth_edge = depth_steps(depth, s.depth_step_m, s.depth_noise_per_m2)
    barrier, conv, cues = _surface_barrier(depth, intrinsics, candidate, s)
    barrier |= depth_edge
    if s.split_on_colour:
        barrier |= edge_barrier(lab, None, colour_tol=s.colour_tol, depth_step=s.depth_step_m,
                                l_weight=s.colour_l_weight)
    labels = coherent_segments(candidate & ~barrier, lab, depth,
                               colour_tol=s.colour_tol if s.split_on_colour else np.inf,
                               depth_step=s.depth_step_m, l_weight=s.colour_l_weight)
    notes.append("regions: " + cues)
    flat_px = 0

    def what_is_there(u: int, v: int) -> str:
        nonlocal flat_px
        if on_plane[v, u]:
            region, why = flat_region(u, v, lab, valid, height, on_plane, depth_edge, s)
            if region is None:
                return why
            new = region & (labels < 0)
            labels[new] = labels.max() + 1  # the flat object's pixels near the plane become a segment
            flat_px += int(new.sum())
            return ""
        if not valid[v, u]:
            return "has no valid depth around it"
        other = plane_under_click(planes, plane, depth, intrinsics, u, v, s.plane_threshold_m)
        if other is not None:
            return (f"is on a plane in view that is not the support plane (plane {other} of {len(planes)}: "
                    f"the floor, a carpet or another surface), not on an object")
        return "is not on an object above the support plane"

    seeds, problems = _seed_labels(labels, in_points, s.seed_radius_px, what_is_there)
    if not seeds:
        raise InputError(f"in-point {problems[0]}: click on the object (or give scene.mask=...)")
    if problems:
        notes.append("ignored in-point(s) " + "; ".join(problems))
    if flat_px:
        notes.append(f"an in-point is on a flat object lying on the plane (within min_height_m): took its "
                     f"colour region there ({flat_px} px)")
    surface = Surface(depth, height, intrinsics, plane.coefficients[:3]) if plane is not None else None
    growth = grow_object(labels, seeds, lab, depth, surface, s, s.colour_l_weight, convexity=conv,
                         background=valid & ~candidate if plane is not None else None)
    kept = growth.kept
    mask = np.isin(labels, sorted(kept))
    if growth.joined:
        notes.append(f"joined {len(growth.joined)} region(s) of another colour that continue the object's surface "
                     f"(join_other_colours): " + "; ".join(j.describe(s.min_seam_ratio) for j in growth.joined))
    if growth.smooth_px:
        notes.append(f"joined {len(growth.smooth_px)} region(s) of another colour ({sum(growth.smooth_px)} px) that "
                     f"continue the object's surface: no depth step and no concave crease at the seam")
    if growth.bled_px:
        notes.append(f"left out {len(growth.bled_px)} region(s) of another colour ({sum(growth.bled_px)} px) that "
                     f"continue the table or floor next to them in colour: depth bled onto them past the "
                     f"object's edge")
    if growth.touching_px:
        notes.append(f"cut off {len(growth.touching_px)} adjacent region(s) "
                     f"({sum(growth.touching_px)} px: a depth edge, a concave crease or a narrow contact) as "
                     f"not the target; "
                     f"add an in-point on any that belong to it")
    background = [lab[on_plane].mean(axis=0)] if on_plane.any() else []
    with np.errstate(invalid="ignore"):  # the edge growth never takes pixels lying on the table
        fringe = (~(valid & (np.abs(height) < s.fringe_min_height_m)) if plane is not None and not flat_px
                  else np.ones_like(valid))
    mask, big_other, grown = _refine(mask, labels, kept, lab, fringe, background, s)
    mask, filled = fill_holes(mask, fillable=~on_plane, max_area=s.max_hole_px)
    if grown or filled:
        notes.append(f"added {grown} px along the edges or without depth (coloured like the object) "
                     f"and {filled} px of small holes")
    if s.edge_refine_px:
        ref = grabcut_outline(rgb, mask, in_points, background=on_plane, keep_out=big_other & ~mask,
                              band_px=s.edge_refine_px)
        mask = ref.mask
        notes.append(f"outline redrawn on colour within {s.edge_refine_px} px (GrabCut): took off {ref.removed_px} px "
                     f"coloured like the surroundings (depth bleeding past the edge), added {ref.added_px} px "
                     f"coloured like the object")
    mask, blob_notes = keep_blobs_with_points(mask, in_points, s.seed_radius_px, what="object region")
    notes += blob_notes
    _, _, stats, _ = cv2.connectedComponentsWithStats((big_other & ~mask).astype(np.uint8))
    n_other = int((stats[1:, cv2.CC_STAT_AREA] >= s.min_area_px).sum())
    if n_other:
        notes.append(f"{n_other} other region(s) stand above the plane and were left out (other objects, "
                     f"or parts of the target beyond a depth edge: put an in-point on each part)")
    _check_area(mask, s, "depth_plane segmentation")
    if (warning := small_mask_warning(mask, depth, intrinsics, s.min_object_area_cm2)) is not None:
        logging.getLogger(__name__).warning(warning)
        notes.insert(0, warning)
    return SegmentResult(mask=mask, method="depth_plane", notes=notes, plane=plane)
