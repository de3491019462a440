"""Turn config nodes into plugin instances, and load external plugin modules."""
from __future__ import annotations

import importlib
import importlib.metadata
import logging
import sys
from pathlib import Path
from typing import Any, Iterable, Mapping

from .errors import PluginError
from .registry import registry
from .stage import Plugin, StageContext

log = logging.getLogger("shapegrasp")

ENTRY_POINT_GROUP = "shapegrasp.plugins"
_loaded_entry_points = False


def _as_dict(node: Any) -> dict[str, Any]:
    try:
        from omegaconf import DictConfig, OmegaConf

        if isinstance(node, DictConfig):
            return OmegaConf.to_container(node, resolve=True)  # type: ignore[return-value]
    except ImportError:  # pragma: no cover
        pass
    return dict(node)


def build_plugin(kind: str, node: Mapping[str, Any], context: StageContext, slot: str) -> Plugin:
    """Build the plugin a config node selects: ``{plugin: name, **params}``."""
    raw = _as_dict(node)
    name = raw.pop("plugin", None)
    if not name:
        raise PluginError(f"config '{slot}' has no 'plugin' key naming a {kind} plugin")
    cls = registry(kind).get(str(name))
    params = cls.parse_params(raw, where=f"{slot} ({kind} plugin {name!r})")
    return cls(params, context)


def load_external_plugins(modules: Iterable[str] = (), paths: Iterable[str | Path] = ()) -> list[str]:
    """Import plugin modules named in the config and those of the entry-point group.

    ``paths`` are prepended to ``sys.path`` first, so a user's own folder of plugins works
    without installing it. Returns the modules imported.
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
            except Exception as exc:  # a broken third-party plugin must not break every run
                log.warning("skipping plugin entry point %s = %s: %s", ep.name, ep.value, exc)
    return done
