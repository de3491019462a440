"""From a ``POST /grasp`` form to the job a worker runs: fields checked, uploads saved into
the request's staging run dir, ``request.json`` written beside them.

Runs in a thread (file copies); every refusal is a :class:`ServiceError` with one line.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from ..atomic_io import write_json_atomic
from .http_errors import ServiceError
from .request_checks import (
    attributes_field,
    camera_to_base_field,
    json_field,
    overrides_field,
    stamp_field,
    text_field,
)
from .request_options import RequestOptions
from .settings import ServiceSettings
from .uploads import save_json, save_upload

MAX_IN_POINTS = 1000


def _in_points(text: str | None) -> list[list[int]]:
    from ..errors import InputError
    from ..io import parse_in_points

    raw = json_field("in_points", text, "[[u, v], [u, v]]") if text else None
    if isinstance(raw, list) and len(raw) > MAX_IN_POINTS:
        raise ServiceError(400, f"at most {MAX_IN_POINTS} in-points, got {len(raw)}", type_="InputError")
    try:
        return [list(p) for p in parse_in_points(raw if raw is not None else [])]
    except InputError as exc:  # a malformed field (an in-point off the object is the worker's 422)
        raise ServiceError(400, str(exc), type_="InputError") from None


def _check_said(said: dict[str, str]) -> None:
    """A non-empty object and task, with the CLI's message otherwise."""
    from ..api import check_request
    from ..errors import ConfigError

    try:
        check_request({**said, "object_attributes": []})
    except ConfigError as exc:
        raise ServiceError(400, str(exc), type_="ConfigError") from None


def build_job(fields: dict[str, Any], files: dict[str, Any], staging: Path,
              settings: ServiceSettings, options: RequestOptions) -> dict[str, Any]:
    """The worker's job for one request (see :func:`shapegrasp.serve.worker.handle`)."""
    overrides_field(fields.get("overrides"))
    said = {k: text_field(k, fields.get(k)) for k in ("object", "task")}
    _check_said(said)
    attributes = attributes_field(fields.get("object_attributes"))
    choices, values = options.parse(fields.get("options"))
    in_points = _in_points(fields.get("in_points"))
    frames = {"camera_to_base": camera_to_base_field(fields.get("camera_to_base")),
              "camera_frame_id": text_field("camera_frame_id", fields.get("camera_frame_id")) or None,
              "base_frame_id": text_field("base_frame_id", fields.get("base_frame_id")) or None,
              "stamp_s": stamp_field(fields.get("stamp_s"))}
    inputs = staging / "inputs"
    paths: dict[str, str] = {}
    for name in ("rgb", "depth", "mask", "confidence"):
        upload = files.get(name)
        if upload is not None:
            paths[name] = str(save_upload(name, upload.file, inputs, settings.max_pixels))
    if files.get("camera") is not None:
        files["camera"].file.seek(0)
        paths["camera"] = str(save_json("camera", files["camera"].file.read().decode("utf-8", "replace"), inputs))
    elif fields.get("camera_json"):
        paths["camera"] = str(save_json("camera", fields["camera_json"], inputs))
    else:
        raise ServiceError(400, "the camera is missing: send the camera JSON (fx, fy, cx, cy) as the file "
                           "'camera' or the field 'camera_json'", type_="InputError")
    job = {"run_dir": str(staging), **paths, "in_points": in_points, **said,
           "object_attributes": attributes,
           "choices": choices, "values": values, "pictures": bool(fields.get("pictures")),
           "frames": {k: v for k, v in frames.items() if v is not None}}
    record = {k: v for k, v in job.items() if k not in ("run_dir", "choices", "values")}
    record.update({k: Path(v).name for k, v in paths.items()},
                  options={**{c.lstrip("+").split("=", 1)[0]: c.split("=", 1)[1] for c in choices}, **values})
    write_json_atomic(staging / "request.json", record)
    return job
