"""The service's disk and its processes: run dirs kept within retention limits, a full disk
answered with 503 while /health says degraded (on a real, small tmpfs), an output root owned by
one service, and workers that do not outlive a server killed with SIGKILL (the request it was
running leaves a staging folder, removed when the next service starts on that root)."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from serve_helpers import HERE, REPO, sample_request

from shapegrasp.client import GraspClient, GraspError
from shapegrasp.serve.process import ServiceProcess, pid_alive
from shapegrasp.serve.run_dirs import STAGING, Retention, RunDirs

TMPFS_MB = 8


def _dated_runs(root: Path) -> list[Path]:
    return sorted(run for day in root.iterdir() if day.is_dir() and not day.name.startswith(".")
                  for run in day.iterdir())


def _publish(dirs: RunDirs, payload: bytes = b"x" * 1000) -> Path:
    request_id, staging = dirs.new()
    (staging / "result.json").write_bytes(payload)
    return dirs.publish(request_id, staging)


def test_retention_keeps_the_newest_runs_by_count_size_and_age(tmp_path):
    dirs = RunDirs(tmp_path / "a", Retention(keep_runs=3, keep_days=0, keep_mb=0, min_free_mb=0))
    made = [_publish(dirs) for _ in range(5)]
    assert _dated_runs(dirs.root) == sorted(made[-3:]) and dirs.removed == 2
    dirs.close()

    by_size = RunDirs(tmp_path / "b", Retention(keep_runs=0, keep_days=0, keep_mb=0.01, min_free_mb=0))
    made = [_publish(by_size, b"y" * 4000) for _ in range(4)]  # 10 kB limit: two 4 kB runs fit
    assert _dated_runs(by_size.root) == sorted(made[-2:])
    by_size.close()

    first = RunDirs(tmp_path / "c", Retention(keep_runs=0, keep_days=0, keep_mb=0, min_free_mb=0))
    old = _publish(first)
    first.close()
    week_ago = time.time() - 8 * 86400
    os.utime(old, (week_ago, week_ago))
    restarted = RunDirs(tmp_path / "c", Retention(keep_runs=0, keep_days=7, keep_mb=0, min_free_mb=0))
    assert not old.exists() and restarted.removed == 1  # indexed at start, pruned by age
    restarted.close()


def test_an_output_root_has_one_owner_and_stale_staging_goes_at_start(tmp_path):
    first = RunDirs(tmp_path)
    left = tmp_path / STAGING / "cut-off-request"
    (left / "inputs").mkdir(parents=True)
    from shapegrasp.errors import ConfigError

    with pytest.raises(ConfigError, match="in use by another grasp service"):
        RunDirs(tmp_path)
    first.close()
    second = RunDirs(tmp_path)
    assert not left.exists() and second.cleaned == 1
    second.close()


@pytest.fixture
def small_disk(tmp_path):
    """A real 8 MiB tmpfs (needs root: mount); unmounted afterwards, also when the test fails."""
    mount = tmp_path / "disk"
    mount.mkdir()
    if os.geteuid() != 0:
        pytest.skip("mounting a small tmpfs to fill needs root")
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={TMPFS_MB}m", "tmpfs", str(mount)],
                          capture_output=True, text=True)
    if done.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {done.stderr.strip()}")
    try:
        yield mount
    finally:
        subprocess.run(["umount", "-l", str(mount)], capture_output=True)


def _fill(folder: Path) -> Path:
    filler = folder / "filler.bin"
    with open(filler, "wb") as fh:
        try:
            while True:
                fh.write(b"\0" * 65536)
                fh.flush()
        except OSError:
            pass
    return filler


def test_a_full_disk_is_503_and_degraded_until_space_is_back(tmp_path, small_disk):
    root = small_disk / "runs"
    svc = ServiceProcess(workers=1, output_root=root, cwd=REPO, log_path=tmp_path / "service.log",
                         env={"SHAPEGRASP_CACHE_DIR": str(tmp_path / "cache")},
                         args=["--warmup", "imports", "--keep-runs", "3", "--min-free-mb", "0"])
    svc.start()
    try:
        with GraspClient(svc.url, timeout=120) as client:
            for _ in range(5):
                assert client.grasp(**sample_request())["selected"]["label"] == "handle"
            assert len(_dated_runs(root)) == 3  # retention: the oldest two went
            filler = _fill(small_disk)
            with pytest.raises(GraspError) as info:
                client.grasp(**sample_request())
            assert info.value.status == 503 and info.value.type == "DiskFull", info.value.body
            assert "No space left on device" in str(info.value) and "\n" not in str(info.value)
            health = svc.health()
            assert health["status"] == "degraded" and health["disk"]["ok"] is False
            assert not any((root / STAGING).iterdir())  # the refused request left nothing half-written
            filler.unlink()
            assert client.grasp(**sample_request())["selected"]["label"] == "handle"
            assert svc.health()["status"] == "ok"
    finally:
        svc.stop()
    assert not svc.leftovers


def test_below_the_free_space_minimum_requests_are_refused_before_any_work(tmp_path, small_disk):
    svc = ServiceProcess(workers=1, output_root=small_disk / "runs", cwd=REPO, log_path=tmp_path / "service.log",
                         env={"SHAPEGRASP_CACHE_DIR": str(tmp_path / "cache")},
                         args=["--warmup", "imports", "--min-free-mb", str(TMPFS_MB * 2)])
    svc.start()
    try:
        with GraspClient(svc.url, timeout=120) as client:
            with pytest.raises(GraspError) as info:
                client.grasp(**sample_request())
            assert info.value.status == 503 and "below its minimum" in str(info.value)
            health = svc.health()
            assert health["status"] == "degraded" and health["disk"]["free_mb"] < TMPFS_MB * 2
    finally:
        svc.stop()


def test_kill_9_of_the_server_leaves_no_worker_and_the_next_start_cleans_up(tmp_path):
    root = tmp_path / "runs"
    args = ["--warmup", "imports", "--override", f"plugins.paths=[{HERE / 'plugins'}]",
            "--override", "plugins.modules=[service_test_segmenters]", "--allow-option", "segmenter.plugin"]
    env = {"SHAPEGRASP_CACHE_DIR": str(tmp_path / "cache")}
    svc = ServiceProcess(workers=2, output_root=root, cwd=REPO, env=env, args=args)
    svc.start()
    try:
        workers = {s["pid"] for s in svc.health()["slots"]}
        assert len(workers) == 2

        def slow() -> None:
            try:
                with GraspClient(svc.url, timeout=60) as c:
                    c.grasp(**sample_request(options={"segmenter.plugin": "sleepy"}))
            except GraspError:
                pass

        threading.Thread(target=slow, daemon=True).start()
        deadline = time.monotonic() + 30
        while not any((root / STAGING).iterdir()) and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(0.5)
        with pytest.raises(SystemExit):  # a second service on the same root is refused at once
            _second_service_on(root, env)
        os.kill(svc.proc.pid, signal.SIGKILL)
        svc.proc.wait(10)
        deadline = time.monotonic() + 10
        while any(pid_alive(p) for p in workers) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not [p for p in workers if pid_alive(p)], "workers outlived the killed server"
        assert len(list((root / STAGING).iterdir())) == 1  # the cut-off request's folder
    finally:
        svc.stop()
    again = ServiceProcess(workers=1, output_root=root, cwd=REPO, env=env, args=args)
    again.start()
    try:
        assert not any((root / STAGING).iterdir())
    finally:
        again.stop()


def _second_service_on(root: Path, env: dict[str, str]) -> None:
    done = subprocess.run([sys.executable, "-m", "shapegrasp.serve", "--output-root", str(root), "--port", "0",
                           "--warmup", "imports"], cwd=REPO, env={**os.environ, **env},
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "in use by another grasp service" in lines[0], done.stderr
    raise SystemExit
