"""One registry per plugin kind, loud on conflicts, lazy about imports.

Built-in plugins live in ``plugins/<kind>/<name>.py`` (installed as
``shapegrasp_plugins.<kind>.<name>``) and are imported only when selected, so heavy
dependencies load only for the stages a run uses. External plugins register from modules
named in the config (``plugins.modules``) or in the ``shapegrasp.plugins`` entry-point group.
"""
from __future__ import annotations

import importlib
import pkgutil
from typing import Callable, TypeVar

from .errors import PluginError

BUILTIN_PACKAGE = "shapegrasp_plugins"

T = TypeVar("T", bound=type)


class Registry:
    """Maps plugin names to classes for one kind (e.g. ``segmenter``)."""

    def __init__(self, kind: str) -> None:
        self.kind = kind
        self._classes: dict[str, type] = {}
        self.searched: list[str] = [f"{BUILTIN_PACKAGE}.{kind}.<name>"]

    def add(self, name: str, cls: type) -> None:
        existing = self._classes.get(name)
        if existing is not None and _origin(existing) != _origin(cls):
            raise PluginError(
                f"{self.kind} plugin {name!r} is registered twice: by {_origin(existing)} "
                f"and by {_origin(cls)}; rename one of them")
        self._classes[name] = cls

    def get(self, name: str) -> type:
        if name not in self._classes:
            self._import_builtin(name)
        if name not in self._classes:
            known = ", ".join(self.known()) or "(none)"
            raise PluginError(
                f"unknown {self.kind} plugin {name!r}; known: {known}. Looked in "
                f"{'; '.join(self.searched)}. External plugins load from the config list "
                f"'plugins.modules' or the 'shapegrasp.plugins' entry-point group")
        return self._classes[name]

    def known(self) -> list[str]:
        return sorted(set(self._classes) | set(builtin_names(self.kind)))

    def _import_builtin(self, name: str) -> None:
        if name not in builtin_names(self.kind):
            return
        module = f"{BUILTIN_PACKAGE}.{self.kind}.{name}"
        try:
            importlib.import_module(module)
        except ImportError as exc:
            raise PluginError(f"{self.kind} plugin {name!r} could not be imported ({module}): {exc}") from exc


def _origin(cls: type) -> str:
    return f"{cls.__module__}.{cls.__qualname__}"


def builtin_names(kind: str) -> list[str]:
    """Names of built-in plugin modules for a kind, found without importing them."""
    try:
        pkg = importlib.import_module(f"{BUILTIN_PACKAGE}.{kind}")
    except ImportError:
        return []
    return sorted(m.name for m in pkgutil.iter_modules(pkg.__path__)
                  if not m.name.startswith("_") and not m.ispkg)


REGISTRIES: dict[str, Registry] = {}


def registry(kind: str) -> Registry:
    """The registry of one kind, created on first use."""
    if kind not in REGISTRIES:
        REGISTRIES[kind] = Registry(kind)
    return REGISTRIES[kind]


def register(name: str) -> Callable[[T], T]:
    """Class decorator: register a stage or component under ``name`` in its kind's registry.

    The kind comes from the base class (``Segmenter.kind == "segmenter"``, ...)."""

    def decorator(cls: T) -> T:
        kind = getattr(cls, "kind", None)
        if not kind:
            raise PluginError(f"{_origin(cls)} has no 'kind': subclass a stage base class "
                              f"from shapegrasp.stages")
        registry(kind).add(name, cls)
        cls.plugin_name = name
        return cls

    return decorator
