"""A pool of warm worker processes, each replaced on its own when it dies.

Each slot is a one-process :class:`~concurrent.futures.ProcessPoolExecutor` (spawn), so a
worker that is killed or crashes breaks only its own slot: the request it was running
fails cleanly (503, "retry"), the slot is rebuilt and warmed in the background, and the
other workers go on. A request that runs past the timeout gets its worker killed (504).
Free slots wait in an asyncio queue; a request beyond ``max_queue`` waiting ones gets 503.
"""
from __future__ import annotations

import asyncio
import logging
import multiprocessing
import os
import signal
import time
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from typing import Any

from . import worker
from .http_errors import ServiceError
from .settings import ServiceSettings

log = logging.getLogger("shapegrasp.serve")
START_TIMEOUT_S = 300.0


@dataclass
class WorkerSlot:
    """One worker process and what the server knows about it."""

    index: int
    executor: ProcessPoolExecutor | None = None
    pid: int | None = None
    state: str = "starting"  # starting | idle | busy | stopped
    served: int = 0
    restarts: int = 0
    warm_configs: set[tuple[str, ...]] = field(default_factory=set)
    busy_since: float | None = None
    request_id: str | None = None

    def describe(self) -> dict[str, Any]:
        busy = None if self.busy_since is None else round(time.monotonic() - self.busy_since, 3)
        return {"index": self.index, "pid": self.pid, "state": self.state, "served": self.served,
                "restarts": self.restarts, "warm_configs": len(self.warm_configs),
                "busy_s": busy, "request_id": self.request_id}


