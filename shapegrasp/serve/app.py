"""The grasp service's HTTP API (FastAPI): ``POST /grasp``, ``GET /health``, docs at ``/docs``.

``POST /grasp`` takes one frame as multipart/form-data and answers what ``result.json``
holds (plus ``request_id``, ``run_dir`` and, on request, the pictures as base64 PNGs and the 3D view as a
base64 GLB);
``grasp_pose`` is the grasp as ROS ``PoseStamped`` fields in the camera frame and, with
``camera_to_base``, in the robot base frame. A refusal or failure answers
``{"error": <the CLI's one line>, "type", "stage", "status", ...}`` with a 4xx/5xx status
(see :mod:`.http_errors`).
"""
from __future__ import annotations

import asyncio
import base64
import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from pathlib import Path
from typing import Annotated, Any

from fastapi import FastAPI, File, Form, Request, UploadFile
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, RedirectResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from .body_limit import BodySizeLimit
from .grasp_job import build_job
from .http_errors import ServiceError, cli_line, error_body, status_for
from .pool import WorkerPool
from .redaction import env_secret_values, scrub_json
from .request_options import RequestOptions
from .run_dirs import RunDirs
from .settings import ServiceSettings

log = logging.getLogger("shapegrasp.serve")

DESCRIPTION = """ShapeGrasp as a service: one RGB-D frame, a few in-points on the object, its name
and a task in; the part to grasp and a top-down grasp pose out (the content of the CLI's
result.json, with `grasp_pose` in ROS PoseStamped fields). Workers stay warm between requests."""


def _json(status: int, body: dict[str, Any], headers: dict[str, str] | None = None) -> JSONResponse:
    return JSONResponse(scrub_json(body, env_secret_values()), status_code=status, headers=headers)


