"""The built-in plugins' schemas kept on disk, so that composing a config imports no plugin.

A schema (:func:`shapegrasp.config_schema.schema_dataclass`) is a list of fields: a name, one
of the few types OmegaConf checks, and a default. Made once by importing the plugin, it is
written as JSON under the cache folder (``$SHAPEGRASP_CACHE_DIR`` or ``~/.cache/shapegrasp``,
``schemas/<fingerprint>.json``) and read back by later processes. The fingerprint covers
the path, size and modification time of every Python file of the package and the built-in
plugins (and the Python and package versions), so editing any of them makes a new one; a
default that JSON cannot hold exactly (or a folder that cannot be written) means that plugin
is imported every time, as before.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import sys
import typing
from pathlib import Path
from typing import Any, Optional

from .atomic_io import write_json_atomic

_SCALARS = {"str": str, "int": int, "float": float, "bool": bool}
_fingerprint: str | None = None


def cache_file() -> Path:
    root = os.environ.get("SHAPEGRASP_CACHE_DIR") or str(Path.home() / ".cache" / "shapegrasp")
    return Path(root).expanduser() / "schemas" / f"{fingerprint()}.json"


def fingerprint() -> str:
    """A hash of every source file's path, size and mtime (package and built-in plugins)."""
    global _fingerprint
    if _fingerprint is None:
        import importlib.util

        import shapegrasp

        from .registry import BUILTIN_PACKAGE

        plugins = importlib.util.find_spec(BUILTIN_PACKAGE)  # found, not imported (the core imports no plugin)
        h = hashlib.sha256(f"{sys.version}|{shapegrasp.__version__}".encode())
        roots = [Path(shapegrasp.__file__).parent,
                 *map(Path, (plugins.submodule_search_locations or []) if plugins else [])]
        for root in roots:
            for dirpath, dirnames, filenames in os.walk(root):
                dirnames[:] = sorted(d for d in dirnames if d != "__pycache__")
                for name in sorted(filenames):
                    if name.endswith(".py"):
                        st = os.stat(os.path.join(dirpath, name))
                        h.update(f"{dirpath}/{name}|{st.st_size}|{st.st_mtime_ns}\n".encode())
        _fingerprint = h.hexdigest()[:24]
    return _fingerprint


def _type_code(typ: Any) -> str | None:
    if typ is Any:
        return "any"
    for code, scalar in _SCALARS.items():
        if typ is scalar:
            return code
    origin, args = typing.get_origin(typ), typing.get_args(typ)
    if origin is typing.Union and len(args) == 2 and type(None) in args:
        inner = _type_code(next(a for a in args if a is not type(None)))
        return f"optional:{inner}" if inner else None
    if origin is list and len(args) == 1:
        inner = _type_code(args[0])
        return f"list:{inner}" if inner else None
    if origin is dict:
        return "dict"
    return None


def _type_of(code: str) -> Any:
    if code == "any":
        return Any
    if code == "dict":
        return dict[str, Any]
    if code.startswith("optional:"):
        return Optional[_type_of(code.split(":", 1)[1])]
    if code.startswith("list:"):
        return list[_type_of(code.split(":", 1)[1])]
    return _SCALARS[code]


def to_spec(schema: type) -> list[list[Any]] | None:
    """The schema dataclass as JSON-ready fields [name, type code, has_factory, default], or None."""
    out: list[list[Any]] = []
    for f in dataclasses.fields(schema):
        code = _type_code(f.type)
        factory = f.default_factory is not dataclasses.MISSING
        default = f.default_factory() if factory else f.default  # type: ignore[misc]
        try:
            same = json.loads(json.dumps(default)) == default
        except (TypeError, ValueError):
            same = False
        if code is None or not same:
            return None
        out.append([f.name, code, factory, default])
    return out


def from_spec(name: str, spec: list[list[Any]]) -> type:
    fields = []
    for key, code, factory, default in spec:
        value = (dataclasses.field(default_factory=lambda v=default: json.loads(json.dumps(v))) if factory
                 else dataclasses.field(default=default))
        fields.append((key, _type_of(code), value))
    return dataclasses.make_dataclass(name, fields)


def cached_schema(kind: str, name: str, make: Any) -> type:
    """The schema of plugin ``kind/name`` from the cache, else ``make()`` (and cache it)."""
    path, key = cache_file(), f"{kind}/{name}"
    entries: dict[str, Any] = {}
    try:
        entries = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        pass
    hit = entries.get(key)
    if hit is not None:
        return from_spec(hit["name"], hit["fields"])
    schema = make()
    spec = to_spec(schema)
    if spec is not None:
        entries[key] = {"name": schema.__name__, "fields": spec}
        try:
            write_json_atomic(path, entries)
        except OSError:
            pass
    return schema
