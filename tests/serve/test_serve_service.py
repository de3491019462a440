"""The real grasp service over HTTP (uvicorn on 127.0.0.1, 2 worker processes; see conftest.py):
answers, run dirs, the CLI's one-line errors, limits, the sandbox, secrets, a killed worker."""
from __future__ import annotations

import base64
import io
import json
import os
import re
import signal
import threading
import time
from pathlib import Path

import cv2
import httpx
import numpy as np
import pytest
from serve_helpers import FAKE_KEY, LIMIT_MB, SAMPLE, sample_request

from shapegrasp.client import GraspError
from shapegrasp.grasping.poses import matrix_from_quaternion

T_BASE_CAMERA = [[0, -1, 0, 0.5], [-1, 0, 0, 0.0], [0, 0, -1, 0.8], [0, 0, 0, 1]]


def _expect_error(client, status, **request):
    with pytest.raises(GraspError) as info:
        client.grasp(**sample_request(**request))
    assert info.value.status == status, info.value.body
    assert FAKE_KEY not in json.dumps(info.value.body)
    return info.value


def test_health_and_docs(service):
    health = service.health()
    assert health["status"] == "ok" and health["workers"] == 2 and health["ready"] == 2
    assert len({s["pid"] for s in health["slots"]}) == 2
    docs = httpx.get(f"{service.url}/docs")
    assert docs.status_code == 200
    # the Swagger UI loads from the service itself (no CDN: robot networks are often offline)
    assets = re.findall(r'(?:src|href)="(/docs-assets/[^"]+)"', docs.text)
    assert len(assets) >= 2 and "cdn" not in docs.text.lower()
    for path in assets:
        asset = httpx.get(f"{service.url}{path}")
        assert asset.status_code == 200 and len(asset.content) > 500, path
    form = httpx.get(f"{service.url}/openapi.json").json()["paths"]["/grasp"]["post"]
    schema_ref = form["requestBody"]["content"]["multipart/form-data"]["schema"]["$ref"].split("/")[-1]
    fields = httpx.get(f"{service.url}/openapi.json").json()["components"]["schemas"][schema_ref]["properties"]
    assert {"rgb", "depth", "camera", "in_points", "object", "task", "options", "camera_to_base"} <= set(fields)


def test_the_sample_answers_result_json_with_robot_poses(service, client):
    res = client.grasp(**sample_request(camera_to_base=T_BASE_CAMERA))
    assert not Path(res["run_dir"]).is_absolute()  # answers name no server path
    run_dir = service.output_root / res["run_dir"]
    assert run_dir.parent.parent == service.output_root
    on_disk = json.loads((run_dir / "result.json").read_text())
    assert {k: res[k] for k in on_disk} == on_disk  # the same contract as result.json
    assert res["selected"]["label"] == "handle"
    assert sorted(p.name for p in (run_dir / "inputs").iterdir()) == ["camera.json", "depth.png", "rgb.png"]
    assert json.loads((run_dir / "request.json").read_text())["task"] == "hand over"
    # the base pose is the camera pose moved by camera_to_base
    t = np.array(T_BASE_CAMERA, float)
    cam, base = res.position("camera"), res.position("base")
    assert np.allclose(base, t[:3, :3] @ cam + t[:3, 3])
    assert np.allclose(matrix_from_quaternion(res.quaternion("base")),
                       t[:3, :3] @ np.array(res["grasp"]["rotation_camera"]), atol=1e-6)
    assert res.pose("base")["header"]["frame_id"] == "base_link"
    assert np.allclose(res.approach("base"), [0, 0, -1], atol=0.2)  # top-down from a camera looking down
    assert res.opening_m == res["grasp"]["width_m"]
    assert "pictures" not in res
    assert not list((service.output_root / ".staging").iterdir())


def test_the_client_sends_arrays_as_well_as_files(client):
    rgb = cv2.cvtColor(cv2.imread(str(SAMPLE / "rgb.png")), cv2.COLOR_BGR2RGB)
    depth_mm = cv2.imread(str(SAMPLE / "depth.png"), cv2.IMREAD_UNCHANGED)
    camera = json.loads((SAMPLE / "camera.json").read_text())
    from_files = client.grasp(**sample_request())
    from_arrays = client.grasp(**sample_request(rgb=rgb, depth=depth_mm, camera=camera))
    as_metres = client.grasp(**sample_request(rgb=rgb, depth=depth_mm.astype(np.float32) / 1000.0,
                                              camera={k: v for k, v in camera.items() if k != "depth_scale"}))
    for res in (from_arrays, as_metres):
        assert np.allclose(res.position("camera"), from_files.position("camera"), atol=1e-6)
        assert res.part["id"] == from_files.part["id"]


