"""Run the grasp service as a child process: start it on a free port, wait until its workers
are warm, stop it (SIGTERM, then SIGKILL) and check that no worker process is left.

    with ServiceProcess(workers=2, output_root=tmp / "runs") as svc:
        GraspClient(svc.url).health()

Used by the tests and ``benchmarks/bench_service.py``; handy in a robot's launch script.
"""
from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any


def free_port(host: str = "127.0.0.1") -> int:
    """A TCP port nobody listens on right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind((host, 0))
        return int(s.getsockname()[1])


def pid_alive(pid: int) -> bool:
    """Whether a process runs (a zombie, exited but not yet reaped, counts as gone)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii") as fh:
            return fh.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return True  # no /proc: trust kill(0)


class ServiceProcess:
    """``python -m shapegrasp.serve`` in a subprocess (its log in ``log_path``)."""

    def __init__(self, *, workers: int = 2, output_root: Path, args: Sequence[str] = (),
                 env: dict[str, str] | None = None, cwd: Path | None = None, start_timeout_s: float = 240.0,
                 host: str = "127.0.0.1", log_path: Path | None = None) -> None:
        self.host, self.port = host, free_port(host)
        self.url = f"http://{host}:{self.port}"
        self.output_root = Path(output_root).resolve()
        self.output_root.mkdir(parents=True, exist_ok=True)
        self.log_path = Path(log_path) if log_path is not None else self.output_root / "service.log"
        self.cmd = [sys.executable, "-m", "shapegrasp.serve", "--host", host, "--port", str(self.port),
                    "--workers", str(workers), "--output-root", str(self.output_root), *args]
        self.env = {**os.environ, **(env or {})}
        self.cwd = cwd
        self.start_timeout_s = start_timeout_s
        self.proc: subprocess.Popen[bytes] | None = None
        self.worker_pids: set[int] = set()
        self.leftovers: list[int] = []

    def __enter__(self) -> ServiceProcess:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def start(self) -> None:
        import httpx

        log = open(self.log_path, "ab")
        self.proc = subprocess.Popen(self.cmd, cwd=self.cwd, env=self.env, stdout=log, stderr=subprocess.STDOUT)
        log.close()
        deadline = time.monotonic() + self.start_timeout_s
        try:
            while time.monotonic() < deadline:
                if self.proc.poll() is not None:
                    raise RuntimeError(f"the service exited with {self.proc.returncode} while starting:\n"
                                       + self.log_tail())
                try:
                    health = httpx.get(f"{self.url}/health", timeout=2.0).json()
                    if health.get("workers") and health.get("ready") == health.get("workers"):  # disk aside
                        self.note_workers(health)
                        return
                except (httpx.HTTPError, ValueError):
                    pass
                time.sleep(0.25)
            raise RuntimeError(f"the service did not get ready in {self.start_timeout_s:.0f} s:\n" + self.log_tail())
        except BaseException:
            self.stop()
            raise

    def note_workers(self, health: dict[str, Any]) -> None:
        """Remember the worker pids a /health answer names (checked for leftovers at stop)."""
        self.worker_pids |= {s["pid"] for s in health.get("slots", []) if s.get("pid")}

    def health(self) -> dict[str, Any]:
        import httpx

        info = httpx.get(f"{self.url}/health", timeout=5.0).json()
        self.note_workers(info)
        return info

    def stop(self, timeout_s: float = 45.0) -> int | None:
        """SIGTERM (in-flight requests finish, workers exit), SIGKILL after ``timeout_s``;
        then kill any worker still alive. Returns the server's exit code."""
        if self.proc is None:
            return None
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout_s)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(10)
        deadline = time.monotonic() + 10.0
        while self.leftover_workers() and time.monotonic() < deadline:
            time.sleep(0.1)
        self.leftovers = self.leftover_workers()
        for pid in self.leftovers:
            try:
                os.kill(pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
        return self.proc.returncode

    def leftover_workers(self) -> list[int]:
        return sorted(p for p in self.worker_pids if pid_alive(p))

    def log_tail(self, n: int = 40) -> str:
        try:
            return "\n".join(self.log_path.read_text(errors="replace").splitlines()[-n:])
        except OSError:
            return "(no log)"
