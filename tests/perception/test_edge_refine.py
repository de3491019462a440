"""The mask's outline redrawn on colour (shapegrasp/perception/edge_refine.py, GrabCut in a band
along the depth mask's edge): a depth mask fattened past the object onto the table (a stereo
camera's bled depth) is drawn back to the object, a mask short of the object's rim (no depth on
a dark rim) is grown to it, the in-points always stay in and ``keep_out`` is never added.

The image is made here: a red disc with a tab on a wood-coloured table, colour noise 6/255."""
from __future__ import annotations

import cv2
import numpy as np
import pytest
from support.perception_frames import iou

from shapegrasp.perception.edge_refine import grabcut_outline

H, W = 240, 320
VV, UU = np.mgrid[0:H, 0:W]
OBJECT = ((UU - 160) ** 2 + (VV - 120) ** 2 <= 45 ** 2) | ((UU >= 200) & (UU < 250) & (VV >= 100) & (VV < 130))
CENTRE = (160, 120)
NOTHING = np.zeros((H, W), bool)


def image(seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    rgb = np.empty((H, W, 3), np.float32)
    rgb[:] = (150, 130, 110)
    rgb[OBJECT] = (200, 40, 40)
    return np.clip(rgb + rng.normal(0.0, 6.0, rgb.shape), 0, 255).astype(np.uint8)


def grown(mask: np.ndarray, px: int) -> np.ndarray:
    disc = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * abs(px) + 1,) * 2)
    op = cv2.dilate if px > 0 else cv2.erode
    return op(np.pad(mask, 1).astype(np.uint8), disc)[1:-1, 1:-1] > 0


FAT = grown(OBJECT, 5)  # the depth mask: 5 px past the object all round
IN_BAND = (252, 115)  # an in-point on the table in that band, 3 px right of the tab


def test_a_fattened_mask_is_drawn_back_to_the_object():
    assert iou(FAT, OBJECT) < 0.85
    ref = grabcut_outline(image(), FAT, [CENTRE], background=~FAT, keep_out=NOTHING, band_px=8)
    assert iou(ref.mask, OBJECT) > 0.97 and iou(ref.mask, OBJECT) > iou(FAT, OBJECT) + 0.1
    assert ref.removed_px == int((FAT & ~ref.mask).sum()) > 0.9 * (FAT & ~OBJECT).sum()
    assert ref.added_px == int((ref.mask & ~FAT).sum()) == 0
    assert ref.mask[CENTRE[1], CENTRE[0]]


@pytest.mark.parametrize("seed", [1, 2])
def test_an_in_point_in_the_fattened_band_stays_in_the_mask(seed):
    u, v = IN_BAND
    assert FAT[v, u] and not OBJECT[v, u]
    rgb = image(seed)
    without = grabcut_outline(rgb, FAT, [CENTRE], background=~FAT, keep_out=NOTHING, band_px=8)
    assert not without.mask[v, u]  # table-coloured: GrabCut alone takes it off
    ref = grabcut_outline(rgb, FAT, [CENTRE, IN_BAND], background=~FAT, keep_out=NOTHING, band_px=8)
    assert ref.mask[v, u] and ref.mask[CENTRE[1], CENTRE[0]]
    assert iou(ref.mask, OBJECT) > iou(FAT, OBJECT)


def test_a_mask_short_of_a_rim_without_depth_grows_to_it():
    thin = grown(OBJECT, -3)  # no depth on the outer 3 px
    ref = grabcut_outline(image(), thin, [CENTRE], background=~grown(OBJECT, 1), keep_out=NOTHING, band_px=8)
    assert iou(ref.mask, OBJECT) > 0.97 and iou(ref.mask, OBJECT) > iou(thin, OBJECT) + 0.05
    assert ref.added_px > 0.9 * (OBJECT & ~thin).sum() and ref.removed_px == 0


def test_keep_out_is_never_added():
    thin = grown(OBJECT, -3)
    keep_out = OBJECT & ~thin & (UU > 160)  # say the rim's right half were another object's region
    ref = grabcut_outline(image(), thin, [CENTRE], background=~grown(OBJECT, 1), keep_out=keep_out, band_px=8)
    assert (ref.mask & keep_out).sum() == 0
    assert (ref.mask & OBJECT & ~thin & (UU < 160)).sum() > 0.9 * (OBJECT & ~thin & (UU < 160)).sum()


def test_band_0_or_an_empty_mask_leaves_the_mask_as_it_is():
    ref = grabcut_outline(image(), FAT, [CENTRE], background=~FAT, keep_out=NOTHING, band_px=0)
    assert (ref.mask == FAT).all() and ref.removed_px == ref.added_px == 0
    empty = grabcut_outline(image(), NOTHING, [CENTRE], background=~FAT, keep_out=NOTHING, band_px=8)
    assert not empty.mask.any()