def create_app(settings: ServiceSettings | None = None, options: RequestOptions | None = None) -> FastAPI:
    """The ASGI app; the worker pool starts with the app's lifespan (uvicorn's startup).
    ``options``: the per-request allowlist (built from the operator's config when not given;
    a ConfigError names a bad ``--override`` or ``--allow-option``)."""
    settings = settings or ServiceSettings()
    allowlist = options or request_options_for(settings)
    run_dirs = RunDirs(settings.output_root, settings.retention)
    pool = WorkerPool(settings)

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        await pool.start()
        log.info("grasp service ready: %d workers, run dirs under %s", settings.workers, run_dirs.root)
        try:
            yield
        finally:
            await pool.close()
            run_dirs.close()

    app = FastAPI(title="ShapeGrasp grasp service", description=DESCRIPTION, version="1", lifespan=lifespan,
                  docs_url=None, redoc_url=None)
    _self_hosted_docs(app)
    app.add_middleware(BodySizeLimit, max_bytes=settings.max_request_bytes, timeout_s=settings.body_timeout_s)
    app.state.pool, app.state.settings, app.state.run_dirs, app.state.options = pool, settings, run_dirs, allowlist

    @app.exception_handler(RequestValidationError)
    async def _form_problem(request: Request, exc: RequestValidationError) -> JSONResponse:
        err = (exc.errors() or [{}])[0]
        name = ".".join(str(p) for p in err.get("loc", ())[1:]) or "?"
        msg = (f"form field '{name}' is required" if err.get("type") == "missing"
               else f"form field '{name}': {err.get('msg', 'invalid')}")
        return _json(400, error_body(400, msg, "InputError"))

    @app.exception_handler(StarletteHTTPException)
    async def _http_problem(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        return _json(exc.status_code, error_body(exc.status_code, str(exc.detail), "HTTPError"))

    @app.exception_handler(Exception)
    async def _service_bug(request: Request, exc: Exception) -> JSONResponse:
        log.exception("internal error in the service")
        msg = f"{type(exc).__name__}: {exc}"
        return _json(500, error_body(500, msg, type(exc).__name__, line=f"internal error in the service: {msg}"))

    @app.get("/", include_in_schema=False)
    async def _root() -> RedirectResponse:
        return RedirectResponse("/docs")

    @app.get("/health", summary="Liveness, the workers' and the disk's state, the per-request options")
    async def health() -> dict[str, Any]:
        info = pool.describe()
        disk = await asyncio.to_thread(run_dirs.describe)
        status = "ok" if info["ready"] == info["workers"] else ("starting" if info["ready"] == 0 else "degraded")
        if status == "ok" and not disk["ok"]:
            status = "degraded"
        return {"status": status, **info, "disk": disk, "options": allowlist.describe(),
                "max_request_mb": settings.max_request_mb, "max_pixels": settings.max_pixels,
                "request_timeout_s": settings.request_timeout_s}

    @app.post("/grasp", summary="Plan a grasp on one RGB-D frame",
              responses={400: {"description": "bad field or override"}, 413: {"description": "too large"},
                         415: {"description": "not an image/array file"},
                         422: {"description": "unusable frame or a stage failed on it"},
                         424: {"description": "the server lacks what the config needs (key, checkpoint)"},
                         500: {"description": "internal error in a stage"},
                         503: {"description": "worker died (retry) or all busy"}, 504: {"description": "timeout"}})
    async def grasp(
        rgb: Annotated[UploadFile, File(description="colour image: PNG/JPEG, or .npy H x W x 3 RGB")],
        depth: Annotated[UploadFile, File(description="depth: 16-bit PNG (mm), or .npy/.npz (m)")],
        in_points: Annotated[str | None, Form(description="pixels on the object, JSON [[u, v], ...]")] = None,
        object: Annotated[str | None, Form(description="the object's name, e.g. mug")] = None,
        task: Annotated[str | None, Form(description="what to do with it, e.g. pick up")] = None,
        camera: Annotated[UploadFile | None, File(description="camera JSON file: fx, fy, cx, cy, "
                                                  "optional depth_scale, camera_to_world")] = None,
        camera_json: Annotated[str | None, Form(description="the camera JSON as text (instead of the file)")] = None,
        object_attributes: Annotated[str | None, Form(description="JSON list or comma-separated, e.g. hot")] = None,
        options: Annotated[str | None, Form(description="per-request options, a JSON object such as "
                                            "{\"decomp\": \"2d\", \"selector.omega\": 5}; GET /health lists "
                                            "what this service allows")] = None,
        overrides: Annotated[str | None, Form(description="refused: a request sets no Hydra overrides "
                                              "(use options)")] = None,
        camera_to_base: Annotated[str | None, Form(description="4x4 row-major pose of the camera in the "
                                                   "robot base frame (JSON); adds grasp_pose.base")] = None,
        camera_frame_id: Annotated[str | None, Form(description="frame_id of the camera pose")] = None,
        base_frame_id: Annotated[str | None, Form(description="frame_id of the base pose")] = None,
        stamp_s: Annotated[float | None, Form(description="header stamp in seconds (the frame's time)")] = None,
        pictures: Annotated[bool, Form(description="also answer the pictures (base64 PNG) and the 3D view "
                                                   "(scene3d_glb: base64 glTF binary)")] = False,
        mask: Annotated[UploadFile | None, File(description="optional object mask (used instead of "
                                                "segmenting)")] = None,
        confidence: Annotated[UploadFile | None, File(description="optional depth-confidence map")] = None,
    ) -> JSONResponse:
        try:
            request_id, staging = await asyncio.to_thread(run_dirs.new)
        except ServiceError as exc:
            return _json(exc.status, exc.body(), exc.headers)
        fields = dict(in_points=in_points, object=object, task=task, camera_json=camera_json,
                      object_attributes=object_attributes, options=options, overrides=overrides,
                      camera_to_base=camera_to_base,
                      camera_frame_id=camera_frame_id, base_frame_id=base_frame_id, stamp_s=stamp_s,
                      pictures=pictures)
        files = {"rgb": rgb, "depth": depth, "camera": camera, "mask": mask, "confidence": confidence}
        try:
            job = await asyncio.to_thread(build_job, fields, files, staging, settings, allowlist)
        except OSError as exc:  # saving the uploads: a full disk is the server's problem (503)
            await asyncio.to_thread(run_dirs.discard, staging)
            failure = run_dirs.disk_failure(exc)
            if not isinstance(failure, ServiceError):
                raise
            return _json(failure.status, failure.body(request_id=request_id), failure.headers)
        except ServiceError as exc:
            await asyncio.to_thread(run_dirs.discard, staging)
            return _json(exc.status, exc.body(request_id=request_id), exc.headers)
        except BaseException:
            run_dirs.discard(staging)
            raise
        try:
            answer = await pool.run(job, request_id)
        except ServiceError as exc:
            return await _published(exc.status, exc.body(), request_id, staging, exc.headers)
        if not answer["ok"]:
            status = 500 if answer["internal"] else status_for(answer["types"])
            line = cli_line(answer["message"], answer["type"], answer["stage"], internal=answer["internal"])
            body = error_body(status, answer["message"], answer["type"], answer["stage"], line=line)
            if answer.get("disk_full"):
                run_dirs.note_disk_full(answer["message"])
                await asyncio.to_thread(run_dirs.discard, staging)
                full = error_body(503, f"the server cannot write its run dir ({answer['message']}): the operator "
                                  "must free disk space; retry later or on another instance", "DiskFull")
                return _json(503, {**full, "request_id": request_id}, {"Retry-After": "30"})
            record = {**body, "traceback": answer.get("traceback")} if answer.get("traceback") else body
            return await _published(status, body, request_id, staging, record=record)
        try:
            final = await asyncio.to_thread(run_dirs.publish, request_id, staging, keep_inputs=settings.keep_inputs)
        except ServiceError as exc:
            return _json(exc.status, exc.body(request_id=request_id), exc.headers)
        body = {**answer["result"], "request_id": request_id, "run_dir": run_dirs.relative(final),
                "service": {"worker_pid": answer["pid"], "worker_s": answer["worker_s"]}}
        if pictures:
            body["pictures"] = await asyncio.to_thread(_pictures, final)
            glb = final / "scene3d.glb"
            if glb.is_file():  # the 3D view for any glTF viewer (points, parts, plane, gripper)
                body["scene3d_glb"] = base64.b64encode(await asyncio.to_thread(glb.read_bytes)).decode("ascii")
        return _json(200, body)

    async def _published(status: int, body: dict[str, Any], request_id: str, staging: Path,
                         headers: dict[str, str] | None = None, record: dict[str, Any] | None = None) -> JSONResponse:
        """An error answer whose run dir (with error.json) is published; a disk that refuses: 503."""
        try:
            final = await asyncio.to_thread(run_dirs.publish, request_id, staging, error=record or body,
                                            keep_inputs=settings.keep_inputs)
        except ServiceError as exc:
            return _json(exc.status, exc.body(request_id=request_id), exc.headers)
        return _json(status, {**body, "request_id": request_id, "run_dir": run_dirs.relative(final)}, headers)

    return app


def request_options_for(settings: ServiceSettings) -> RequestOptions:
    """The allowlist for the operator's config (composed here once, as each worker will)."""
    from ..api import Session
    from ..conf_dir import CONF_DIR
    from .worker import SCENE

    return RequestOptions.for_config(settings.option_keys, Session([SCENE, *settings.overrides]).config, CONF_DIR)


def _pictures(run_dir: Path) -> dict[str, str]:
    """The run's PNG pictures, base64-encoded, by file name (the uploads are not pictures)."""
    return {p.name: base64.b64encode(p.read_bytes()).decode("ascii") for p in sorted(run_dir.glob("*.png"))}


DOCS_ASSETS = "/docs-assets"


def _self_hosted_docs(app: FastAPI) -> None:
    """``/docs`` (Swagger UI) from the ``swagger-ui-bundle`` package's files rather than a CDN:
    a robot's network often reaches no internet, and the docs must still load there."""
    import swagger_ui_bundle
    from fastapi.openapi.docs import get_swagger_ui_html
    from fastapi.responses import HTMLResponse
    from fastapi.staticfiles import StaticFiles

    app.mount(DOCS_ASSETS, StaticFiles(directory=swagger_ui_bundle.swagger_ui_path), name="docs-assets")

    @app.get("/docs", include_in_schema=False)
    async def _docs() -> HTMLResponse:
        return get_swagger_ui_html(openapi_url=app.openapi_url or "/openapi.json", title=f"{app.title}: API",
                                   swagger_js_url=f"{DOCS_ASSETS}/swagger-ui-bundle.js",
                                   swagger_css_url=f"{DOCS_ASSETS}/swagger-ui.css",
                                   swagger_favicon_url=f"{DOCS_ASSETS}/favicon-32x32.png")
