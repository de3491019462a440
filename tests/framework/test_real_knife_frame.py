"""The default pipeline on a real camera frame: the official ShapeGrasp knife sample
(tests/data/shapegrasp_knife, real stereo RGB-D, MIT licence), as a user runs it: two clicks,
one on the dark wooden handle and one on the light blade, no mask, the camera's confidence map.

The knife lies along the image's u axis: the handle ends at about u = 555 and the blade follows
(the authors' own mask, knife_mask.png, is only used to score ours)."""
from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from shapegrasp.api import compose_config, run_pipeline

DATA = Path(__file__).resolve().parents[1] / "data" / "shapegrasp_knife"
IN_POINTS = [[400, 230], [700, 220]]  # handle, blade
HANDLE_END_U, BLADE_START_U = 540, 580


def _overrides(decomp: str) -> list[str]:
    return ["scene=rgbd", f"scene.rgb={DATA / 'knife_rgb.png'}", f"scene.depth={DATA / 'knife_depth.npy'}",
            f"scene.camera={DATA / 'camera.json'}", f"scene.confidence={DATA / 'knife_confidence.png'}",
            f"scene.in_points={IN_POINTS}", "object=knife", "task=cut", f"decomp={decomp}"]


@pytest.fixture(scope="module")
def authors_mask() -> np.ndarray:
    m = cv2.imread(str(DATA / "knife_mask.png"), cv2.IMREAD_GRAYSCALE)
    return m > 127


@pytest.fixture(scope="module", params=["2d", "3d", "both"])  # both: the default
def knife_run(request, tmp_path_factory):
    out = run_pipeline(compose_config(_overrides(request.param)), tmp_path_factory.mktemp(f"knife_{request.param}"),
                       write_pictures=False)
    return request.param, out


def test_the_mask_from_two_clicks_is_the_whole_knife(knife_run, authors_mask):
    _, out = knife_run
    mask = np.asarray(out.artifacts["mask"].mask, bool)
    iou = (mask & authors_mask).sum() / (mask | authors_mask).sum()
    assert iou >= 0.85, f"IoU with the authors' SAM mask {iou:.3f}"
    cols = np.nonzero(mask.any(axis=0))[0]
    assert cols.min() <= 290 and cols.max() >= 870  # from the handle's end (u 279) to the blade's tip (u 883)


def test_blade_and_handle_are_two_parts_and_the_handle_is_grasped_for_cut(knife_run):
    decomp, out = knife_run
    r = out.result
    parts = out.artifacts["parts"]
    assert parts.n_parts == 2, f"{decomp}: {parts.n_parts} parts"
    if decomp in ("2d", "3d"):
        assert r["decomposition"]["source"] == decomp
    labels = r["labels"]
    assert sorted(str(v) for v in labels.values()) == ["blade", "handle"], labels
    assert r["grasped"]["label"] == "handle" and r["grasp"]["feasible"]
    u, v = r["grasp"]["pixel"]
    assert u < HANDLE_END_U, f"{decomp}: grasp at u={u:.0f}, the handle ends at u~555"
    assert r["grasp"]["width_m"] <= 0.085  # within the Jaco's opening
