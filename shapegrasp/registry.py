"""One registry per plugin kind: names -> classes, loud on conflicts, lazy about imports,
and the one place a config node becomes a plugin instance (``Registry.build``).

Built-in plugins live in ``plugins/<kind>/<name>.py`` (installed as
``shapegrasp_plugins.<kind>.<name>``) and are imported only when selected, so heavy
dependencies load only for the stages a run uses. External plugins register from modules
named in the config (``plugins.modules``, with ``plugins.paths`` put on ``sys.path``) or
in the ``shapegrasp.plugins`` entry-point group (:func:`load_external_plugins`).
"""
from __future__ import annotations

import importlib
import importlib.metadata
import logging
import pkgutil
import sys
from pathlib import Path
from typing import Any, Callable, Iterable, Iterator, Mapping, TypeVar
from contextlib import contextmanager

from .errors import PluginError
from .plugin import Plugin, PluginContext

BUILTIN_PACKAGE = "shapegrasp_plugins"
ENTRY_POINT_GROUP = "shapegrasp.plugins"

T = TypeVar("T", bound=type)
log = logging.getLogger("shapegrasp")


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
                f"'plugins.modules' or the '{ENTRY_POINT_GROUP}' entry-point group")
        return self._classes[name]

    def known(self) -> list[str]:
        return sorted(set(self._classes) | set(builtin_names(self.kind)))

    def resolve(self, node: Mapping[str, Any], *, slot: str) -> tuple[type, Any]:
        """(class, validated Params) of the plugin a config node ``{plugin: name, **params}`` selects."""
        raw = _as_dict(node)
        name = raw.pop("plugin", None)
        if not name:
            raise PluginError(f"config '{slot}' has no 'plugin' key naming a {self.kind} plugin")
        cls = self.get(str(name))
        return cls, cls.parse_params(raw, where=f"{slot} ({self.kind} plugin {name!r})")

    def build(self, node: Mapping[str, Any], context: PluginContext, *, slot: str,
              components: Mapping[str, Any] | None = None) -> Plugin:
        """The plugin a config node selects, its parameters validated and the components it
        requires (already built) passed in."""
        cls, params = self.resolve(node, slot=slot)
        wanted = {k: v for k, v in (components or {}).items() if k in getattr(cls, "requires", {})}
        return cls(params, context, wanted)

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


def _as_dict(node: Any) -> dict[str, Any]:
    """The node as a plain dict; values still missing (``???``) are left out, so the plugin's
    Params report them as required parameters."""
    from omegaconf import DictConfig, OmegaConf

    raw = OmegaConf.to_container(node, resolve=True) if isinstance(node, DictConfig) else dict(node)
    return {k: v for k, v in raw.items() if v != "???"}


def builtin_names(kind: str) -> list[str]:
    """Names of built-in plugin modules for a kind, found without importing them."""
    try:
        pkg = importlib.import_module(f"{BUILTIN_PACKAGE}.{kind}")
    except ImportError:
        return []
    return sorted(m.name for m in pkgutil.iter_modules(pkg.__path__)
                  if not m.name.startswith("_") and not m.ispkg)


def builtin_kinds() -> list[str]:
    """The plugin kinds with a folder of built-in plugins (``plugins/<kind>/``), without importing them."""
    pkg = importlib.import_module(BUILTIN_PACKAGE)
    return sorted(m.name for m in pkgutil.iter_modules(pkg.__path__) if m.ispkg and not m.name.startswith("_"))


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
        from .stage_kinds import KINDS

        kind = getattr(cls, "kind", None)
        if not kind:
            raise PluginError(f"{_origin(cls)} has no 'kind': subclass a stage base class from "
                              f"shapegrasp.stage_kinds (or LLMBackend from shapegrasp.llm)")
        base = KINDS.get(kind)
        if base is not None and not issubclass(cls, base):
            raise PluginError(f"{_origin(cls)} says it is a {kind} plugin but does not subclass "
                              f"{base.__module__}.{base.__qualname__}")
        registry(kind).add(name, cls)
        cls.plugin_name = name
        return cls

    return decorator


@contextmanager
def restored_registries() -> Iterator[None]:
    """Undo every registration made inside the block (for tests that register plugins)."""
    saved = {k: dict(r._classes) for k, r in REGISTRIES.items()}
    try:
        yield
    finally:
        for kind in list(REGISTRIES):
            if kind in saved:
                REGISTRIES[kind]._classes = saved[kind]
            else:
                del REGISTRIES[kind]


_loaded_entry_points = False


def load_external_plugins(modules: Iterable[str] = (), paths: Iterable[str | Path] = ()) -> list[str]:
    """Import plugin modules named in the config and those of the entry-point group.

    ``paths`` are prepended to ``sys.path`` first, so a user's own folder of plugins works
    without installing it. Returns the modules imported. A broken entry point is skipped
    with a warning (a third-party package must not break every run); a module named in the
    config that cannot be imported is an error.
    """
    global _loaded_entry_points
    for p in paths:
        p = str(Path(p).expanduser().resolve())
        if p not in sys.path:
            sys.path.insert(0, p)
    done: list[str] = []
    for mod in modules:
        try:
            importlib.import_module(mod)
        except ImportError as exc:
            raise PluginError(f"plugin module {mod!r} from plugins.modules could not be imported: {exc}") from exc
        done.append(mod)
    if not _loaded_entry_points:
        _loaded_entry_points = True
        for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
            try:
                ep.load()
                done.append(ep.value)
            except Exception as exc:  # noqa: BLE001
                log.warning("skipping plugin entry point %s = %s: %s", ep.name, ep.value, exc)
    return done
