"""Checks on a request's form fields before any work: the words, the JSON fields, the numbers.
Each refusal is a :class:`ServiceError` (400) with a one-line message; the checks themselves
are the CLI's (:mod:`shapegrasp.input_checks`), so both say the same about the same value.

What a request may choose beyond its data is in :mod:`.request_options` (an allowlist); the
old ``overrides`` field (Hydra overrides) is refused with a pointer to ``options``.
"""
from __future__ import annotations

from typing import Any

from ..errors import InputError
from ..input_checks import finite_number, plain_text
from .http_errors import ServiceError
from .request_options import strict_json

MAX_STAMP_S = 2.0**31  # builtin_interfaces/Time.sec is an int32


def _bad(exc: InputError, type_: str = "InputError") -> ServiceError:
    return ServiceError(400, str(exc), type_=type_)


def text_field(name: str, value: str | None) -> str:
    """A one-line text field (object, task, frame ids): printable, no interpolation."""
    try:
        text = plain_text(name, value)
    except InputError as exc:
        raise _bad(exc) from None
    if "${" in text:
        raise ServiceError(400, f"{name}: '${{' is not accepted in a request (it would be a config interpolation)",
                           type_="ConfigError")
    return text


def json_field(name: str, value: str | None, example: str) -> Any:
    """A JSON-valued form field (None when absent); NaN / Infinity are refused."""
    if value is None or not value.strip():
        return None
    try:
        return strict_json(value)
    except (ValueError, RecursionError):
        raise ServiceError(400, f"{name} must be JSON like {example} (finite numbers only), got {_short(value)}",
                           type_="InputError") from None


def attributes_field(value: str | None) -> list[str]:
    """``object_attributes``: a JSON list of strings or a comma-separated string (``hot,full``)."""
    if value is None or not value.strip():
        return []
    text = value.strip()
    if text.startswith("["):
        items = json_field("object_attributes", text, '["hot"]')
        if not isinstance(items, list) or not all(isinstance(a, str) for a in items):
            raise ServiceError(400, f"object_attributes must be a JSON list of strings, got {_short(text)}",
                               type_="InputError")
    else:
        items = text.split(",")
    return [text_field("object_attributes", a) for a in items if a.strip()]


def stamp_field(value: Any) -> float | None:
    """``stamp_s``: seconds since the epoch, finite and within ROS's int32 seconds."""
    if value is None:
        return None
    try:
        return finite_number("stamp_s", value, lo=0.0, hi=MAX_STAMP_S)
    except InputError as exc:
        raise _bad(exc) from None


def overrides_field(value: str | None) -> None:
    """The field of the old API: a request no longer configures the server."""
    if value is not None and value.strip():
        raise ServiceError(400, "the service takes no Hydra overrides: send the allowed per-request options "
                           "as the field 'options', a JSON object like {\"decomp\": \"2d\"} (GET /health lists "
                           "them); the rest of the pipeline is the operator's", type_="ConfigError")


def camera_to_base_field(value: str | None) -> list[list[float]] | None:
    """``camera_to_base``: a 4x4 row-major rigid transform (the camera's pose in the base frame)."""
    raw = json_field("camera_to_base", value, "[[1,0,0,x],[0,1,0,y],[0,0,1,z],[0,0,0,1]]")
    if raw is None:
        return None
    from ..errors import ConfigError
    from ..grasping.poses import check_rigid_transform

    try:
        return check_rigid_transform(raw).tolist()
    except ConfigError as exc:
        raise ServiceError(400, str(exc), type_="ConfigError") from None


def _short(text: str, n: int = 80) -> str:
    text = " ".join(str(text).split())
    return repr(text if len(text) <= n else text[:n] + "...")
