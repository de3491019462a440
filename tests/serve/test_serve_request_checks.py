"""The service's checks before any work: the override sandbox, text fields, upload types and
pixel counts from headers (no server needed)."""
from __future__ import annotations

import io

import cv2
import numpy as np
import pytest

from shapegrasp.serve.http_errors import ServiceError, cli_line, status_for
from shapegrasp.serve.request_checks import (
    attributes_field,
    camera_to_base_field,
    overrides_field,
    stamp_field,
    text_field,
)
from shapegrasp.serve.uploads import image_size, save_upload, sniff_suffix


@pytest.fixture(scope="module")
def allowlist():
    from shapegrasp.api import compose_config
    from shapegrasp.conf_dir import CONF_DIR
    from shapegrasp.serve.request_options import DEFAULT_OPTIONS, RequestOptions

    return RequestOptions.for_config([*DEFAULT_OPTIONS, "planner", "segmenter.plugin"],
                                     compose_config(["scene=rgbd"]), CONF_DIR)


def test_allowed_options_become_choices_from_known_names_and_typed_values(allowlist):
    choices, values = allowlist.parse('{"decomp": "2d", "planner": "none", "selector.omega": 5, '
                                      '"selector.alpha": 1, "planner.fallback_to_next": false, "seed": 3.0}')
    assert choices == ["decomp=2d", "planner=none"]
    assert values == {"selector.omega": 5, "selector.alpha": 1.0, "planner.fallback_to_next": False, "seed": 3}
    assert isinstance(values["selector.alpha"], float) and isinstance(values["seed"], int)
    assert allowlist.parse(None) == ([], {}) == allowlist.parse("  ")


@pytest.mark.parametrize("text, says", [
    ('{"llm": "gpt4"}', "is not one a request may set"),
    ('{"hydra.run.dir": "/tmp"}', "is not one a request may set"),
    ('{"experiment": "../../x"}', "is not one a request may set"),
    ('{"decomp": "../../etc/passwd"}', "expected one of"),
    ('{"decomp": ["2d"]}', "expected one of"),
    ('{"selector.omega": true}', "expected an integer"),
    ('{"selector.omega": 2.5}', "expected an integer"),
    ('{"selector.alpha": NaN}', "finite numbers only"),
    ('{"selector.alpha": Infinity}', "finite numbers only"),
    ('{"selector.alpha": 1e400}', "out of range"),
    ('{"planner.fallback_to_next": "yes"}', "true or false"),
    ('{"segmenter.plugin": "../x"}', "expected a name"),
    ('{"segmenter.plugin": "${oc.env:HOME}"}', "expected a name"),
    ('["decomp=2d"]', "JSON object"),
    ('decomp=2d', "JSON object"),
])
def test_options_outside_the_allowlist_or_of_the_wrong_kind_are_refused(allowlist, text, says):
    with pytest.raises(ServiceError) as info:
        allowlist.parse(text)
    assert info.value.status == 400 and says in info.value.message
    assert "\n" not in info.value.message


@pytest.mark.parametrize("key", ["llm.model", "llm", "plugins.paths", "hydra.run.dir", "scene.rgb", "executor",
                                 "reasoner.prompts_dir", "llm.api_key_env", "segmenter.checkpoint", "cache_dir",
                                 "frames.camera_to_base", "selector.nonexistent", "Decomp", "decomposer",
                                 "schema"])
def test_the_operator_cannot_allow_what_reaches_outside_a_requests_data(key):
    from shapegrasp.api import compose_config
    from shapegrasp.conf_dir import CONF_DIR
    from shapegrasp.errors import ConfigError
    from shapegrasp.serve.request_options import build_specs

    with pytest.raises(ConfigError, match="--allow-option"):
        build_specs([key], compose_config(["scene=rgbd"]), CONF_DIR)