def test_pictures_come_on_request_as_png(client):
    res = client.grasp(**sample_request(pictures=True, options={"decomp": "2d"}))
    assert res["decomposition"]["source"] == "2d"
    assert {"mask.png", "overlay.png"} <= set(res["pictures"])
    img = cv2.imdecode(np.frombuffer(base64.b64decode(res["pictures"]["overlay.png"]), np.uint8), cv2.IMREAD_COLOR)
    assert img is not None and img.shape[0] >= 240  # the overlay is drawn at least at the image size
    assert "scene3d.png" in res["pictures"]
    glb = base64.b64decode(res["scene3d_glb"])  # the 3D view, a glTF binary any viewer opens
    assert glb[:4] == b"glTF" and len(glb) > 1000


def test_concurrent_requests_never_share_a_run_dir(service, client):
    tasks = ["hand over", "pick up", "hammer a nail", "hand over"]
    answers: dict[int, dict] = {}

    def ask(i):
        answers[i] = dict(client.grasp(**sample_request(task=tasks[i])))

    threads = [threading.Thread(target=ask, args=(i,)) for i in range(len(tasks))]
    for th in threads:
        th.start()
    for th in threads:
        th.join(120)
    assert sorted(answers) == list(range(len(tasks)))
    assert len({a["run_dir"] for a in answers.values()}) == len(tasks)
    for i, a in answers.items():
        assert a["task"] == tasks[i]
        assert json.loads((service.output_root / a["run_dir"] / "result.json").read_text())["task"] == tasks[i]
    assert not list((service.output_root / ".staging").iterdir())


def _reader_message(tmp_path, field, filename, data):
    """What the CLI says about this file (the same readers), named as the service names uploads."""
    from shapegrasp.errors import InputError
    from shapegrasp.io import load_frame

    files = {"rgb": SAMPLE / "rgb.png", "depth": SAMPLE / "depth.png"}
    files[field] = tmp_path / filename
    files[field].write_bytes(data)
    try:
        load_frame(files["rgb"], files["depth"], SAMPLE / "camera.json")
    except InputError as exc:
        return str(exc).replace(f"{tmp_path}/", "")
    raise AssertionError("the readers accepted the files")


def _npy(arr) -> bytes:
    buf = io.BytesIO()
    np.save(buf, arr)
    return buf.getvalue()


def test_bad_uploads_get_the_clis_one_line_message(client, tmp_path):
    truncated = (SAMPLE / "rgb.png").read_bytes()[:20000]
    err = _expect_error(client, 422, rgb=truncated)
    assert err.type == "InputError" and err.stage == "scene"
    assert str(err) == f"error in stage 'scene': {_reader_message(tmp_path, 'rgb', 'rgb.png', truncated)}"
    assert "rgb.png could not be read as an image" in str(err)

    wrong_dtype = _npy(np.zeros((240, 320), np.complex64))
    err = _expect_error(client, 422, depth=wrong_dtype)
    assert str(err) == f"error in stage 'scene': {_reader_message(tmp_path, 'depth', 'depth.npy', wrong_dtype)}"

    small = cv2.imencode(".png", np.full((100, 120), 600, np.uint16))[1].tobytes()  # plausible mm
    err = _expect_error(client, 422, depth=small)
    assert "image size mismatch" in str(err)

    err = _expect_error(client, 422, in_points=[[146, 118], [905, 90]])
    assert "in-point [905, 90] is off the image" in str(err)
    err = _expect_error(client, 415, rgb=b"GIF89a not an image we take")
    assert "rgb upload is not a" in str(err)


def test_huge_images_and_bodies_are_refused_and_the_server_keeps_serving(service, client):
    huge = cv2.imencode(".png", np.zeros((3000, 3000), np.uint8))[1].tobytes()  # 9 MP, a few KB
    assert len(huge) < LIMIT_MB * 2**20
    err = _expect_error(client, 413, rgb=huge)
    assert "rgb image is 3000x3000 (9.0 MP)" in str(err)

    too_big = os.urandom(int(LIMIT_MB * 2**20) + 1024)  # declared by Content-Length: refused unread
    err = _expect_error(client, 413, rgb=too_big)
    assert "request body too large" in str(err)

    def chunks():  # a valid multipart stream without Content-Length: counted while it streams
        yield (b'--zzz\r\nContent-Disposition: form-data; name="rgb"; filename="rgb.png"\r\n'
               b"Content-Type: application/octet-stream\r\n\r\n")
        for _ in range(int(LIMIT_MB) + 2):
            yield b"x" * 2**20

    r = httpx.post(f"{service.url}/grasp", content=chunks(),
                   headers={"content-type": "multipart/form-data; boundary=zzz"}, timeout=60)
    assert r.status_code == 413 and "request body too large" in r.json()["error"]
    assert client.health()["status"] == "ok"
    assert client.grasp(**sample_request())["selected"]["label"] == "handle"


