"""The checks the CLI and the service share (shapegrasp.input_checks, the frame readers): words,
numbers, intrinsics, depth dtype and range, file kinds, experiment names. Each refusal is one
line naming the value; what passes is what real cameras and users send."""
from __future__ import annotations

import json

import cv2
import numpy as np
import pytest

from shapegrasp.conf_dir import CONF_DIR
from shapegrasp.errors import InputError
from shapegrasp.input_checks import (
    check_intrinsics,
    experiment_problem,
    field_of_view_deg,
    finite_number,
    plain_text,
)
from shapegrasp.io import load_frame, parse_in_points
from shapegrasp.io.images import read_depth

REALSENSE_D435 = dict(fx=615.0, fy=615.0, cx=320.0, cy=240.0, width=640, height=480)


def test_plain_text_keeps_words_and_refuses_control_characters():
    assert plain_text("task", "  hand\tover\n to me ") == "hand over to me"
    assert plain_text("object", "café mug ☕") == "café mug ☕"
    for bad in ("mug\x00", "\x1b[31mmug", "mug\u202e", "mug\x7f", "a\x9bb"):
        with pytest.raises(InputError, match="control character") as info:
            plain_text("object", bad)
        assert "\n" not in str(info.value)
    with pytest.raises(InputError, match="longer than"):
        plain_text("task", "x" * 501)


@pytest.mark.parametrize("value", [float("nan"), float("inf"), -float("inf"), "1e400", "abc", None, True, [1]])
def test_finite_number_refuses_what_is_not_a_finite_number(value):
    with pytest.raises(InputError, match="stamp"):
        finite_number("stamp", value)


def test_finite_number_ranges():
    assert finite_number("x", "2.5", lo=0, hi=3) == 2.5
    with pytest.raises(InputError, match="between 0 and 3"):
        finite_number("x", 4, lo=0, hi=3)


@pytest.mark.parametrize("points, says", [
    ([[float("inf"), 5]], "finite"), ([[1e400, 5]], "finite"), ([{"u": 1, "v": 2}], "pixel pairs"),
    ([[1, 2, 3]], "pixel pairs"), ("[[1, 2]", "not a list"), ([["a", 2]], "must be a number"),
    ([], "no in-points"), (5, "pixel pairs"), ({"u": 1}, "pixel pairs"),
])
def test_in_points_that_are_not_pixel_pairs_are_one_line_errors(points, says):
    with pytest.raises(InputError, match=says):
        parse_in_points(points)


def test_in_points_as_yaml_text_and_lists():
    assert parse_in_points("[[412.4, 300.6], [440, 310]]") == [(412, 301), (440, 310)]


def test_real_cameras_pass_the_intrinsics_check():
    check_intrinsics(**{**REALSENSE_D435, "where": "d435"})
    check_intrinsics(fx=1400.0, fy=1400.0, cx=960.0, cy=540.0, width=1920, height=1080, where="zed")
    check_intrinsics(fx=200.0, fy=200.0, cx=320.0, cy=240.0, width=640, height=480, where="fisheye-ish")
    assert 54 < field_of_view_deg(615.0, 640) < 56


@pytest.mark.parametrize("change, says", [
    ({"fx": 1e308, "fy": 1e308}, "field of view"), ({"fx": 0.01, "fy": 0.01}, "field of view"),
    ({"fx": 615.0, "fy": 61.5}, "fx / fy"), ({"cx": 1e6}, "principal point"), ({"cy": -1000.0}, "principal point"),
])
def test_intrinsics_no_camera_has_are_refused(change, says):
    with pytest.raises(InputError, match=says):
        check_intrinsics(**{**REALSENSE_D435, **change, "where": "camera.json"})