def test_the_old_overrides_field_is_refused_with_a_pointer_to_options():
    overrides_field(None)
    with pytest.raises(ServiceError, match="options"):
        overrides_field('["+experiment=../../x"]')


@pytest.mark.parametrize("value, ok", [(None, True), (0.0, True), (1.7e9, True), (float("nan"), False),
                                       (float("inf"), False), (-1.0, False), (1e300, False)])
def test_stamps_are_finite_ros_seconds(value, ok):
    if ok:
        assert stamp_field(value) == value
    else:
        with pytest.raises(ServiceError, match="stamp_s"):
            stamp_field(value)


def test_text_fields_refuse_interpolation():
    assert text_field("task", "  hand   over ") == "hand over"
    with pytest.raises(ServiceError, match="not accepted"):
        text_field("object", "${oc.env:OPENAI_API_KEY}")
    for bad in ("mug\x00", "\x1b[31mmug", "mug\u202e"):
        with pytest.raises(ServiceError, match="control character"):
            text_field("object", bad)
    assert attributes_field('["hot", "full"]') == ["hot", "full"] == attributes_field("hot, full")


def test_camera_to_base_is_checked():
    assert camera_to_base_field("[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]")[3] == [0, 0, 0, 1]
    with pytest.raises(ServiceError, match="not a rotation"):
        camera_to_base_field("[[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]")
    with pytest.raises(ServiceError, match="JSON"):
        camera_to_base_field("[[1,0")


def test_statuses_and_the_cli_line():
    assert status_for(["InputError", "ShapeGraspError"]) == 422
    assert status_for(["PluginError", "ConfigError"]) == 400
    assert status_for(["MissingDependencyError"]) == 424
    assert cli_line("boom", "RuntimeError", "graph", internal=True) == "internal error in stage 'graph': RuntimeError: boom"
    assert cli_line("bad", "InputError", None, internal=False) == "error: bad"


def _npy(arr) -> bytes:
    buf = io.BytesIO()
    np.save(buf, arr)
    return buf.getvalue()


def test_sizes_come_from_headers(tmp_path):
    png = tmp_path / "a.png"
    png.write_bytes(cv2.imencode(".png", np.zeros((30, 50, 3), np.uint8))[1].tobytes())
    jpg = tmp_path / "a.jpg"
    jpg.write_bytes(cv2.imencode(".jpg", np.zeros((31, 51, 3), np.uint8))[1].tobytes())
    npy = tmp_path / "a.npy"
    npy.write_bytes(_npy(np.zeros((32, 52), np.float32)))
    npz = tmp_path / "a.npz"
    np.savez(npz, depth=np.zeros((33, 53), np.float32))
    assert image_size(png, ".png") == (50, 30)
    assert image_size(jpg, ".jpg") == (51, 31)
    assert image_size(npy, ".npy") == (52, 32)
    assert image_size(npz, ".npz") == (53, 33)
    assert sniff_suffix(png.read_bytes()[:16]) == ".png" and sniff_suffix(b"GIF89a") is None


def test_uploads_are_typed_from_their_bytes_and_limited_in_pixels(tmp_path):
    data = cv2.imencode(".png", np.zeros((40, 40), np.uint16))[1].tobytes()
    assert save_upload("depth", io.BytesIO(data), tmp_path, max_pixels=2000).name == "depth.png"
    with pytest.raises(ServiceError) as info:
        save_upload("depth", io.BytesIO(data), tmp_path, max_pixels=1000)
    assert info.value.status == 413 and "40x40" in info.value.message
    with pytest.raises(ServiceError) as info:
        save_upload("depth", io.BytesIO(cv2.imencode(".jpg", np.zeros((8, 8, 3), np.uint8))[1].tobytes()),
                    tmp_path, max_pixels=1000)
    assert info.value.status == 415
    with pytest.raises(ServiceError, match="empty"):
        save_upload("rgb", io.BytesIO(b""), tmp_path, max_pixels=1000)
