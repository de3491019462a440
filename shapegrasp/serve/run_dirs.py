"""One run dir per request, published atomically, kept within retention limits.

A request works in ``<root>/.staging/<request-id>/`` (its uploads under ``inputs/``, then
the worker's ``result.json``, pictures and transcript, or the service's ``error.json``);
when it is done the folder is renamed to ``<root>/<YYYY-MM-DD>/<request-id>/`` in one step,
so a reader of the dated folders never sees a run half-written, and two requests never
share a folder (the id is a timestamp plus 48 random bits).

One service owns an output root (a lock file, ``<root>/.lock``); at start it removes what
an earlier process left in ``.staging`` (a request cut off by a kill) and indexes the dated
runs. After each publish the oldest runs go until at most ``keep_runs`` remain, none is older
than ``keep_days`` and together they take at most ``keep_mb`` (0: no such limit). A write the
disk refuses (full, quota, read-only) is a 503 and marks the disk degraded in ``/health``
until a later write succeeds; below ``min_free_mb`` free, new requests get 503 before any work.
"""
from __future__ import annotations

import errno
import fcntl
import os
import shutil
import threading
import time
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..atomic_io import write_json_atomic
from ..errors import ConfigError
from .http_errors import ServiceError

STAGING = ".staging"
LOCK = ".lock"
DISK_ERRNOS = (errno.ENOSPC, errno.EDQUOT, errno.EROFS)
MB = 1024 * 1024


@dataclass(frozen=True)
class Retention:
    """How much the service keeps (0: no limit of that kind)."""

    keep_runs: int = 1000
    keep_days: float = 7.0
    keep_mb: float = 2048.0
    min_free_mb: float = 256.0


@dataclass
class _Run:
    path: Path
    published: float
    bytes: int


def folder_bytes(path: Path) -> int:
    total = 0
    for root, _dirs, files in os.walk(path):
        for name in files:
            try:
                total += os.lstat(os.path.join(root, name)).st_size
            except OSError:
                pass
    return total


def disk_full_error(exc: OSError) -> ServiceError:
    return ServiceError(503, f"the server cannot write its run dir ({os.strerror(exc.errno or 0)}): the "
                        "operator must free disk space; retry later or on another instance", type_="DiskFull",
                        headers={"Retry-After": "30"})


