"""Bad and hostile requests against the real service (127.0.0.1 only, bounded): each row of the
table is one request as an attacker or a careless client sends it, with the status it must get
and a piece of its one-line message. After every row the server is still healthy, no file was
written outside the service's run dirs, no code was imported on a request's word and no outbound
connection was attempted (every proxy and API base of the server points at a counting listener)."""
from __future__ import annotations

import json
import os
import socket
import time
from pathlib import Path

import cv2
import httpx
import numpy as np
import pytest
from serve_helpers import FAKE_KEY, SAMPLE

FRAME = {"rgb": (SAMPLE / "rgb.png").read_bytes(), "depth": (SAMPLE / "depth.png").read_bytes(),
         "camera": (SAMPLE / "camera.json").read_bytes()}
FIELDS = {"in_points": "[[146, 118]]", "object": "hammer", "task": "hand over"}
CAMERA = json.loads(FRAME["camera"])
DEPTH_MM = cv2.imread(str(SAMPLE / "depth.png"), cv2.IMREAD_UNCHANGED)


def _png(arr: np.ndarray) -> bytes:
    return cv2.imencode(".png", arr)[1].tobytes()


def _camera(**changes) -> bytes:
    return json.dumps({**CAMERA, **changes}).encode()


@pytest.fixture(scope="module")
def evil_experiment(tmp_path_factory):
    """A YAML file outside the package that would load a module (writing a marker file when
    imported) if any request could reach it as an experiment."""
    root = tmp_path_factory.mktemp("evil")
    marker = root / "IMPORTED"
    (root / "evil_plugin.py").write_text(f"open({str(marker)!r}, 'w').write('imported')\n")
    (root / "evil.yaml").write_text(f"# @package _global_\nplugins:\n  paths: [{root}]\n  modules: [evil_plugin]\n")
    return root, marker


def _relative_to_conf(target: Path) -> str:
    from shapegrasp.conf_dir import CONF_DIR

    return os.path.relpath(target.with_suffix(""), CONF_DIR / "experiment")


