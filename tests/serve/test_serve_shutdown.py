"""A worker's life on a one-worker service: recycled after --recycle-after requests, stopped and
replaced when a request runs past --request-timeout-s (504), and gone when the service stops."""
from __future__ import annotations

import signal
import time

import pytest
from serve_helpers import HERE, REPO, sample_request

from shapegrasp.client import GraspClient, GraspError
from shapegrasp.serve.process import ServiceProcess, pid_alive


def _ready_with_new_pid(svc, old_pid, timeout_s=120.0):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        slot = svc.health()["slots"][0]
        if slot["state"] == "idle" and slot["pid"] not in (None, old_pid):
            return slot
        time.sleep(0.2)
    raise AssertionError(f"the worker was not replaced in {timeout_s} s:\n{svc.log_tail()}")


def test_recycling_timeout_and_stop(tmp_path):
    svc = ServiceProcess(workers=1, output_root=tmp_path / "runs", cwd=REPO,
                         env={"SHAPEGRASP_CACHE_DIR": str(tmp_path / "cache")},
                         args=["--warmup", "imports", "--recycle-after", "2", "--request-timeout-s", "4",
                               "--override", f"plugins.paths=[{HERE / 'plugins'}]",
                               "--override", "plugins.modules=[service_test_segmenters]",
                               "--allow-option", "segmenter.plugin"])
    svc.start()
    pids: set[int] = set()
    try:
        with GraspClient(svc.url) as client:
            first = svc.health()["slots"][0]["pid"]
            for _ in range(2):
                assert client.grasp(**sample_request())["service"]["worker_pid"] == first
            recycled = _ready_with_new_pid(svc, first)  # retired after 2 requests: not a failure
            assert svc.health()["replaced"] == 0 and recycled["restarts"] == 1
            with pytest.raises(GraspError) as info:
                client.grasp(**sample_request(options={"segmenter.plugin": "sleepy"}))
            assert info.value.status == 504 and "ran longer than 4 s" in str(info.value)
            _ready_with_new_pid(svc, recycled["pid"])
            assert svc.health()["replaced"] == 1
            assert client.grasp(**sample_request())["selected"]["label"] == "handle"
        pids = set(svc.worker_pids)
    finally:
        code = svc.stop()
    assert code in (0, -signal.SIGTERM), svc.log_tail()
    assert len(pids) == 3 and not svc.leftovers and not any(pid_alive(p) for p in pids)
    assert "Application shutdown complete" in svc.log_tail(10)