class WorkerPool:
    """``await start()``, then ``await run(job, request_id)`` from request handlers, ``await close()``."""

    def __init__(self, settings: ServiceSettings) -> None:
        self.settings = settings
        self.slots = [WorkerSlot(i) for i in range(settings.workers)]
        self._free: asyncio.Queue[WorkerSlot] = asyncio.Queue()
        self._waiting = 0
        self._closing = False
        self._tasks: set[asyncio.Task[Any]] = set()
        self.replaced = 0

    # -- lifecycle ---------------------------------------------------------------------
    def _new_executor(self) -> ProcessPoolExecutor:
        return ProcessPoolExecutor(max_workers=1, mp_context=multiprocessing.get_context("spawn"),
                                   initializer=worker.init_worker,
                                   initargs=(list(self.settings.overrides), self.settings.warmup, os.getpid()))

    def _start_blocking(self, slot: WorkerSlot) -> None:
        """Start (or restart) a slot's process and wait for its warm-up (in a thread)."""
        old, slot.executor = slot.executor, None
        if old is not None:
            old.shutdown(wait=False, cancel_futures=True)
        executor = self._new_executor()
        try:
            info = executor.submit(worker.warm_up).result(timeout=START_TIMEOUT_S)
        except BaseException:
            executor.shutdown(wait=False, cancel_futures=True)
            raise
        slot.executor, slot.pid, slot.warm_configs = executor, int(info["pid"]), {()}
        log.info("worker %d ready (pid %d, warm-up %.1f s)", slot.index, slot.pid, info["warm_s"])

    async def start(self) -> None:
        """Start every worker and wait until all are warm; a failing warm-up (a bad operator
        override) raises with its one-line message."""
        await asyncio.gather(*(asyncio.to_thread(self._start_blocking, s) for s in self.slots))
        for slot in self.slots:
            slot.state = "idle"
            self._free.put_nowait(slot)

    def _replace(self, slot: WorkerSlot) -> None:
        """Rebuild a slot in the background; it rejoins the free queue once warm."""
        slot.state, slot.pid, slot.busy_since, slot.request_id = "starting", None, None, None
        slot.restarts += 1
        self.replaced += 1

        async def rebuild() -> None:
            delay = 1.0
            while not self._closing:
                try:
                    await asyncio.to_thread(self._start_blocking, slot)
                except Exception as exc:  # noqa: BLE001 - keep trying; the log says why
                    log.error("worker %d failed to restart: %s; retrying in %.0f s", slot.index, exc, delay)
                    await asyncio.sleep(delay)
                    delay = min(delay * 2, 30.0)
                    continue
                if self._closing:
                    break
                slot.state = "idle"
                self._free.put_nowait(slot)
                return

        task = asyncio.get_running_loop().create_task(rebuild())
        self._tasks.add(task)
        task.add_done_callback(self._tasks.discard)

    async def close(self, timeout_s: float = 15.0) -> None:
        """Stop every worker: ask them to exit (their components close), kill what is left."""
        self._closing = True
        for task in list(self._tasks):
            task.cancel()
        pids = [s.pid for s in self.slots if s.pid]
        executors = [s.executor for s in self.slots if s.executor is not None]
        for slot in self.slots:
            slot.state = "stopped"
        try:
            await asyncio.wait_for(asyncio.gather(*(asyncio.to_thread(e.shutdown, True, cancel_futures=True)
                                                    for e in executors)), timeout_s)
        except asyncio.TimeoutError:
            log.warning("workers still running after %.0f s: killing them", timeout_s)
            for pid in pids:
                _kill(pid)

    # -- requests ----------------------------------------------------------------------
    async def run(self, job: dict[str, Any], request_id: str) -> dict[str, Any]:
        """Run one job on a free worker; ServiceError 503 (queue full, worker died) or 504."""
        if self._closing:
            raise ServiceError(503, "the service is shutting down; retry on another instance", type_="Unavailable")
        if self._free.empty() and self._waiting >= self.settings.max_queue:
            raise ServiceError(503, f"all {len(self.slots)} workers are busy and {self._waiting} requests are "
                               "waiting; retry later", type_="Busy", headers={"Retry-After": "2"})
        while True:
            self._waiting += 1
            try:
                slot = await self._free.get()
            finally:
                self._waiting -= 1
            try:
                future = self._submit(slot, job)
                break
            except BrokenProcessPool:  # it died while idle, before this job: rebuild it, take another
                self._replace(slot)
        slot.state, slot.busy_since, slot.request_id = "busy", time.monotonic(), request_id
        waiting = asyncio.wrap_future(future)
        waiting.add_done_callback(lambda f: f.cancelled() or f.exception())  # retrieved, never logged
        try:
            answer = await asyncio.wait_for(asyncio.shield(waiting), self.settings.request_timeout_s)
        except asyncio.TimeoutError:
            _kill(slot.pid)
            self._replace(slot)
            raise ServiceError(504, f"the request ran longer than {self.settings.request_timeout_s:g} s "
                               "(--request-timeout-s); its worker was stopped and is being replaced",
                               type_="Timeout") from None
        except BrokenProcessPool:
            pid = slot.pid
            self._replace(slot)
            raise ServiceError(503, f"the worker process (pid {pid}) died while running this request "
                               "(killed or crashed); it is being replaced: retry the request",
                               type_="WorkerDied", headers={"Retry-After": "1"}) from None
        except asyncio.CancelledError:  # the request was dropped: free the worker when its job ends
            waiting.add_done_callback(lambda f: self._settle(slot, job, f))
            raise
        self._release(slot, job)
        return answer

    def _settle(self, slot: WorkerSlot, job: dict[str, Any], done: asyncio.Future[Any]) -> None:
        if not done.cancelled() and isinstance(done.exception(), BrokenProcessPool):
            self._replace(slot)
        else:
            self._release(slot, job)

    def _release(self, slot: WorkerSlot, job: dict[str, Any]) -> None:
        """A job ended normally: the slot goes back to the free queue (or is recycled)."""
        slot.served += 1
        slot.warm_configs.add(tuple(job.get("choices", ())))
        if self.settings.recycle_after and slot.served % self.settings.recycle_after == 0:
            self._retire(slot)
        else:
            slot.state, slot.busy_since, slot.request_id = "idle", None, None
            self._free.put_nowait(slot)

    def _submit(self, slot: WorkerSlot, job: dict[str, Any]) -> Any:
        if slot.executor is None:
            raise BrokenProcessPool("no executor")
        return slot.executor.submit(worker.handle, job)

    def _retire(self, slot: WorkerSlot) -> None:
        """Replace a worker that served ``recycle_after`` requests (memory hygiene)."""
        self._replace(slot)
        self.replaced -= 1  # not a failure

    def describe(self) -> dict[str, Any]:
        ready = sum(s.state in ("idle", "busy") for s in self.slots)
        return {"workers": len(self.slots), "ready": ready, "busy": sum(s.state == "busy" for s in self.slots),
                "waiting": self._waiting, "replaced": self.replaced,
                "warm_configs": len(set().union(*(s.warm_configs for s in self.slots))),
                "slots": [s.describe() for s in self.slots]}


def _kill(pid: int | None) -> None:
    if not pid:
        return
    try:
        os.kill(pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
