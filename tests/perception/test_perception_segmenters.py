"""Segmenters: depth_plane on the sample and a cluttered frame, the given-mask paths, and
every bad input as its own test."""
from __future__ import annotations

import numpy as np
import pytest
from support.perception_frames import iou

from shapegrasp.artifacts import Observation
from shapegrasp.errors import InputError
from shapegrasp.io import make_observation


def obs_of(frame, in_points, **kw) -> Observation:
    fields = dict(rgb=frame.rgb, depth=frame.depth, intrinsics=frame.intrinsics,
                  in_points=[tuple(p) for p in in_points], object_name="hammer", task="hand over")
    fields.update(kw)
    return make_observation(**fields)


def segment(build, obs, option="depth_plane", **params):
    """The segmenter's mask, the segmenter built as a run builds it."""
    out = build("segmenter", option, **params).run(observation=obs)
    return out["mask"] if isinstance(out, dict) else out


def test_sample_segmentation_matches_ground_truth(build, hammer):
    frame, request = hammer
    m = segment(build, obs_of(frame, request["in_points"]))
    assert m.method == "depth_plane"
    assert iou(m.mask, frame.mask(1)) >= 0.9
    assert any("support plane removed" in n for n in m.notes)


def test_bundled_sample_segmentation(build):

    obs = build("scene", "sample").run()
    m = segment(build, obs)
    assert iou(m.mask, obs.ground_truth.part_ids > 0) >= 0.9


def test_cluttered_frame_touching_object_is_cut_off(build, clutter):
    frame, request = clutter
    m = segment(build, obs_of(frame, request["in_points"]))
    target, touching = frame.mask(1), frame.mask(2)
    assert iou(m.mask, target) >= 0.9
    assert (m.mask & touching).sum() < 0.05 * touching.sum()
    assert any("cut off" in n for n in m.notes)
    assert any("other region" in n for n in m.notes)  # the mug, ball, book were left out
    for other in (3, 4, 5):
        assert not (m.mask & frame.mask(other)).any()


@pytest.mark.parametrize("seed", [2, 7])
def test_cluttered_frame_other_noise_seeds(build, seed):
    from shapegrasp.perception.synthetic import cluttered_frame

    frame, request = cluttered_frame(seed=seed)
    m = segment(build, obs_of(frame, request["in_points"]))
    assert iou(m.mask, frame.mask(1)) >= 0.9


@pytest.mark.parametrize("which", [0, 1])
def test_one_in_point_keeps_the_whole_hammer_and_says_which_part_it_joined(build, hammer, which):
    """The handle and the head differ in colour but meet without a depth edge: one in-point on
    either gives the whole hammer, and the notes name the region joined (its box) and why."""
    frame, request = hammer
    m = segment(build, obs_of(frame, request["in_points"][which:which + 1]))
    assert iou(m.mask, frame.mask(1)) >= 0.95
    other = frame.part_ids == (2 if which == 0 else 1)
    assert (m.mask & other).sum() > 0.9 * other.sum()
    joined = [n for n in m.notes if n.startswith("joined 1 region(s) of another colour")]
    assert len(joined) == 1 and "no depth edge" in joined[0] and "along the table" in joined[0]
    vs, us = np.nonzero(other)
    box = [int(x) for x in joined[0].split(" at u ")[1].replace(", v ", "-").split(":")[0].split("-")]
    assert abs(box[0] - us.min()) < 8 and abs(box[1] - us.max()) < 8
    assert abs(box[2] - vs.min()) < 8 and abs(box[3] - vs.max()) < 8


def test_without_joining_other_colours_one_in_point_keeps_its_coloured_part(build, hammer):
    frame, request = hammer
    m = segment(build, obs_of(frame, request["in_points"][:1]), join_other_colours=False)
    assert iou(m.mask, frame.part_ids == 1) >= 0.9
    assert any("put an in-point on each part" in n for n in m.notes)


