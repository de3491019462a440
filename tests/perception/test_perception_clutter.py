"""Touching neighbours rendered in SAPIEN (tests/perception/perception_renders.py, stereo
occlusion and range noise), seen 30-75 degrees above the table: the depth_plane mask keeps to
the clicked object. IoU against the rendered object and leak (the share of the mask lying on
the other objects) are printed for every case (pytest -s) and bounded. The cases that fail
today (same-colour touching objects merge, issue 20) are strict xfails: KNOWN_LIMITATIONS."""
from __future__ import annotations

import numpy as np
import pytest
from perception_renders import DARK_BLUE, ORANGE, _quat_xyzw, box_object, in_point, mug_spec, render
from support.perception_frames import iou

from plugins.segmenter.depth_plane import DepthPlaneSegmenter
from shapegrasp.perception.depth_segment import segment_by_depth_plane
from shapegrasp.sim.object_spec import ObjectSpec, PartSpec

ORANGE_2 = (0.85, 0.47, 0.10)  # a similar orange: another brand's tin next to an orange box
GREY_BOX = (0.55, 0.55, 0.58)


def can_spec(name: str, radius: float, half_height: float, color) -> ObjectSpec:
    return ObjectSpec(object_id=name, category="can", parts=[
        PartSpec(name="body", shape="cylinder", size=(radius, half_height), position=(0.0, 0.0, half_height),
                 rotation_xyzw=_quat_xyzw("y", -90.0), color=color)])


def scene(name: str):
    """(objects, the clicked object's number): always object 1, touching object 2."""
    if name == "two_mugs_same_colour":  # bodies 8 cm wide, centres 8.2 cm apart: touching
        return [(mug_spec(DARK_BLUE), (0.0, 0.0, 0.0), 90.0), (mug_spec(DARK_BLUE), (0.0, 0.082, 0.0), 90.0)]
    if name == "can_against_box_similar_colour":
        return [(can_spec("can", 0.035, 0.06, ORANGE_2), (0.0, 0.0, 0.0), 0.0),
                (box_object("box", (0.04, 0.05, 0.035), ORANGE), (0.076, 0.0, 0.0), 0.0)]
    if name == "tall_box_against_low_box_same_colour":  # flush along a face, tops 4 cm apart
        return [(box_object("tall", (0.035, 0.035, 0.055), GREY_BOX), (0.0, 0.0, 0.0), 0.0),
                (box_object("low", (0.035, 0.05, 0.035), GREY_BOX), (0.071, 0.0, 0.0), 0.0)]
    raise ValueError(name)


SCENES = ["two_mugs_same_colour", "can_against_box_similar_colour", "tall_box_against_low_box_same_colour"]


@pytest.fixture(scope="module", params=[(sc, el) for sc in SCENES for el in (30.0, 50.0, 75.0)],
                ids=lambda p: f"{p[0]}-{p[1]:.0f}deg")
def case(request):
    name, elevation = request.param
    r = render(scene(name), view="oblique", elevation_deg=elevation, azimuth_deg=200.0, target=(0.035, 0.04, 0.03))
    assert (r.mask(1).sum() > 800) and (r.mask(2).sum() > 800), "both objects in view"
    res = segment_by_depth_plane(r.rgb, r.depth, r.intrinsics, [in_point(r, 1, 1)], DepthPlaneSegmenter.Params())
    score_iou = iou(res.mask, r.mask(1))
    leak = float((res.mask & (r.object_ids > 1)).sum()) / max(int(res.mask.sum()), 1)
    print(f"\n{name} at {elevation:.0f} deg: IoU {score_iou:.3f}, leak {leak:.3f}")
    return name, elevation, r, res, score_iou, leak


# (test, scene, elevation) -> the leak measured: same-colour touching objects merge (issue 20);
# strict, so a case that starts passing fails the run and its entry must go
KNOWN_LIMITATIONS = {
    ("mask", "two_mugs_same_colour", 30.0): 0.47,
    ("mask", "two_mugs_same_colour", 50.0): 0.51,
    ("mask", "two_mugs_same_colour", 75.0): 0.53,
    ("mask", "tall_box_against_low_box_same_colour", 30.0): 0.15,
    ("notes", "two_mugs_same_colour", 50.0): 0.51,
    ("notes", "two_mugs_same_colour", 75.0): 0.53,
    ("notes", "tall_box_against_low_box_same_colour", 30.0): 0.15,
}


def _known_limitation(request, test: str, name: str, elevation: float) -> None:
    leak = KNOWN_LIMITATIONS.get((test, name, elevation))
    if leak is not None:
        request.node.add_marker(pytest.mark.xfail(strict=True, reason=(
            f"known limitation, issue 20: same-colour touching objects merge (measured leak {leak:.2f})")))


def _touching(r) -> int:
    """Pixels of object 2 within 2 px of object 1 in the image."""
    import cv2

    near = cv2.dilate(r.mask(1).astype(np.uint8), np.ones((5, 5), np.uint8)) > 0
    return int((near & r.mask(2)).sum())


def test_the_neighbours_touch_in_the_image(case):
    _, _, r, _, _, _ = case
    assert _touching(r) > 20


def test_the_mask_keeps_to_the_clicked_object(case, request):
    name, elevation, r, res, score_iou, leak = case
    _known_limitation(request, "mask", name, elevation)
    assert leak <= 0.05, f"{name} at {elevation}: {leak:.1%} of the mask on the neighbour"
    assert score_iou >= 0.85, f"{name} at {elevation}: IoU {score_iou:.3f}"


def test_the_notes_say_what_was_left_out(case, request):
    name, elevation, _, res, _, _ = case
    _known_limitation(request, "notes", name, elevation)
    assert any("cut off" in n or "other region(s) stand above the plane" in n for n in res.notes)
