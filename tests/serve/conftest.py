"""The real grasp service for the tests: ``python -m shapegrasp.serve`` on 127.0.0.1 (a free
port) with 2 workers, started once for the tests of this folder and always stopped, also
when a test fails; the stop checks that no worker process is left."""
from __future__ import annotations

import signal

import pytest
from serve_helpers import FAKE_KEY, FAKE_KEY_VAR, HERE, LIMIT_MB, MAX_PIXELS, REPO, Tripwire

from shapegrasp.serve.process import ServiceProcess


@pytest.fixture(scope="package")
def tripwire():
    wire = Tripwire()
    try:
        yield wire
    finally:
        wire.close()


@pytest.fixture(scope="package")
def service(tmp_path_factory, tripwire):
    root = tmp_path_factory.mktemp("serve")
    svc = ServiceProcess(
        workers=2, output_root=root / "runs", cwd=REPO,
        env={"SHAPEGRASP_CACHE_DIR": str(root / "cache"), FAKE_KEY_VAR: FAKE_KEY, **tripwire.env()},
        args=["--max-request-mb", str(LIMIT_MB), "--max-pixels", str(MAX_PIXELS), "--request-timeout-s", "120",
              "--warmup", "sample", "--log-level", "warning",
              "--override", f"plugins.paths=[{HERE / 'plugins'}]",
              "--override", "plugins.modules=[service_test_segmenters]",
              "--allow-option", "segmenter.plugin"])  # the test segmenters, chosen per request
    svc.start()
    try:
        yield svc
    finally:
        code = svc.stop()
        assert not svc.leftovers, f"worker processes left after the service stopped: {svc.leftovers}"
        # uvicorn shuts down gracefully on SIGTERM, then re-raises the signal: -15 is a clean stop
        assert code in (0, -signal.SIGTERM), f"the service exited with {code}:\n{svc.log_tail()}"


@pytest.fixture
def client(service):
    from shapegrasp.client import GraspClient

    with GraspClient(service.url, timeout=120) as c:
        yield c
