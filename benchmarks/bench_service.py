"""Load and fault figures for the grasp service, against the real server on 127.0.0.1.

Starts ``python -m shapegrasp.serve`` (``--workers`` processes), then:

- load: the bundled sample frame sent by 1, 2 and 4 concurrent clients (``--requests`` per
  level, bounded by ``--time-limit``): latency p50 / p95 and throughput, beside the CLI's
  per-frame wall time (``python -m shapegrasp`` on the same frame, ``--cli-runs`` runs after
  one warm-up, same cache) measured in the same run;
- faults: a worker killed (SIGKILL) mid-request (that request must fail cleanly with 503,
  the worker be replaced, the next requests succeed) and malformed uploads (truncated PNG,
  wrong-dtype depth, a huge image, a body over the limit, mismatched sizes), each of which
  must get a 4xx while the server keeps serving.

Prints markdown tables and writes ``bench_service.json`` / ``bench_service.md`` to ``--out``.

    .venv/bin/python benchmarks/bench_service.py --out /work/scratch/serve
    .venv/bin/python benchmarks/bench_service.py --quick          # a bounded smoke run
"""
from __future__ import annotations

import argparse
import io
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
SAMPLE = REPO / "shapegrasp" / "data" / "sample"
SLOW_OPTIONS = {"decomposer_2d.cache": False, "decomposer_3d.cache": False}  # real CoACD work each time


def sample_request(**extra: Any) -> dict[str, Any]:
    """The bundled sample as GraspClient.grasp arguments (files read into memory once)."""
    req = json.loads((SAMPLE / "request.json").read_text())
    return {"rgb": (SAMPLE / "rgb.png").read_bytes(), "depth": (SAMPLE / "depth.png").read_bytes(),
            "camera": json.loads((SAMPLE / "camera.json").read_text()), "in_points": req["in_points"],
            "object": req["object"], "task": req["task"], **extra}


def percentile(values: list[float], q: float) -> float:
    s = sorted(values)
    if not s:
        return float("nan")
    k = (len(s) - 1) * q
    lo, hi = int(k), min(int(k) + 1, len(s) - 1)
    return s[lo] + (s[hi] - s[lo]) * (k - lo)


def cli_baseline(runs: int, env: dict[str, str]) -> dict[str, Any]:
    """Wall time of ``python -m shapegrasp`` on the sample frame (scene=rgbd, no pictures), per run."""
    req = json.loads((SAMPLE / "request.json").read_text())
    times = []
    with tempfile.TemporaryDirectory(prefix="bench-cli-") as tmp:
        for i in range(runs + 1):  # the first warms the CoACD cache like the service's warm-up
            cmd = [sys.executable, "-m", "shapegrasp", f"hydra.run.dir={tmp}/{i}", "scene=rgbd",
                   f"scene.rgb={SAMPLE / 'rgb.png'}", f"scene.depth={SAMPLE / 'depth.png'}",
                   f"scene.camera={SAMPLE / 'camera.json'}", f"scene.in_points={req['in_points']}",
                   f"object={req['object']}", f"task={req['task']}", "pictures=false"]
            t0 = time.perf_counter()
            proc = subprocess.run(cmd, cwd=REPO, env=env, capture_output=True, text=True, timeout=300)
            if proc.returncode != 0:
                raise RuntimeError(f"the CLI failed: {proc.stderr.strip().splitlines()[-1:]}")
            if i:
                times.append(time.perf_counter() - t0)
    return {"runs": runs, "mean_s": statistics.mean(times), "min_s": min(times), "times_s": times}


