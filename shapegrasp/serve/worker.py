"""What runs inside a worker process: warm imports, composed configs and components kept
across requests, one request at a time.

A worker is started by :mod:`.pool` with :func:`init_worker` and :func:`warm_up`; then each
request is one :func:`handle` call with a picklable job dict (file paths in the request's
run dir, the fields, the request's allowed choices and values). One
:class:`~shapegrasp.api.Session` per process holds the operator's config (composed once per
set of choices, copied per request), the loaded plugins and the warm LLM backend; it is
closed when the worker exits. ``handle`` never raises for a problem of
the request: it returns ``{"ok": False, ...}`` with the CLI's one-line message.
"""
from __future__ import annotations

import errno
import os
import signal
import tempfile
import time
import traceback
from pathlib import Path
from typing import Any

_STATE: dict[str, Any] = {}
DISK_ERRNOS = (errno.ENOSPC, errno.EDQUOT, errno.EROFS)
SCENE = "scene=rgbd"
FIXED_SECTIONS = ("llm", "plugins", "components", "pipeline", "scene.plugin", "executor", "cache_dir")
PARENT_POLL_S = 0.25
HEAVY_MODULES = ("cv2", "numpy", "scipy.spatial", "shapely", "trimesh", "coacd", "open3d")


def init_worker(base_overrides: list[str], warmup: str, parent_pid: int | None = None) -> None:
    """Process initializer: remember the operator's overrides; Ctrl-C goes to the server only;
    the worker exits when the server process is gone (also after its kill -9)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    from ..api import Session

    _STATE.update(session=Session([SCENE, *base_overrides]), warmup=warmup)
    if parent_pid:
        follow_parent(parent_pid)
    import multiprocessing.util

    multiprocessing.util.Finalize(None, _close_session, exitpriority=10)


def follow_parent(parent_pid: int, every_s: float = PARENT_POLL_S) -> None:
    """Exit this process soon after ``parent_pid`` dies: the kernel re-parents an orphan, so
    ``getppid`` changes. A thread polls it (``PR_SET_PDEATHSIG`` would fire when the server's
    *thread* that started this worker ends, which happens in normal operation). The managed
    llama.cpp server a worker may run has PDEATHSIG on this worker, so it goes too."""
    import threading

    def watch() -> None:
        while os.getppid() == parent_pid:
            time.sleep(every_s)
        os._exit(70)  # EX_SOFTWARE: no clean-up is possible without the server

    if os.getppid() != parent_pid:
        os._exit(70)
    threading.Thread(target=watch, name="follow-parent", daemon=True).start()


def session() -> Any:
    """This worker's :class:`~shapegrasp.api.Session`: the operator's config (composed once per
    set of request choices), the plugins loaded, the components (the LLM backend) kept warm."""
    if "session" not in _STATE:  # handle() called outside a pool (a test, a script)
        from ..api import Session

        _STATE["session"] = Session([SCENE])
    return _STATE["session"]


def _close_session() -> None:
    sess = _STATE.pop("session", None)
    if sess is not None:
        sess.close()


def sample_dir() -> Path:
    """The bundled sample frame (shapegrasp/data/sample)."""
    import shapegrasp

    return Path(shapegrasp.__file__).resolve().parent / "data" / "sample"


def warm_up() -> dict[str, Any]:
    """Import the heavy libraries, compose the operator's config and resolve its plugins (a bad
    ``--override`` fails here, at start); with ``warmup=sample`` and the offline LLM, run the
    bundled sample once. Returns this process's id and what it did."""
    import importlib

    t0 = time.perf_counter()
    for name in HEAVY_MODULES:
        try:
            importlib.import_module(name)
        except ImportError:  # an optional library; the stage that needs it says so
            pass
    cfg = session().config
    session().load_plugins(cfg)
    ran_sample = False
    if _STATE.get("warmup") == "sample" and str(cfg.llm.get("plugin")) == "offline":
        import json

        folder = sample_dir()
        request = json.loads((folder / "request.json").read_text())
        with tempfile.TemporaryDirectory(prefix="shapegrasp-warmup-") as tmp:
            job = {"rgb": str(folder / "rgb.png"), "depth": str(folder / "depth.png"),
                   "camera": str(folder / "camera.json"), "in_points": request["in_points"],
                   "object": request["object"], "task": request["task"], "choices": [], "values": {},
                   "pictures": False, "run_dir": tmp}
            answer = handle(job)
            if not answer["ok"]:
                raise RuntimeError(f"warm-up on the bundled sample failed: {answer['message']}")
        ran_sample = True
    return {"pid": os.getpid(), "warm_s": round(time.perf_counter() - t0, 3), "ran_sample": ran_sample}


