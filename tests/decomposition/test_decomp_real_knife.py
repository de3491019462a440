"""The 3D decomposer on a real stereo RGB-D frame: the official ShapeGrasp knife sample
(tests/data/shapegrasp_knife, MIT). The camera's confidence map trusts only ~10 % of the
mask's depth; the point cloud stage applies it as it does in a run (threshold 0.5)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from support.decomp_scenes import raster
from shapegrasp.artifacts import ObjectMask
from shapegrasp.io.frame import frame_to_observation, load_frame

DATA = Path(__file__).resolve().parents[1] / "data" / "shapegrasp_knife"
HANDLE_END_U, BLADE_START_U = 540, 580  # the dark wooden handle ends at u ~ 555, the light blade follows


@pytest.fixture(scope="module")
def knife():
    fr = load_frame(DATA / "knife_rgb.png", DATA / "knife_depth.npy", DATA / "camera.json",
                    mask=DATA / "knife_mask.png", confidence=DATA / "knife_confidence.png")
    obs = frame_to_observation(fr, in_points=[[400, 230], [700, 220]], object_name="knife", task="cut")
    m = fr.mask
    handle, blade = m.copy(), m.copy()
    handle[:, HANDLE_END_U:] = False
    blade[:, :BLADE_START_U] = False
    return obs, ObjectMask(mask=m, method="given"), handle, blade


def test_the_left_end_of_the_real_knife_is_its_handle(knife):
    obs, mask, handle, blade = knife
    grey = obs.rgb.mean(axis=2)
    assert grey[handle].mean() < grey[blade].mean() - 30  # dark wood against the light blade
    cols = mask.mask.sum(axis=0)
    assert cols[handle.any(axis=0)].mean() < 0.7 * cols[blade.any(axis=0)].mean()  # and narrower


def test_3d_on_the_real_knife_with_its_confidence_map_is_handle_and_blade(knife, build):
    obs, mask, handle, blade = knife
    points = build("pointcloud", "masked_depth").run(observation=obs, mask=mask)
    assert points.depth_confidence < 0.15  # most of the depth is distrusted
    out = build("decomposer_3d", "coacd_3d", cache=False).run(observation=obs, mask=mask, object_points=points)
    assert out.available and out.n_parts == 2
    cover = [((raster([p], mask.mask.shape) & handle).sum() / handle.sum(),
              (raster([p], mask.mask.shape) & blade).sum() / blade.sum()) for p in out.parts]
    h, b = (0, 1) if cover[0][0] > cover[1][0] else (1, 0)
    assert cover[h][0] > 0.9 and cover[h][1] < 0.1  # one part is the handle
    assert cover[b][1] > 0.9 and cover[b][0] < 0.1  # the other the blade
    tip = mask.mask.copy()
    tip[:, :860] = False
    assert (raster([out.parts[b]], tip.shape) & tip).sum() > 0.9 * tip.sum()  # tip included
    assert all(np.asarray(p.vertices_m).shape[1] == 3 for p in out.parts)
