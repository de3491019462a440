"""Plain words for a click that is not on an object (shapegrasp/perception/click_checks.py):
an in-point on a plane in view other than the support plane (the floor beyond a table), and
a mask far smaller than anything a gripper could take. On synthetic top-down frames made here:
a table at 0.6 m, the floor 0.4 m lower in the image's bottom-right quadrant, boxes on the table."""
from __future__ import annotations

import logging

import numpy as np
import pytest

from plugins.segmenter.depth_plane import DepthPlaneSegmenter
from shapegrasp.artifacts import CameraIntrinsics
from shapegrasp.errors import InputError
from shapegrasp.perception.click_checks import plane_under_click, small_mask_warning
from shapegrasp.perception.depth_segment import segment_by_depth_plane
from shapegrasp.perception.plane import fit_planes

H, W = 240, 320
K = CameraIntrinsics(fx=300.0, fy=300.0, cx=160.0, cy=120.0)
TABLE_Z, FLOOR_Z = 0.6, 1.0
FLOOR_U, FLOOR_V = 200, 150  # the floor: u >= 200 and v >= 150 (beyond the table's corner)
BOX = (slice(60, 120), slice(40, 100))  # 60 x 60 px (11 cm) box, 5 cm tall
SPECK = (slice(60, 68), slice(140, 148))  # 8 x 8 px (1.5 cm) peg, 3 cm tall
THRESHOLD = 0.008


def two_plane_frame(seed: int = 0):
    """rgb, depth (1 mm noise) and the floor's pixels."""
    rng = np.random.default_rng(seed)
    depth = np.full((H, W), TABLE_Z, np.float32)
    rgb = np.empty((H, W, 3), np.uint8)
    rgb[:] = (150, 130, 110)
    floor = np.zeros((H, W), bool)
    floor[FLOOR_V:, FLOOR_U:] = True
    depth[floor] = FLOOR_Z
    rgb[floor] = (60, 70, 60)
    depth[BOX] = 0.55
    rgb[BOX] = (200, 40, 40)
    depth[SPECK] = 0.57
    rgb[SPECK] = (40, 40, 200)
    depth += rng.normal(0.0, 0.0005, depth.shape).astype(np.float32)
    return rgb, depth, floor


def segment(points, **params):
    rgb, depth, _ = two_plane_frame()
    return segment_by_depth_plane(rgb, depth, K, points, DepthPlaneSegmenter.Params(**params))


@pytest.fixture(scope="module")
def planes():
    _, depth, _ = two_plane_frame()
    planes = fit_planes(depth, K, threshold=THRESHOLD)
    assert len(planes) == 2
    # largest first: the table (plane 1) at 0.6 m, then the floor (plane 2) at 1.0 m, both facing the camera
    assert planes[0].coefficients[3] == pytest.approx(TABLE_Z, abs=0.005)
    assert planes[1].coefficients[3] == pytest.approx(FLOOR_Z, abs=0.005)
    return planes


def test_a_click_on_the_floor_is_on_plane_2(planes):
    _, depth, _ = two_plane_frame()
    assert plane_under_click(planes, planes[0], depth, K, 260, 200, THRESHOLD) == 2
    assert plane_under_click(planes, planes[0], depth, K, FLOOR_U, FLOOR_V, THRESHOLD) == 2


def test_a_click_on_the_support_plane_or_an_object_is_on_no_other_plane(planes):
    _, depth, _ = two_plane_frame()
    assert plane_under_click(planes, planes[0], depth, K, 20, 200, THRESHOLD) is None  # the table itself
    assert plane_under_click(planes, planes[0], depth, K, 70, 90, THRESHOLD) is None  # the box, 5 cm up
    # with the floor as the support plane, a click on the table is on plane 1
    assert plane_under_click(planes, planes[1], depth, K, 20, 200, THRESHOLD) == 1


def test_a_click_without_depth_is_on_no_plane(planes):
    _, depth, _ = two_plane_frame()
    depth[190:210, 250:270] = np.nan
    assert plane_under_click(planes, planes[0], depth, K, 260, 200, THRESHOLD) is None


def test_small_mask_warning_for_a_speck_at_0_6_m():
    k = CameraIntrinsics(fx=600.0, fy=600.0, cx=160.0, cy=120.0)  # 1 mm a pixel at 0.6 m
    depth = np.full((H, W), 0.6, np.float32)
    speck = np.zeros((H, W), bool)
    speck[100:110, 100:110] = True  # 1 x 1 cm
    warning = small_mask_warning(speck, depth, k, 3.0)
    assert warning is not None
    assert warning.startswith("warning: the mask is only 100 px, about 1.0 cm^2 at 0.60 m")
    assert "min_object_area_cm2=3" in warning
    hand_sized = np.zeros((H, W), bool)
    hand_sized[60:160, 100:200] = True  # 10 x 10 cm
    assert small_mask_warning(hand_sized, depth, k, 3.0) is None
    assert small_mask_warning(speck, depth, k, 0.5) is None  # 1 cm^2 is enough under a lower bound
    no_depth = np.full((H, W), np.nan, np.float32)
    assert small_mask_warning(speck, no_depth, k, 3.0) is None


def test_a_lone_click_on_the_floor_says_it_is_not_on_the_support_plane():
    """The floor pixel at the table's inner corner: the table holds most of the 5x5 window
    around it, so the table is the support plane, and the pixel itself lies on the floor."""
    with pytest.raises(InputError) as err:
        segment([(FLOOR_U, FLOOR_V)])
    message = str(err.value)
    assert "\n" not in message
    assert message == (f"in-point [{FLOOR_U}, {FLOOR_V}] is on a plane in view that is not the support plane "
                       f"(plane 2 of 2: the floor, a carpet or another surface), not on an object: click on the "
                       f"object (or give scene.mask=...)")


def test_a_floor_click_beside_a_click_on_the_box_is_ignored_with_the_reason():
    res = segment([(70, 90), (FLOOR_U, FLOOR_V)])
    box = np.zeros((H, W), bool)
    box[BOX] = True
    assert (res.mask & box).sum() > 0.95 * box.sum() and (res.mask & ~box).sum() < 0.1 * box.sum()
    ignored = [n for n in res.notes if n.startswith("ignored in-point(s)")]
    assert ignored == [f"ignored in-point(s) [{FLOOR_U}, {FLOOR_V}] is on a plane in view that is not the "
                       f"support plane (plane 2 of 2: the floor, a carpet or another surface), not on an object"]
    assert not any(n.startswith("warning:") for n in res.notes)  # 11 cm box: no small-mask warning


def test_a_click_on_a_speck_gives_a_mask_with_a_small_mask_warning(caplog):
    with caplog.at_level(logging.WARNING, logger="shapegrasp.perception.depth_segment"):
        res = segment([(144, 64)])
    speck = np.zeros((H, W), bool)
    speck[SPECK] = True
    assert (res.mask & speck).sum() > 0.8 * speck.sum() and (res.mask & ~speck).sum() < 0.5 * speck.sum()
    # 8 x 8 px at 0.57 m with fx 300: about 2.3 cm^2 < min_object_area_cm2 = 3
    assert res.notes[0].startswith(f"warning: the mask is only {int(res.mask.sum())} px, about ")
    assert "cm^2 at 0.57 m (< min_object_area_cm2=3)" in res.notes[0]
    assert [r.getMessage() for r in caplog.records if r.levelno == logging.WARNING] == [res.notes[0]]
    quiet = segment([(144, 64)], min_object_area_cm2=1.0)
    assert not any(n.startswith("warning:") for n in quiet.notes)