def request_config(job: dict[str, Any]) -> Any:
    """The operator's config with this request's allowed choices (composed once per choice
    tuple, then copied), its parameter values and its files and fields."""
    cfg = session().compose(job.get("choices", ()))
    check_fixed_sections(cfg, session().config, job.get("choices", ()))
    for key, value in (job.get("values") or {}).items():
        set_option(cfg, key, value)
    scene = cfg.scene
    scene.rgb, scene.depth, scene.camera = job["rgb"], job["depth"], job["camera"]
    scene.in_points = job["in_points"]
    for optional in ("mask", "confidence"):
        if job.get(optional):
            scene[optional] = job[optional]
    cfg.object, cfg.task = job["object"], job["task"]
    cfg.object_attributes = list(job.get("object_attributes") or [])
    cfg.pictures = bool(job.get("pictures"))
    frames = job.get("frames") or {}
    for key, value in frames.items():
        if value is not None:
            cfg.frames[key] = value
    return cfg


def check_fixed_sections(cfg: Any, base: Any, choices: Any) -> None:
    """A request's choices never change what the operator fixed (the LLM, the plugins loaded,
    the scene reader, the executor): a ConfigError naming the section otherwise."""
    from omegaconf import OmegaConf

    from ..errors import ConfigError

    for section in FIXED_SECTIONS:
        a, b = OmegaConf.select(cfg, section), OmegaConf.select(base, section)
        same = (OmegaConf.to_container(a, resolve=False) if OmegaConf.is_config(a) else a) == \
               (OmegaConf.to_container(b, resolve=False) if OmegaConf.is_config(b) else b)
        if not same:
            raise ConfigError(f"options {', '.join(choices)} would change '{section}', which only the operator "
                              f"sets (python -m shapegrasp.serve --override ...)")


def set_option(cfg: Any, key: str, value: Any) -> None:
    """Set one allowed parameter on the request's copy; ConfigError when this configuration has
    no such key (e.g. ``selector.omega`` with a selector that has no omega)."""
    from omegaconf import OmegaConf

    from ..errors import ConfigError

    parent, _, leaf = key.rpartition(".")
    node = OmegaConf.select(cfg, parent) if parent else cfg
    if node is None or not OmegaConf.is_dict(node) or leaf not in node:
        raise ConfigError(f"option {key} does not apply to this request's configuration "
                          f"(the chosen {parent or 'config'} has no '{leaf}')")
    node[leaf] = value


def handle(job: dict[str, Any]) -> dict[str, Any]:
    """Run one request into ``job["run_dir"]``; the result or a one-line error, secrets scrubbed."""
    from omegaconf import OmegaConf

    from ..atomic_io import write_json_atomic
    from ..errors import ShapeGraspError
    from .public_paths import public_paths
    from .redaction import env_secret_values, scrub_json, scrub_text

    run_dir = Path(job["run_dir"])
    t0 = time.perf_counter()
    secrets = env_secret_values()
    try:
        cfg = request_config(job)
        container = OmegaConf.to_container(cfg, resolve=False)
        secrets = env_secret_values(container)
        run_dir.mkdir(parents=True, exist_ok=True)
        (run_dir / "config.yaml").write_text(scrub_text(OmegaConf.to_yaml(cfg), secrets), encoding="utf-8")
        out = session().run(cfg, run_dir, write_pictures=bool(job.get("pictures")))
        result = public_paths(scrub_json(out.result, secrets), run_dir)
        if (run_dir / "result.json").is_file():  # the run dir moves when published: its paths too
            write_json_atomic(run_dir / "result.json", result)
        return {"ok": True, "result": result, "worker_s": round(time.perf_counter() - t0, 4),
                "pid": os.getpid()}
    except ShapeGraspError as exc:
        return _failure(exc, secrets, internal=False, run_dir=run_dir, t0=t0)
    except OSError as exc:
        if exc.errno in DISK_ERRNOS:  # the server's disk, not the request: 503, health says degraded
            return {**_failure(exc, secrets, internal=False, run_dir=run_dir, t0=t0), "disk_full": True}
        return _internal(exc, secrets, run_dir, t0)
    except Exception as exc:  # noqa: BLE001 - one readable line naming the stage, traceback to the log
        return _internal(exc, secrets, run_dir, t0)


def _internal(exc: BaseException, secrets: list[str], run_dir: Path, t0: float) -> dict[str, Any]:
    from .redaction import scrub_text

    tb = scrub_text(traceback.format_exc(), secrets)
    print(f"[shapegrasp.serve worker {os.getpid()}] internal error:\n{tb}", flush=True)
    return {**_failure(exc, secrets, internal=True, run_dir=run_dir, t0=t0), "traceback": tb}


def _failure(exc: BaseException, secrets: list[str], *, internal: bool, run_dir: Path, t0: float) -> dict[str, Any]:
    from .public_paths import public_text
    from .redaction import scrub_text

    # the files are the request's uploads: name them as uploaded, not by their path on the server
    message = public_text(scrub_text(str(exc), secrets), run_dir, uploads_by_name=True)
    return {"ok": False, "internal": internal, "type": type(exc).__name__,
            "types": [c.__name__ for c in type(exc).__mro__], "message": message,
            "stage": getattr(exc, "stage_slot", None), "worker_s": round(time.perf_counter() - t0, 4),
            "pid": os.getpid()}
