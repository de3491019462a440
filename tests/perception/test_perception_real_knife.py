"""The depth_plane segmenter on the real knife frame (tests/data/shapegrasp_knife, MIT): two
in-points, one on the dark wooden handle, one on the light blade lying flat on the table, and
no mask given, against the authors' SAM mask."""
from __future__ import annotations

from pathlib import Path

import pytest
from support.perception_frames import iou

from shapegrasp.io.frame import frame_to_observation, load_frame

DATA = Path(__file__).resolve().parents[1] / "data" / "shapegrasp_knife"
HANDLE, BLADE = (400, 230), (700, 220)


@pytest.fixture(scope="module")
def knife():
    files = (DATA / "knife_rgb.png", DATA / "knife_depth.npy", DATA / "camera.json")
    sam = load_frame(*files, mask=DATA / "knife_mask.png").mask
    fr = load_frame(*files, confidence=DATA / "knife_confidence.png")  # no mask: the segmenter makes it
    return sam, frame_to_observation(fr, in_points=[list(HANDLE), list(BLADE)], object_name="knife", task="cut")


def test_the_in_points_are_on_the_handle_and_on_the_blade(knife):
    sam, obs = knife
    (hu, hv), (bu, bv) = HANDLE, BLADE
    assert sam[hv, hu] and sam[bv, bu]
    grey = obs.rgb.mean(axis=2)
    assert grey[hv, hu] < grey[bv, bu] - 30  # dark wood, light steel


def test_real_knife_without_a_mask_matches_the_sam_mask(knife, build):
    sam, obs = knife
    assert obs.given_mask is None
    out = build("segmenter", "depth_plane").run(observation=obs)
    m = out["mask"]
    assert m.method == "depth_plane"
    assert iou(m.mask, sam) >= 0.93  # measured 0.968
    assert any("flat object lying on the plane" in n for n in m.notes)  # the blade is within min_height_m