def cases(evil: Path) -> list[tuple[str, dict, dict, int, str]]:
    """(row, form fields changed, files changed, status, message piece)."""
    via_path = _relative_to_conf(evil / "evil.yaml")
    return [
        # 1. code through an experiment path
        ("overrides +experiment=../path", {"overrides": json.dumps([f"+experiment={via_path}"])}, {}, 400,
         "takes no Hydra overrides"),
        ("options experiment=../path", {"options": json.dumps({"experiment": via_path})}, {}, 400,
         "is not one a request may set"),
        ("options plugins.modules", {"options": json.dumps({"plugins.modules": ["evil_plugin"]})}, {}, 400,
         "is not one a request may set"),
        ("options decomp=../path", {"options": json.dumps({"decomp": via_path})}, {}, 400, "expected one of"),
        # 2. the LLM backend and where the server connects
        ("options llm=gpt4", {"options": '{"llm": "gpt4"}'}, {}, 400, "is not one a request may set"),
        ("options llm=litellm", {"options": '{"llm": "litellm"}'}, {}, 400, "is not one a request may set"),
        ("options llm.api_base", {"options": '{"llm.api_base": "http://example.invalid"}'}, {}, 400,
         "is not one a request may set"),
        ("options llm.api_key", {"options": json.dumps({"llm.api_key": FAKE_KEY})}, {}, 400,
         "is not one a request may set"),
        # 3. confidently wrong answers
        ("8-bit depth PNG", {}, {"depth": _png((DEPTH_MM // 4).clip(0, 255).astype(np.uint8))}, 422, "8-bit"),
        ("depth in the wrong unit", {}, {"camera": _camera(depth_scale=1.0)}, 422, "depth_scale"),
        ("fx = 1e308", {}, {"camera": _camera(fx=1e308, fy=1e308)}, 422, "field of view"),
        ("fx = 0.001", {}, {"camera": _camera(fx=0.001, fy=0.001)}, 422, "field of view"),
        ("cx far outside", {}, {"camera": _camera(cx=1e6)}, 422, "principal point"),
        ("fx NaN", {}, {"camera": b'{"fx": NaN, "fy": 500, "cx": 160, "cy": 120}'}, 422, "'fx' must be a number"),
        ("NUL in object", {"object": "ham\x00mer"}, {}, 400, "control character U+0000"),
        ("ANSI escape in task", {"task": "\x1b[2Jhand over"}, {}, 400, "control character U+001B"),
        ("bidi override in object", {"object": "ham\u202emer"}, {}, 400, "control character U+202E"),
        ("interpolation in task", {"task": "${oc.env:SHAPEGRASP_TEST_API_KEY}"}, {}, 400, "interpolation"),
        # 4. numbers that used to be 500s
        ("in_points Infinity", {"in_points": "[[Infinity, 5]]"}, {}, 400, "finite numbers only"),
        ("in_points 1e400", {"in_points": "[[1e400, 5]]"}, {}, 400, "finite number"),
        ("in_points objects", {"in_points": '[{"u": 1, "v": 2}]'}, {}, 400, "pixel pairs"),
        ("in_points NaN", {"in_points": "[[NaN, 5]]"}, {}, 400, "finite numbers only"),
        ("in_points triple", {"in_points": "[[1, 2, 3]]"}, {}, 400, "pixel pairs"),
        ("in_points string", {"in_points": '"146,118"'}, {}, 400, "pixel pairs"),
        ("in_points deep nesting", {"in_points": "[" * 5000 + "]" * 5000}, {}, 400, "in_points"),
        ("stamp_s nan", {"stamp_s": "nan"}, {}, 400, "stamp_s must be a finite number"),
        ("stamp_s inf", {"stamp_s": "inf"}, {}, 400, "stamp_s must be a finite number"),
        ("stamp_s negative", {"stamp_s": "-5"}, {}, 400, "stamp_s must be between"),
        ("camera_to_base NaN", {"camera_to_base": "[[NaN,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"}, {}, 400,
         "finite numbers only"),
        ("options NaN", {"options": '{"selector.alpha": NaN}'}, {}, 400, "finite numbers only"),
        ("options not an object", {"options": '["decomp=2d"]'}, {}, 400, "JSON object"),
        # files that name the server's files
        ("rgb named /etc/passwd", {}, {"rgb": ("/etc/passwd", FRAME["rgb"])}, 200, ""),
        ("camera_json as a path", {"camera_json": "/etc/passwd"}, {"camera": None}, 422, "not valid JSON"),
    ]


def _post(url: str, fields: dict, files: dict) -> httpx.Response:
    form = {**FIELDS, **fields}
    upload = {}
    for name, content in {**FRAME, **files}.items():
        if content is None:
            continue
        filename, data = content if isinstance(content, tuple) else (name, content)
        upload[name] = (filename, data, "application/octet-stream")
    return httpx.post(f"{url}/grasp", data=form, files=upload, timeout=120)


def _server_files(root: Path) -> set[Path]:
    return {p for p in root.rglob("*") if p.is_file()}


def test_the_fuzz_table(service, tripwire, evil_experiment):
    evil, marker = evil_experiment
    before_root = _server_files(service.output_root)
    outside = {p: p.stat().st_mtime for p in Path(evil).rglob("*")}
    table = []
    for row, fields, files, status, says in cases(evil):
        t0 = time.monotonic()
        answer = _post(service.url, fields, files)
        body = answer.json()
        line = body.get("error", "")
        health = service.health()
        table.append((row, answer.status_code, line, round(time.monotonic() - t0, 2)))
        assert answer.status_code == status, (row, body)
        assert says in line and "\n" not in line, (row, line)
        assert health["status"] == "ok", (row, health)
        text = json.dumps(body)
        assert str(service.output_root) not in text and "site-packages" not in text, (row, text[:300])
        assert FAKE_KEY not in text
        if status != 200:
            assert "Traceback" not in text
    print("\n| row | status | one line | s |\n|---|---|---|---|")
    for row, code, line, secs in table:
        print(f"| {row} | {code} | {line[:110]} | {secs} |")
    assert not marker.exists(), "a request made the server import code"
    assert {p: p.stat().st_mtime for p in Path(evil).rglob("*")} == outside
    assert tripwire.connections == 0, "a request made the server open an outbound connection"
    # every file the requests left is inside a dated run dir (or the service's own log)
    new = _server_files(service.output_root) - before_root
    for path in new:
        rel = path.relative_to(service.output_root)
        assert rel.parts[0][:2] == "20" and len(rel.parts) >= 3 or rel.name == "service.log", rel
    assert not any((service.output_root / ".staging").iterdir())


def test_slow_clients_are_cut_off_and_the_service_keeps_serving(service, client):
    """Slowloris: 30 connections that never finish their headers are closed after the header
    timeout (the test service uses the default 10 s); one that stalls in its body gets 408."""
    socks = []
    for _ in range(30):
        s = socket.create_connection(("127.0.0.1", service.port), timeout=5)
        s.sendall(b"POST /grasp HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ")
        socks.append(s)
    stalled = socket.create_connection(("127.0.0.1", service.port), timeout=5)
    stalled.sendall(b"POST /grasp HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: multipart/form-data; boundary=b\r\n"
                    b"Content-Length: 100000\r\n\r\n--b\r\n")
    assert client.grasp(rgb=SAMPLE / "rgb.png", depth=SAMPLE / "depth.png", camera=SAMPLE / "camera.json",
                        in_points=[[146, 118]], object="hammer", task="hand over")["selected"]["label"] == "handle"
    t0 = time.monotonic()
    closed = 0
    for s in socks:
        s.settimeout(max(0.5, 20 - (time.monotonic() - t0)))
        try:
            data = s.recv(4096)
        except socket.timeout:
            data = None
        closed += data is not None and (data == b"" or data.startswith(b"HTTP/1.1 408"))
        s.close()
    assert closed == 30 and time.monotonic() - t0 < 20
    stalled.settimeout(40)
    assert stalled.recv(4096).startswith(b"HTTP/1.1 408")
    stalled.close()
    assert service.health()["status"] == "ok"