@pytest.mark.parametrize("options, says", [
    ({"hydra.run.dir": "/tmp"}, "is not one a request may set"),
    ({"plugins.modules": ["os"]}, "is not one a request may set"),
    ({"llm": "gpt4"}, "is not one a request may set"),
    ({"llm.api_base": "http://example.invalid"}, "is not one a request may set"),
    ({"experiment": "../../../etc/x"}, "is not one a request may set"),
    ({"decomp": "../2d"}, "expected one of 2d, 3d, both, heuristic"),
    ({"selector.omega": "5"}, "expected an integer"),
    ({"selector.omega": 1e300}, "out of range"),
    ({"segmenter.plugin": "os.system"}, "expected a name"),
    ({"decomp": "2d", "selector.omega": 5}, "does not apply"),
])
def test_options_outside_the_allowlist_are_refused(client, options, says):
    err = _expect_error(client, 400, options=options)
    assert says in str(err)


def test_secrets_never_come_back(service, client):
    err = _expect_error(client, 400, options={"llm.api_key": FAKE_KEY})
    assert FAKE_KEY not in json.dumps(err.body)
    err = _expect_error(client, 400, object="${oc.env:SHAPEGRASP_TEST_API_KEY}")
    assert FAKE_KEY not in json.dumps(err.body)
    assert FAKE_KEY not in httpx.get(f"{service.url}/health").text


def test_an_empty_task_gets_the_clis_message(client):
    err = _expect_error(client, 400, task="  ")
    assert str(err) == "task= is empty: say what the robot should do, e.g. task='pick up'"


def test_an_internal_error_is_500_naming_the_stage(service, client):
    err = _expect_error(client, 500, options={"segmenter.plugin": "explode"})
    assert str(err) == "internal error in stage 'segmenter': RuntimeError: the explode segmenter always fails"
    record = json.loads((service.output_root / err.body["run_dir"] / "error.json").read_text())
    assert record["stage"] == "segmenter" and "Traceback" in record["traceback"]
    assert "traceback" not in err.body


def test_a_worker_killed_mid_request_is_replaced(service, client):
    outcome: dict[str, object] = {}

    def slow_request():
        try:
            client.grasp(**sample_request(options={"segmenter.plugin": "sleepy"}))
        except GraspError as exc:
            outcome["error"] = exc

    th = threading.Thread(target=slow_request)
    th.start()
    deadline, victim = time.monotonic() + 30, None
    while victim is None and time.monotonic() < deadline:
        busy = [s for s in service.health()["slots"] if s["state"] == "busy"]
        victim = busy[0]["pid"] if busy else None
        time.sleep(0.05)
    assert victim, "the slow request never reached a worker"
    time.sleep(0.3)  # well inside the request
    os.kill(victim, signal.SIGKILL)
    th.join(60)
    err = outcome["error"]
    assert err.status == 503 and err.type == "WorkerDied" and err.retryable
    assert "died while running this request" in str(err)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and service.health()["ready"] < 2:
        time.sleep(0.25)
    health = service.health()
    assert health["ready"] == 2 and victim not in {s["pid"] for s in health["slots"]}
    assert health["replaced"] >= 1
    for _ in range(2):
        assert client.grasp(**sample_request())["selected"]["label"] == "handle"


def test_a_worker_killed_while_idle_costs_no_request(service, client):
    health = service.health()
    assert health["ready"] == 2
    victim = health["slots"][0]["pid"]
    os.kill(victim, signal.SIGKILL)
    time.sleep(0.5)  # the pool notices the death (its executor is broken) before the next job
    answers = [client.grasp(**sample_request()) for _ in range(3)]
    assert all(a["selected"]["label"] == "handle" for a in answers)
    assert victim not in {a["service"]["worker_pid"] for a in answers}
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and service.health()["ready"] < 2:
        time.sleep(0.25)
    assert victim not in {s["pid"] for s in service.health()["slots"]}