def test_in_point_on_background_is_an_error(build, hammer):
    frame, _ = hammer
    with pytest.raises(InputError, match=r"in-point \[20, 20\] is on the support plane \(background\)") as e:
        segment(build, obs_of(frame, [[20, 20]]))
    assert "\n" not in str(e.value)


def test_in_point_off_image_is_rejected_by_the_observation(hammer):
    frame, _ = hammer
    with pytest.raises(InputError, match=r"in-point \[320, 5\] is off the image \(320x240 pixels\)"):
        obs_of(frame, [[320, 5]])
    with pytest.raises(InputError, match="no in-points given"):
        obs_of(frame, [])


def test_tiny_mask_is_an_error(build, hammer):
    frame, request = hammer
    with pytest.raises(InputError, match=r"only \d+ px \(< min_area_px=100000\)"):
        segment(build, obs_of(frame, request["in_points"]), min_area_px=100000)


def test_all_depth_invalid_falls_back_to_colour_and_says_so(build, hammer):
    frame, request = hammer
    obs = obs_of(frame, request["in_points"], depth=np.full(frame.depth.shape, np.nan, np.float32))
    m = segment(build, obs)
    assert m.method == "depth_plane/colour_only"
    assert any("no valid depth" in n and "3D branch will be unavailable" in n for n in m.notes)
    assert iou(m.mask, frame.mask(1)) >= 0.8


def test_nan_depth_on_part_of_the_object_is_still_segmented(build, hammer):
    frame, request = hammer
    depth = frame.depth.copy()
    ys, xs = np.nonzero(frame.mask(1))
    depth[ys[::3], xs[::3]] = np.nan  # every third object pixel reads nothing
    m = segment(build, obs_of(frame, request["in_points"], depth=depth))
    assert iou(m.mask, frame.mask(1)) >= 0.9


def test_given_mask_is_used_when_asked(build, hammer):
    frame, request = hammer
    given = frame.mask(1).copy()
    m = segment(build, obs_of(frame, request["in_points"], given_mask=given))
    assert m.method == "given" and np.array_equal(m.mask, given)
    m = segment(build, obs_of(frame, request["in_points"], given_mask=given), use_given_mask=False)
    assert m.method == "depth_plane"


def test_mask_segmenter_keeps_the_blob_with_the_in_points(build, hammer):
    frame, request = hammer
    given = frame.mask(1).copy()
    given[200:220, 20:60] = True  # a second, unrelated blob
    m = segment(build, obs_of(frame, request["in_points"], given_mask=given), "mask")
    assert np.array_equal(m.mask, frame.mask(1))
    assert any("2 separate blobs" in n and "dropped 1" in n for n in m.notes)
    m = segment(build, obs_of(frame, request["in_points"], given_mask=given), "mask", keep_all_blobs=True)
    assert m.mask.sum() == given.sum()


def test_mask_segmenter_without_mask_is_an_error(build, hammer):
    frame, request = hammer
    with pytest.raises(InputError, match="no mask was given"):
        segment(build, obs_of(frame, request["in_points"]), "mask")


def test_empty_given_mask_is_an_error(build, hammer):
    frame, request = hammer
    empty = np.zeros(frame.depth.shape, bool)
    with pytest.raises(InputError, match="given mask is empty"):
        segment(build, obs_of(frame, request["in_points"], given_mask=empty), "mask")


def test_in_points_off_the_given_mask_is_an_error(build, hammer):
    frame, _ = hammer
    with pytest.raises(InputError, match=r"in-point\(s\) \[20, 20\] are not on the given mask"):
        segment(build, obs_of(frame, [[20, 20]], given_mask=frame.mask(1)), "mask")


def test_mask_size_mismatch_is_rejected(hammer):
    frame, request = hammer
    with pytest.raises(InputError, match="size mismatch: rgb is 320x240 but given_mask is 100x50"):
        obs_of(frame, request["in_points"], given_mask=np.ones((50, 100), bool))
    with pytest.raises(InputError, match="size mismatch: rgb is 320x240 but depth is 160x120"):
        obs_of(frame, request["in_points"], depth=np.ones((120, 160), np.float32))
