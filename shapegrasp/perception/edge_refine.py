"""The mask's outline on colour: a stereo depth camera fattens foreground edges (the object's
depth bleeds several pixels onto the table or carpet behind it, and dark or shiny rims have
no depth at all), so depth alone draws the outline too wide at the back and too narrow at
dark rims. OpenCV's GrabCut (colour GMMs of the object and its surroundings, with a
smoothness term) redraws it within a band along the depth mask's outline."""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np


@dataclass
class EdgeRefinement:
    mask: np.ndarray
    removed_px: int  # band pixels coloured like the surroundings (fattened depth)
    added_px: int  # pixels outside the depth mask coloured like the object (no depth, thin rims)


def grabcut_outline(rgb: np.ndarray, mask: np.ndarray, in_points: list[tuple[int, int]], *,
                    background: np.ndarray, keep_out: np.ndarray, band_px: int, iterations: int = 3
                    ) -> EdgeRefinement:
    """Redraw ``mask`` on colour within ``band_px`` of its outline. Sure object: the mask's
    pixels deeper inside than the band (at least its middle third on thin objects) and the
    in-points; sure background: ``background`` (the support plane's pixels) and everything
    farther than the band outside the mask; ``keep_out`` (other objects' regions) is never
    added. The rest is left to GrabCut, run on the mask's box grown by twice the band."""
    if band_px <= 0 or not mask.any():
        return EdgeRefinement(mask, 0, 0)
    h, w = mask.shape
    ys, xs = np.nonzero(mask)
    m = 2 * band_px
    v0, v1, u0, u1 = max(ys.min() - m, 0), min(ys.max() + m + 1, h), max(xs.min() - m, 0), min(xs.max() + m + 1, w)
    sub = mask[v0:v1, u0:u1].astype(np.uint8)
    inside = cv2.distanceTransform(np.pad(sub, 1), cv2.DIST_L2, 5)[1:-1, 1:-1]
    sure_fg = inside > min(band_px, 0.34 * float(inside.max()))
    for u, v in in_points:
        if v0 <= v < v1 and u0 <= u < u1:
            cv2.circle(sure_fg.view(np.uint8), (u - u0, v - v0), 2, 1, -1)
    near = cv2.dilate(sub, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * band_px + 1,) * 2)) > 0
    gc = np.full(sub.shape, cv2.GC_BGD, np.uint8)
    gc[near & ~sub.astype(bool)] = cv2.GC_PR_BGD
    gc[sub.astype(bool)] = cv2.GC_PR_FGD
    gc[background[v0:v1, u0:u1] & ~sure_fg] = cv2.GC_BGD
    gc[keep_out[v0:v1, u0:u1] & ~sub.astype(bool)] = cv2.GC_BGD
    gc[sure_fg] = cv2.GC_FGD
    if not (gc == cv2.GC_BGD).any() and not (gc == cv2.GC_PR_BGD).any():
        return EdgeRefinement(mask, 0, 0)
    bgd, fgd = np.zeros((1, 65), np.float64), np.zeros((1, 65), np.float64)
    img = np.ascontiguousarray(rgb[v0:v1, u0:u1, ::-1])
    try:
        cv2.grabCut(img, gc, None, bgd, fgd, iterations, cv2.GC_INIT_WITH_MASK)
    except cv2.error:  # too few pixels of one kind for its colour model
        return EdgeRefinement(mask, 0, 0)
    fg = (gc == cv2.GC_FGD) | (gc == cv2.GC_PR_FGD)
    out = mask.copy()
    out[v0:v1, u0:u1] = fg
    removed = int((mask & ~out).sum())
    added = int((out & ~mask).sum())
    return EdgeRefinement(out, removed, added)