class RunDirs:
    """Where the service's requests write (``root`` is the service's output root)."""

    def __init__(self, root: Path, retention: Retention | None = None) -> None:
        self.root = Path(root).resolve()
        self.retention = retention or Retention()
        self._lock = threading.Lock()
        self._runs: list[_Run] = []
        self.removed = 0
        self.last_disk_error: str | None = None
        (self.root / STAGING).mkdir(parents=True, exist_ok=True)
        self._lock_fd = self._take_root()
        self.cleaned = self._clean_staging()
        self._index()
        self.prune()

    # -- ownership and start-up -----------------------------------------------------------
    def _take_root(self) -> int:
        fd = os.open(self.root / LOCK, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.pread(fd, 32, 0).decode("ascii", "replace").strip() or "?"
            os.close(fd)
            raise ConfigError(f"output root {self.root} is in use by another grasp service (pid {holder}); "
                              "give each service its own --output-root") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, str(os.getpid()).encode(), 0)
        return fd

    def close(self) -> None:
        if self._lock_fd is not None:
            os.close(self._lock_fd)  # releases the flock
            self._lock_fd = None

    def _clean_staging(self) -> int:
        """Remove what an earlier process left half-written (this service owns the root)."""
        n = 0
        for entry in (self.root / STAGING).iterdir():
            shutil.rmtree(entry, ignore_errors=True) if entry.is_dir() else entry.unlink(missing_ok=True)
            n += 1
        return n

    def _index(self) -> None:
        runs = []
        for day in self.root.iterdir():
            if day.name.startswith(".") or not day.is_dir():
                continue
            for run in day.iterdir():
                if run.is_dir():
                    runs.append(_Run(run, run.stat().st_mtime, folder_bytes(run)))
        self._runs = sorted(runs, key=lambda r: r.published)

    # -- one request ------------------------------------------------------------------------
    def new(self) -> tuple[str, Path]:
        """A fresh request id and its (new, empty) staging folder; 503 when the disk is short."""
        free_mb = self.free_mb()
        if self.retention.min_free_mb and free_mb < self.retention.min_free_mb:
            self.last_disk_error = f"{free_mb:.0f} MB free, below --min-free-mb {self.retention.min_free_mb:g}"
            raise ServiceError(503, f"the server's disk has {free_mb:.0f} MB free, below its minimum of "
                               f"{self.retention.min_free_mb:g} MB; retry later or on another instance",
                               type_="DiskFull", headers={"Retry-After": "30"})
        request_id = f"{time.strftime('%H%M%S')}-{uuid.uuid4().hex[:12]}"
        staging = self.root / STAGING / request_id
        try:
            staging.mkdir(parents=True)
        except OSError as exc:
            raise self.disk_failure(exc) from None
        return request_id, staging

    def publish(self, request_id: str, staging: Path, *, error: dict[str, Any] | None = None,
                keep_inputs: bool = True) -> Path:
        """Write ``error.json`` when the request failed, then move the folder to its dated place.
        A write the disk refuses: the folder is dropped and a 503 ServiceError raised."""
        try:
            if error is not None:
                write_json_atomic(staging / "error.json", error)
            if not keep_inputs:
                shutil.rmtree(staging / "inputs", ignore_errors=True)
            final = self.root / time.strftime("%Y-%m-%d") / request_id
            final.parent.mkdir(parents=True, exist_ok=True)
            os.rename(staging, final)
        except OSError as exc:
            self.discard(staging)
            raise self.disk_failure(exc) from None
        self.last_disk_error = None
        with self._lock:
            self._runs.append(_Run(final, time.time(), folder_bytes(final)))
        self.prune()
        return final

    def disk_failure(self, exc: OSError) -> Exception:
        if exc.errno in DISK_ERRNOS:
            self.last_disk_error = os.strerror(exc.errno or 0)
            return disk_full_error(exc)
        return exc

    def note_disk_full(self, message: str) -> None:
        """A worker's write failed for lack of space (health says degraded until a write succeeds)."""
        self.last_disk_error = message

    def discard(self, staging: Path) -> None:
        """Drop the staging folder of a request refused before it reached a worker."""
        shutil.rmtree(staging, ignore_errors=True)

    # -- retention ----------------------------------------------------------------------------
    def prune(self) -> int:
        """Remove the oldest runs beyond the limits; returns how many went."""
        r = self.retention
        doomed: list[_Run] = []
        with self._lock:
            now = time.time()
            total = sum(run.bytes for run in self._runs)
            while self._runs:
                oldest = self._runs[0]
                over = ((r.keep_runs and len(self._runs) > r.keep_runs)
                        or (r.keep_mb and total > r.keep_mb * MB)
                        or (r.keep_days and now - oldest.published > r.keep_days * 86400))
                if not over:
                    break
                doomed.append(self._runs.pop(0))
                total -= oldest.bytes
        for run in doomed:
            shutil.rmtree(run.path, ignore_errors=True)
            try:
                run.path.parent.rmdir()  # the dated folder, once empty
            except OSError:
                pass
        self.removed += len(doomed)
        return len(doomed)

    # -- what /health says ------------------------------------------------------------------
    def free_mb(self) -> float:
        return shutil.disk_usage(self.root).free / MB

    def describe(self) -> dict[str, Any]:
        with self._lock:
            kept, kept_bytes = len(self._runs), sum(run.bytes for run in self._runs)
        free = self.free_mb()
        ok = self.last_disk_error is None and not (self.retention.min_free_mb and free < self.retention.min_free_mb)
        return {"ok": ok, "free_mb": round(free, 1), "min_free_mb": self.retention.min_free_mb,
                "problem": self.last_disk_error, "runs_kept": kept, "runs_kept_mb": round(kept_bytes / MB, 2),
                "runs_removed": self.removed, "keep_runs": self.retention.keep_runs,
                "keep_days": self.retention.keep_days, "keep_mb": self.retention.keep_mb}

    def relative(self, path: Path) -> str:
        """A run dir as the answer names it: relative to the output root."""
        try:
            return Path(path).resolve().relative_to(self.root).as_posix()
        except ValueError:
            return Path(path).name