def _frame(tmp_path, depth, camera=None):
    cv2.imwrite(str(tmp_path / "rgb.png"), np.full((48, 64, 3), 128, np.uint8))
    name = "depth.npy" if depth.dtype.kind == "f" else "depth.png"
    if name.endswith(".npy"):
        np.save(tmp_path / name, depth)
    else:
        cv2.imwrite(str(tmp_path / name), depth)
    cam = camera or {"fx": 60.0, "fy": 60.0, "cx": 32.0, "cy": 24.0}
    (tmp_path / "camera.json").write_text(json.dumps(cam))
    return tmp_path / "rgb.png", tmp_path / name, tmp_path / "camera.json"


def test_depth_from_a_depth_camera_loads(tmp_path):
    frame = load_frame(*_frame(tmp_path, np.full((48, 64), 650, np.uint16)))
    assert abs(float(np.nanmedian(frame.depth)) - 0.65) < 1e-6


def test_8_bit_depth_is_refused_with_the_reason(tmp_path):
    with pytest.raises(InputError, match="8-bit.*16-bit PNG"):
        load_frame(*_frame(tmp_path, np.full((48, 64), 143, np.uint8)))


@pytest.mark.parametrize("depth, camera_scale, says", [
    (np.full((48, 64), 650, np.uint16), 1.0, "median reading is 650 m"),        # mm read as metres
    (np.full((48, 64), 0.65, np.float32), 0.001, "median reading is 0.00065 m"),  # metres read as mm
])
def test_depth_in_the_wrong_unit_names_depth_scale(tmp_path, depth, camera_scale, says):
    rgb, depth_path, cam = _frame(tmp_path, depth, {"fx": 60.0, "fy": 60.0, "cx": 32.0, "cy": 24.0,
                                                   "depth_scale": camera_scale})
    with pytest.raises(InputError, match=says) as info:
        load_frame(rgb, depth_path, cam)
    assert "depth_scale" in str(info.value)


def test_depth_with_no_valid_reading_loads_for_the_2d_only_path(tmp_path):
    depth, _ = read_depth(_frame(tmp_path, np.zeros((48, 64), np.uint16))[1])
    assert np.isnan(depth).all()


def test_a_directory_or_a_device_is_named_as_such(tmp_path):
    rgb, depth, cam = _frame(tmp_path, np.full((48, 64), 650, np.uint16))
    with pytest.raises(InputError, match="is a directory"):
        load_frame(tmp_path, depth, cam)
    with pytest.raises(InputError, match="not a regular file"):
        load_frame("/dev/null", depth, cam)
    with pytest.raises(InputError, match="camera path .* is a directory"):
        load_frame(rgb, depth, tmp_path)
    with pytest.raises(InputError, match="file not found"):
        load_frame(tmp_path / "nope.png", depth, cam)


@pytest.mark.parametrize("arg", ["+experiment=../../../etc/x", "experiment=/tmp/evil", "+experiment=paper_2d_only,../x",
                                 "+experiment=nope"])
def test_experiments_are_named_never_given_as_paths(arg):
    problem = experiment_problem([arg], [CONF_DIR])
    assert problem is not None and "experiments are named" in problem


def test_packaged_experiments_pass():
    assert experiment_problem(["+experiment=paper_2d_only", "decomp=2d", "llm=offline"], [CONF_DIR]) is None


@pytest.mark.parametrize("arg, says", [
    ("scene.rgb={folder}", "is a directory"),
    ("scene.rgb=/dev/null", "not a regular file"),
    ("object='mug\u202e'", "control character U+202E"),
    ("+experiment=../../../../etc/x", "experiments are named"),
])
def test_the_cli_says_the_same_in_one_line_with_exit_2(run_cli, tmp_path, arg, says):
    rgb, depth, cam = _frame(tmp_path, np.full((48, 64), 650, np.uint16))
    proc = run_cli("scene=rgbd", f"scene.rgb={rgb}", f"scene.depth={depth}", f"scene.camera={cam}",
                   "scene.in_points=[[32,24]]", "pictures=false", arg.format(folder=tmp_path))
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2 and len(lines) == 1 and says in lines[0], proc.stderr