def load_level(url: str, concurrency: int, n_requests: int, deadline: float) -> dict[str, Any]:
    """``n_requests`` sample requests from ``concurrency`` client threads (each its own connection)."""
    from shapegrasp.client import GraspClient, GraspError

    latencies: list[float] = []
    worker_s: list[float] = []
    errors: list[str] = []
    lock = threading.Lock()
    todo = iter(range(n_requests))
    req = sample_request()

    def client_loop() -> None:
        with GraspClient(url, timeout=300) as client:
            while time.monotonic() < deadline:
                with lock:
                    if next(todo, None) is None:
                        return
                t0 = time.perf_counter()
                try:
                    res = client.grasp(**req)
                except GraspError as exc:
                    with lock:
                        errors.append(str(exc))
                    continue
                with lock:
                    latencies.append(time.perf_counter() - t0)
                    worker_s.append(res["service"]["worker_s"])

    t0 = time.perf_counter()
    threads = [threading.Thread(target=client_loop) for _ in range(concurrency)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    wall = time.perf_counter() - t0
    return {"clients": concurrency, "requests": len(latencies) + len(errors), "ok": len(latencies),
            "errors": errors[:3], "p50_s": percentile(latencies, 0.5), "p95_s": percentile(latencies, 0.95),
            "throughput_rps": len(latencies) / wall if wall > 0 else 0.0, "wall_s": wall,
            "worker_p50_s": percentile(worker_s, 0.5)}


def kill_mid_request(url: str, health: Callable[[], dict[str, Any]], tries: int = 3) -> dict[str, Any]:
    """SIGKILL the worker running a (CoACD-bound) request; the request must get 503 and the pool
    heal; then three sample requests must succeed."""
    from shapegrasp.client import GraspClient, GraspError

    workers = health()["workers"]
    for attempt in range(1, tries + 1):
        outcome: dict[str, Any] = {}

        def slow(outcome: dict[str, Any] = outcome) -> None:
            with GraspClient(url, timeout=300) as c:
                try:
                    c.grasp(**sample_request(options=SLOW_OPTIONS))
                    outcome["status"] = 200
                except GraspError as exc:
                    outcome.update(status=exc.status, type=exc.type, error=str(exc))

        th = threading.Thread(target=slow)
        th.start()
        victim, t_end = None, time.monotonic() + 30
        while victim is None and th.is_alive() and time.monotonic() < t_end:
            busy = [s for s in health()["slots"] if s["state"] == "busy"]
            victim = busy[0]["pid"] if busy else None
            if victim is None:
                time.sleep(0.01)
        if victim is not None:
            os.kill(victim, signal.SIGKILL)
        t_kill = time.perf_counter()
        th.join(120)
        if outcome.get("status") == 200 or victim is None:
            continue  # the request finished before the kill landed: try again
        while health()["ready"] < workers and time.perf_counter() - t_kill < 180:
            time.sleep(0.05)
        replaced_s = time.perf_counter() - t_kill
        after = []
        with GraspClient(url, timeout=300) as c:
            for _ in range(3):
                try:
                    after.append(c.grasp(**sample_request())["selected"]["label"] is not None)
                except GraspError:
                    after.append(False)
        pids = {s["pid"] for s in health()["slots"]}
        return {"attempt": attempt, "killed_pid": victim, "status": outcome.get("status"), "type": outcome.get("type"),
                "error": outcome.get("error"), "replaced_in_s": replaced_s, "new_pid": victim not in pids,
                "next_ok": f"{sum(after)}/{len(after)}"}
    return {"attempt": tries, "status": None, "error": "the request always finished before the kill landed"}


def malformed_uploads(url: str, max_request_mb: float, max_pixels: int) -> list[dict[str, Any]]:
    """Each malformed upload must get a 4xx; the server must answer /health and a good request after."""
    import cv2
    import httpx
    import numpy as np

    from shapegrasp.client import GraspClient, GraspError

    npy = io.BytesIO()
    np.save(npy, np.zeros((240, 320), np.complex64))
    side = int((max_pixels * 1.5) ** 0.5) + 1
    cases = {
        "truncated PNG (rgb)": {"rgb": (SAMPLE / "rgb.png").read_bytes()[:20000]},
        "wrong dtype depth (complex64 .npy)": {"depth": npy.getvalue()},
        f"huge image ({side}x{side} PNG)": {"rgb": cv2.imencode(".png", np.zeros((side, side), np.uint8))[1].tobytes()},
        f"body over the limit ({max_request_mb + 1:g} MiB)": {"rgb": os.urandom(int((max_request_mb + 1) * 2**20))},
        "mismatched sizes (depth 120x100)": {"depth": cv2.imencode(".png", np.zeros((100, 120), np.uint16))[1].tobytes()},
        "not an image (GIF bytes)": {"rgb": b"GIF89a..."},
    }
    rows = []
    with GraspClient(url, timeout=300) as client:
        for name, files in cases.items():
            t0 = time.perf_counter()
            try:
                client.grasp(**sample_request(**files))
                status, msg = 200, "(accepted!)"
            except GraspError as exc:
                status, msg = exc.status, str(exc)
            alive = httpx.get(f"{url}/health", timeout=10).status_code == 200
            rows.append({"case": name, "status": status, "message": msg, "seconds": time.perf_counter() - t0,
                         "server_ok_after": alive})
        ok_after = client.grasp(**sample_request())["selected"]["label"] is not None
    rows.append({"case": "a good request after all of them", "status": 200 if ok_after else None,
                 "message": "", "seconds": 0.0, "server_ok_after": ok_after})
    return rows


def folder_mb(root: Path) -> float:
    """The size of the files under ``root``; files the service removes meanwhile count as gone."""
    total = 0
    for folder, _, names in os.walk(root):  # os.walk skips folders that vanish as it goes
        for name in names:
            try:
                total += os.lstat(os.path.join(folder, name)).st_size
            except FileNotFoundError:
                pass
    return total / 2**20


def run_dir_count(root: Path) -> int:
    """Published run dirs (``<day>/<run>``) under the output root, as the service lays them out."""
    count = 0
    for day in list(root.iterdir()) if root.is_dir() else []:
        if day.is_dir() and not day.name.startswith("."):
            try:
                count += sum(1 for d in os.scandir(day) if d.is_dir())
            except FileNotFoundError:  # a day folder emptied and removed by retention
                pass
    return count


def retention_run(a: argparse.Namespace, env: dict[str, str]) -> int:
    """Sustained load with retention on: the output root's size and run count every 30 s."""
    from shapegrasp.client import GraspClient, GraspError
    from shapegrasp.serve.process import ServiceProcess

    root = a.out / "retention_runs"
    rows: list[dict[str, Any]] = []
    done, failed = [0], [0]
    with ServiceProcess(workers=a.workers, output_root=root, cwd=REPO, env=env, log_path=a.out / "retention.log",
                        args=["--keep-runs", str(a.keep_runs), "--log-level", "warning"]) as svc:
        stop = time.monotonic() + 60 * a.retention_minutes

        def client_loop() -> None:
            with GraspClient(svc.url, timeout=120) as c:
                while time.monotonic() < stop:
                    try:
                        c.grasp(**sample_request())
                    except GraspError:  # counted: retention must not cost requests
                        failed[0] += 1
                    done[0] += 1

        threads = [threading.Thread(target=client_loop) for _ in range(2)]
        for th in threads:
            th.start()
        t0 = time.monotonic()
        while any(th.is_alive() for th in threads):
            time.sleep(min(30.0, max(0.1, stop - time.monotonic())))
            rows.append({"t_s": round(time.monotonic() - t0), "requests": done[0], "run_dirs": run_dir_count(root),
                         "mb": round(folder_mb(root), 2), "disk": svc.health()["disk"]})
        for th in threads:
            th.join()
    lines = [f"Retention: {a.retention_minutes:g} min of requests from 2 clients, --keep-runs {a.keep_runs}, "
             f"{a.workers} workers", "", "| t | requests so far | run dirs | output root MB | removed |",
             "|---|---|---|---|---|"]
    lines += [f"| {r['t_s']} s | {r['requests']} | {r['run_dirs']} | {r['mb']} | {r['disk']['runs_removed']} |"
              for r in rows]
    lines += ["", f"{done[0]} requests, {failed[0]} failed"]
    text = "\n".join(lines)
    print(text)
    (a.out / "bench_service_retention.md").write_text(text + "\n")
    flat = all(r["run_dirs"] <= a.keep_runs for r in rows)
    return 0 if flat and not failed[0] and not svc.leftovers else 1


def tables(report: dict[str, Any]) -> str:
    cli = report["cli"]
    lines = [f"Grasp service, bundled sample (320x240), {report['workers']} workers, {report['machine']}", "",
             "| clients | requests | p50 latency | p95 latency | throughput | worker time p50 |",
             "|---|---|---|---|---|---|"]
    for r in report["load"]:
        lines.append(f"| {r['clients']} | {r['ok']}/{r['requests']} | {r['p50_s']:.3f} s | {r['p95_s']:.3f} s "
                     f"| {r['throughput_rps']:.2f} req/s | {r['worker_p50_s']:.3f} s |")
    if cli:
        lines.append(f"| CLI (`python -m shapegrasp`, one process per frame) | {cli['runs']} | "
                     f"{cli['mean_s']:.2f} s mean | min {cli['min_s']:.2f} s | {1 / cli['mean_s']:.2f} frames/s | – |")
    lines += ["", f"service start (workers warm): {report['startup_s']:.1f} s", "",
              "| fault | HTTP status | answer | server fine after |", "|---|---|---|---|"]
    k = report["kill"]
    lines.append(f"| worker SIGKILLed mid-request (pid {k.get('killed_pid')}) | {k.get('status')} | "
                 f"{k.get('error')} | replaced in {k.get('replaced_in_s', float('nan')):.1f} s "
                 f"(new pid: {k.get('new_pid')}); next requests ok {k.get('next_ok')} |")
    for r in report["malformed"]:
        lines.append(f"| {r['case']} | {r['status']} | {r['message'][:160]} | {r['server_ok_after']} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    sys.path.insert(0, str(REPO))
    from shapegrasp.serve.process import ServiceProcess

    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--levels", default="1,2,4,8", help="concurrent clients per level")
    p.add_argument("--requests", type=int, default=16, help="requests per level")
    p.add_argument("--cli-runs", type=int, default=3)
    p.add_argument("--time-limit", type=float, default=300.0, help="seconds for all load levels together")
    p.add_argument("--max-request-mb", type=float, default=8.0)
    p.add_argument("--max-pixels", type=int, default=25_000_000)
    p.add_argument("--out", type=Path, default=REPO / "outputs" / "bench_service")
    p.add_argument("--quick", action="store_true", help="1 and 2 clients, 3 requests each, 1 CLI run")
    p.add_argument("--retention-minutes", type=float, default=0.0, help=(
        "instead of the load levels and faults: this many minutes of back-to-back requests from 2 clients "
        "with --keep-runs, sampling the output root's size every 30 s (does retention hold the disk flat?)"))
    p.add_argument("--keep-runs", type=int, default=50, help="the service's --keep-runs for --retention-minutes")
    a = p.parse_args(argv)
    if a.quick:
        a.levels, a.requests, a.cli_runs = "1,2", 3, 1
    a.out.mkdir(parents=True, exist_ok=True)
    env = {**os.environ, "SHAPEGRASP_CACHE_DIR": str(a.out / "cache")}
    if a.retention_minutes:
        return retention_run(a, env)
    load = os.getloadavg()
    report: dict[str, Any] = {"workers": a.workers, "machine": f"{os.cpu_count()} CPUs, load {load[0]:.1f} at start"}
    report["cli"] = cli_baseline(a.cli_runs, env) if a.cli_runs else None
    t0 = time.perf_counter()
    with ServiceProcess(workers=a.workers, output_root=a.out / "runs", cwd=REPO, env=env,
                        args=["--max-request-mb", str(a.max_request_mb), "--max-pixels", str(a.max_pixels),
                              "--log-level", "warning", *(f"--allow-option={k}" for k in SLOW_OPTIONS)]) as svc:
        report["startup_s"] = time.perf_counter() - t0
        deadline = time.monotonic() + a.time_limit
        report["load"] = [load_level(svc.url, int(c), a.requests, deadline) for c in a.levels.split(",")]
        report["kill"] = kill_mid_request(svc.url, svc.health)
        report["malformed"] = malformed_uploads(svc.url, a.max_request_mb, a.max_pixels)
    report["leftover_workers"] = svc.leftovers
    text = tables(report) + f"\n\nworker processes left after stop: {svc.leftovers or 'none'}\n"
    print(text)
    (a.out / "bench_service.md").write_text(text)
    (a.out / "bench_service.json").write_text(json.dumps(report, indent=1, default=str))
    ok = (report["kill"].get("status") == 503 and all(400 <= r["status"] < 500 for r in report["malformed"][:-1])
          and report["malformed"][-1]["server_ok_after"] and not svc.leftovers)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
