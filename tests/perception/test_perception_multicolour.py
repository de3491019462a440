"""Multi-colour objects rendered in SAPIEN (tests/perception/perception_renders.py): the
depth_plane segmenter keeps regions of another colour joined to the in-points' regions
without a depth edge, and leaves out neighbours beyond a depth edge."""
from __future__ import annotations

import numpy as np
import pytest
from perception_renders import (
    BLACK,
    DARK_BLUE,
    DARK_TABLE,
    GREY,
    ORANGE,
    box_object,
    drill_spec,
    in_point,
    mug_spec,
    render,
)
from support.perception_frames import iou

from plugins.segmenter.depth_plane import DepthPlaneSegmenter
from shapegrasp.perception.depth_segment import segment_by_depth_plane

VIEWS = ["top", "oblique"]


def segment(r, points, **params):
    return segment_by_depth_plane(r.rgb, r.depth, r.intrinsics, points, DepthPlaneSegmenter.Params(**params))


def joined_notes(res) -> list[str]:
    return [n for n in res.notes if n.startswith("joined ") and "of another colour" in n]


@pytest.mark.parametrize("view", VIEWS)
def test_drill_orange_body_black_grip_orange_battery_from_orange_in_points(view):
    r = render([(drill_spec(body=ORANGE, grip=BLACK, battery=ORANGE), (0.0, 0.0, 0.0), 0.0)], view=view)
    res = segment(r, [in_point(r, 1, 1), in_point(r, 1, 3)])  # body and battery only
    assert iou(res.mask, r.mask(1)) >= 0.95
    grip = r.part(1, 2)
    assert (res.mask & grip).sum() > 0.95 * grip.sum()
    notes = joined_notes(res)
    assert len(notes) == 1 and notes[0].startswith("joined 1 region(s)") and "no depth edge" in notes[0]


@pytest.mark.parametrize("view", VIEWS)
def test_three_colour_drill_from_one_in_point_on_the_body(view):
    r = render([(drill_spec(body=ORANGE, grip=BLACK, battery=GREY), (0.0, 0.0, 0.0), 0.0)], view=view)
    res = segment(r, [in_point(r, 1, 1)])
    assert iou(res.mask, r.mask(1)) >= 0.95
    for part in (2, 3):
        assert (res.mask & r.part(1, part)).sum() > 0.95 * r.part(1, part).sum()
    assert joined_notes(res)[0].startswith("joined 2 region(s)")


@pytest.mark.parametrize("view", VIEWS)
def test_dark_handle_on_a_dark_table_stays_attached_to_its_mug(view):
    yaw = 110.0 if view == "oblique" else 0.0  # the handle seen side-on, not hidden behind the mug
    r = render([(mug_spec(body=DARK_BLUE, handle=BLACK), (0.0, 0.0, 0.0), yaw)], view=view, table_color=DARK_TABLE)
    res = segment(r, [in_point(r, 1, 1)])  # on the body only
    assert iou(res.mask, r.mask(1)) >= 0.95
    handle = r.mask(1) & (r.part_ids > 1)
    assert handle.sum() > 200 and (res.mask & handle).sum() > 0.9 * handle.sum()
    assert len(joined_notes(res)) == 1
    assert (res.mask & (r.object_ids == 0)).sum() < 0.03 * res.mask.sum()  # the dark table stays out


@pytest.mark.parametrize("view", VIEWS)
@pytest.mark.parametrize("colour", [ORANGE, GREY], ids=["same_colour", "other_colour"])
def test_neighbours_touching_the_drill_beyond_a_depth_edge_are_left_out(view, colour):
    """A low box flush against the battery (of the drill's colour or not) and a tall grey box
    against the body: both touch the drill on the table, a depth edge separates them."""
    r = render([(drill_spec(), (0.0, 0.0, 0.0), 0.0),
                (box_object("low", (0.04, 0.025, 0.012), colour), (0.055, -0.155, 0.0), 0.0),
                (box_object("tall", (0.04, 0.04, 0.05), GREY), (0.0, 0.07, 0.0), 0.0)], view=view)
    for k in (2, 3):  # they do touch it in the image
        near = np.zeros_like(r.mask(1))
        vs, us = np.nonzero(r.mask(1))
        near[np.clip(vs + 2, 0, near.shape[0] - 1), us] = near[np.clip(vs - 2, 0, near.shape[0] - 1), us] = True
        near[vs, np.clip(us + 2, 0, near.shape[1] - 1)] = near[vs, np.clip(us - 2, 0, near.shape[1] - 1)] = True
        assert (near & r.mask(k)).sum() > 20
    res = segment(r, [in_point(r, 1, 1), in_point(r, 1, 3)])
    assert iou(res.mask, r.mask(1)) >= 0.95
    for k in (2, 3):
        assert (res.mask & r.mask(k)).sum() < 0.02 * r.mask(k).sum()
    assert len(joined_notes(res)) == 1  # the grip, and nothing else
    assert any("other region(s) stand above the plane" in n for n in res.notes)


def test_without_joining_other_colours_the_grip_is_left_out():
    r = render([(drill_spec(), (0.0, 0.0, 0.0), 0.0)], view="top")
    res = segment(r, [in_point(r, 1, 1), in_point(r, 1, 3)], join_other_colours=False)
    grip = r.part(1, 2)
    assert (res.mask & grip).sum() < 0.1 * grip.sum()
    assert not joined_notes(res)
