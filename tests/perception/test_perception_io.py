"""Readers: every format users have, depth units, invalid readings, and clear errors."""
from __future__ import annotations

import json

import cv2
import numpy as np
import pytest

from shapegrasp.errors import InputError
from shapegrasp.io import load_frame, read_camera, read_confidence, read_depth, read_mask, read_rgb

H, W = 12, 16


@pytest.fixture
def rgb():
    img = np.zeros((H, W, 3), np.uint8)
    img[..., 0] = 200  # red
    img[..., 1] = np.arange(W, dtype=np.uint8)[None, :] * 10
    img[..., 2] = 7
    return img


def test_rgb_png_and_jpg_come_back_in_rgb_order(tmp_path, rgb):
    cv2.imwrite(str(tmp_path / "a.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    assert np.array_equal(read_rgb(tmp_path / "a.png"), rgb)
    cv2.imwrite(str(tmp_path / "a.jpg"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_JPEG_QUALITY, 100])
    jpg = read_rgb(tmp_path / "a.jpg")
    assert jpg.shape == (H, W, 3) and jpg.dtype == np.uint8
    assert abs(int(jpg[..., 0].mean()) - 200) < 6 and abs(int(jpg[..., 2].mean()) - 7) < 6


def test_rgb_npy_alpha_and_grey(tmp_path, rgb):
    np.save(tmp_path / "a.npy", rgb)
    assert np.array_equal(read_rgb(tmp_path / "a.npy"), rgb)
    rgba = np.concatenate([rgb, np.full((H, W, 1), 255, np.uint8)], axis=2)
    cv2.imwrite(str(tmp_path / "b.png"), cv2.cvtColor(rgba, cv2.COLOR_RGBA2BGRA))
    assert np.array_equal(read_rgb(tmp_path / "b.png"), rgb)
    cv2.imwrite(str(tmp_path / "g.png"), rgb[..., 1])
    grey = read_rgb(tmp_path / "g.png")
    assert grey.shape == (H, W, 3) and np.array_equal(grey[..., 0], rgb[..., 1])
    np.save(tmp_path / "f.npy", rgb.astype(np.float32) / 255.0)
    assert np.abs(read_rgb(tmp_path / "f.npy").astype(int) - rgb).max() <= 1


def test_depth_mm_png_vs_metres_npy_and_npz(tmp_path):
    metres = np.full((H, W), 0.75, np.float32)
    cv2.imwrite(str(tmp_path / "d.png"), (metres * 1000).astype(np.uint16))
    np.save(tmp_path / "d.npy", metres)
    np.savez(tmp_path / "d.npz", depth=metres, other=np.zeros(3))
    d_png, s_png = read_depth(tmp_path / "d.png")
    d_npy, s_npy = read_depth(tmp_path / "d.npy")
    d_npz, _ = read_depth(tmp_path / "d.npz")
    assert (s_png, s_npy) == (0.001, 1.0)
    for d in (d_png, d_npy, d_npz):
        assert d.dtype == np.float32 and np.allclose(d, 0.75)
    # an explicit scale wins: tenths of millimetres
    cv2.imwrite(str(tmp_path / "t.png"), np.full((H, W), 7500, np.uint16))
    assert np.allclose(read_depth(tmp_path / "t.png", 0.0001)[0], 0.75)
    # float depth stored in millimetres needs the scale
    np.save(tmp_path / "mm.npy", metres * 1000)
    assert np.allclose(read_depth(tmp_path / "mm.npy", 0.001)[0], 0.75)


def test_depth_zero_nan_inf_negative_become_nan(tmp_path):
    d = np.full((H, W), 0.5, np.float32)
    d[0, 0], d[0, 1], d[0, 2], d[0, 3], d[0, 4] = 0, np.nan, np.inf, -0.2, -np.inf
    np.save(tmp_path / "d.npy", d)
    out, _ = read_depth(tmp_path / "d.npy")
    assert np.isnan(out[0, :5]).all() and np.isfinite(out[1:]).all()
    assert np.isnan(out).sum() == 5


def test_depth_camera_scale_and_override(tmp_path):
    cv2.imwrite(str(tmp_path / "d.png"), np.full((H, W), 500, np.uint16))
    cv2.imwrite(str(tmp_path / "rgb.png"), np.zeros((H, W, 3), np.uint8))
    cam = {"fx": 10, "fy": 10, "cx": 8, "cy": 6, "depth_scale": 0.002}
    (tmp_path / "cam.json").write_text(json.dumps(cam))
    f = load_frame(tmp_path / "rgb.png", tmp_path / "d.png", tmp_path / "cam.json")
    assert np.allclose(f.depth, 1.0) and f.depth_scale == 0.002
    f = load_frame(tmp_path / "rgb.png", tmp_path / "d.png", tmp_path / "cam.json", depth_scale=0.001)
    assert np.allclose(f.depth, 0.5) and f.source["depth_scale"] == 0.001


def test_mask_formats(tmp_path):
    m = np.zeros((H, W), bool)
    m[3:7, 4:9] = True
    cv2.imwrite(str(tmp_path / "m255.png"), m.astype(np.uint8) * 255)
    cv2.imwrite(str(tmp_path / "m01.png"), m.astype(np.uint8))
    cv2.imwrite(str(tmp_path / "m3.png"), np.repeat(m[..., None].astype(np.uint8) * 255, 3, axis=2))
    np.save(tmp_path / "m.npy", m)
    np.save(tmp_path / "mi.npy", m.astype(np.int32) * 3)
    for name in ("m255.png", "m01.png", "m3.png", "m.npy", "mi.npy"):
        out = read_mask(tmp_path / name)
        assert out.dtype == bool and np.array_equal(out, m), name


def test_confidence_png_and_npy(tmp_path):
    c = np.linspace(0, 1, H * W, dtype=np.float32).reshape(H, W)
    cv2.imwrite(str(tmp_path / "c.png"), (c * 255).round().astype(np.uint8))
    np.save(tmp_path / "c.npy", c)
    assert np.allclose(read_confidence(tmp_path / "c.png"), c, atol=1 / 255)
    assert np.array_equal(read_confidence(tmp_path / "c.npy"), c)


def test_camera_file_missing_key_names_key_and_file(tmp_path):
    p = tmp_path / "cam.json"
    p.write_text(json.dumps({"fx": 500, "fy": 500, "cx": 320}))
    with pytest.raises(InputError, match=r"missing key 'cy'") as e:
        read_camera(p)
    assert str(p) in str(e.value) and "\n" not in str(e.value)
    p.write_text(json.dumps({"fx": "wide", "fy": 500, "cx": 320, "cy": 240}))
    with pytest.raises(InputError, match=r"'fx' must be a number"):
        read_camera(p)
    p.write_text("{not json")
    with pytest.raises(InputError, match="not valid JSON"):
        read_camera(p)
    p.write_text(json.dumps({"fx": 5, "fy": 5, "cx": 3, "cy": 2, "camera_to_world": [[1, 0], [0, 1]]}))
    with pytest.raises(InputError, match="4x4"):
        read_camera(p)


def test_missing_unreadable_and_wrong_dims(tmp_path):
    with pytest.raises(InputError, match="rgb file not found"):
        read_rgb(tmp_path / "nope.png")
    (tmp_path / "bad.png").write_bytes(b"this is not a png")
    with pytest.raises(InputError, match="could not be read as an image"):
        read_rgb(tmp_path / "bad.png")
    (tmp_path / "bad.npy").write_bytes(b"garbage")
    with pytest.raises(InputError, match="could not be read as a numpy array"):
        read_depth(tmp_path / "bad.npy")
    with pytest.raises(InputError, match="unsupported type"):
        (tmp_path / "d.txt").write_text("1 2 3")
        read_depth(tmp_path / "d.txt")
    cv2.imwrite(str(tmp_path / "colour_depth.png"), np.zeros((H, W, 3), np.uint8))
    with pytest.raises(InputError, match="single-channel"):
        read_depth(tmp_path / "colour_depth.png")
    np.save(tmp_path / "flat.npy", np.zeros(10))
    with pytest.raises(InputError, match="H x W x 3"):
        read_rgb(tmp_path / "flat.npy")


@pytest.mark.parametrize("which", ["depth", "mask", "confidence"])
def test_size_mismatch_between_files(tmp_path, which):
    cv2.imwrite(str(tmp_path / "rgb.png"), np.zeros((H, W, 3), np.uint8))
    (tmp_path / "cam.json").write_text(json.dumps({"fx": 10, "fy": 10, "cx": 8, "cy": 6}))
    sizes = {"depth": (H, W), "mask": (H, W), "confidence": (H, W)}
    sizes[which] = (H + 2, W - 4)
    cv2.imwrite(str(tmp_path / "d.png"), np.full(sizes["depth"], 500, np.uint16))
    cv2.imwrite(str(tmp_path / "m.png"), np.full(sizes["mask"], 255, np.uint8))
    np.save(tmp_path / "c.npy", np.ones(sizes["confidence"], np.float32))
    with pytest.raises(InputError, match=rf"size mismatch: rgb is 16x12 but {which} is 12x14") as e:
        load_frame(tmp_path / "rgb.png", tmp_path / "d.png", tmp_path / "cam.json",
                   mask=tmp_path / "m.png", confidence=tmp_path / "c.npy")
    assert "\n" not in str(e.value)
