"""Hydra schemas derived from the plugins' ``Params``: each default is written once, in Python.

For every built-in plugin, :func:`register_schemas` stores a structured config (a dataclass
made from its ``Params``: the same keys, types and defaults, plus ``plugin: <name>``) in
Hydra's ConfigStore as ``schema/<kind>/<name>``, made when a composed config first loads it
(:class:`LazySchemaNode`) and kept on disk (:mod:`shapegrasp.schema_cache`), so composing
imports at most the selected plugins' modules, and none once their schemas are cached. An option file ``conf/<kind>/<name>.yaml``
starts from that schema through its defaults list and holds only what the option changes:

    defaults:
      - /schema/decomposer/coacd_2d@_here_
      - _self_

So ``decomposer_2d.gamma_start=0.1`` overrides a real key, a typo (``gamma_strat=``) or a
wrong type fails when Hydra composes the config, and the pydantic model still validates
ranges and choices when the plugin is built. ``schema/robot`` comes from ``RobotSpec``.
"""
from __future__ import annotations

import dataclasses
import types
import typing
from typing import Any, Callable, Literal, Optional, Union

from hydra.core.config_store import ConfigNode
from omegaconf import OmegaConf
from pydantic import BaseModel
from pydantic_core import PydanticUndefined

_SCALARS = (str, int, float, bool)
_registered = False


def _omegaconf_type(annotation: Any) -> Any:
    """The closest type OmegaConf can check for a pydantic field annotation (Any if none)."""
    origin = typing.get_origin(annotation)
    args = typing.get_args(annotation)
    if annotation in _SCALARS:
        return annotation
    if origin is Literal:
        kinds = {type(a) for a in args}
        return kinds.pop() if len(kinds) == 1 and next(iter(kinds)) in _SCALARS else Any
    if origin in (Union, types.UnionType):
        rest = [a for a in args if a is not type(None)]
        if len(rest) == 1 and len(rest) < len(args):
            inner = _omegaconf_type(rest[0])
            return Optional[inner] if inner is not Any else Any
        return Any
    if origin in (list, tuple) and args:
        inner = _omegaconf_type(args[0]) if origin is list else Any
        return list[inner] if inner in _SCALARS else list[Any]
    if origin is dict:
        return dict[str, Any]
    return Any


def schema_dataclass(name: str, model: type[BaseModel], plugin: str | None) -> type:
    """A dataclass with ``model``'s fields (types OmegaConf can check, the same defaults)."""
    fields: list[tuple[str, Any, Any]] = []
    if plugin is not None:
        fields.append(("plugin", str, dataclasses.field(default=plugin)))
    for key, info in model.model_fields.items():
        typ = _omegaconf_type(info.annotation)
        if info.default_factory is not None:
            default = dataclasses.field(default_factory=info.default_factory)
        elif info.default is PydanticUndefined or info.default == "???":
            default = dataclasses.field(default="???")  # MISSING: the user must give it
        else:
            value = info.default
            if isinstance(value, tuple):
                value = list(value)
            default = (dataclasses.field(default_factory=lambda v=value: list(v))
                       if isinstance(value, list) else dataclasses.field(default=value))
            if value is None and typ is not Any and typing.get_origin(typ) is not Union:
                typ = Optional[typ]
        fields.append((key, typ, default))
    return dataclasses.make_dataclass(name, fields)


def builtin_plugin_classes() -> dict[tuple[str, str], type]:
    """(kind, name) -> class of every built-in plugin (imports every plugin module: for tests
    and tools; composing a config imports only the selected ones, see :func:`register_schemas`)."""
    from .registry import builtin_names, registry
    from .stage_kinds import KINDS

    return {(kind, name): registry(kind).get(name) for kind in KINDS for name in builtin_names(kind)}


def plugin_schema(kind: str, name: str) -> type:
    """The schema dataclass of one built-in plugin: from the schema cache (no import) or made
    from its Params (imports its module; :mod:`shapegrasp.schema_cache`)."""
    from .schema_cache import cached_schema

    return cached_schema(kind, name, lambda: imported_schema(kind, name))


def imported_schema(kind: str, name: str) -> type:
    """The schema dataclass of one plugin, made from its Params (imports its module)."""
    from .registry import registry

    cls = registry(kind).get(name)
    return schema_dataclass(f"{cls.__name__}Schema", cls.Params, plugin=name)


class LazySchemaNode(ConfigNode):
    """A ConfigStore entry whose config is made on first load: the plugin module is imported
    only when an option file of the composed config names its schema."""

    def __init__(self, name: str, group: str, make: Callable[[], Any]) -> None:
        self.name, self.group, self.package, self.provider = name, group, "_group_", "shapegrasp"
        self._box: list[Any] = [None, make]  # shared by the shallow copies ConfigStore.load makes

    @property  # type: ignore[override]
    def node(self) -> Any:
        if self._box[0] is None:
            self._box[0] = OmegaConf.structured(self._box[1]())
        return self._box[0]

    @node.setter
    def node(self, value: Any) -> None:
        self._box = [value, self._box[1]]  # ConfigStore.load sets a deep copy on its own copy


def register_schemas() -> None:
    """Register every built-in plugin's schema (and the robot's) in Hydra's ConfigStore, once,
    without importing the plugins: each is made when a composed config first loads it."""
    global _registered
    if _registered:
        return
    from hydra.core.config_store import ConfigStore

    from .registry import builtin_kinds, builtin_names

    cs = ConfigStore.instance()
    for kind in builtin_kinds():  # the kinds' folders, without importing stage_kinds (numpy)
        for name in builtin_names(kind):
            group = f"schema/{kind}"
            cs.store(group=group, name=name, node={})  # creates the group; replaced just below
            folder = cs.repo["schema"][kind]
            folder[f"{name}.yaml"] = LazySchemaNode(f"{name}.yaml", group,
                                                    lambda k=kind, n=name: plugin_schema(k, n))
    cs.store(group="schema", name="robot", node=_robot_schema())
    _registered = True


def _robot_schema() -> type:
    from .plugin import RobotSpec

    return schema_dataclass("RobotSchema", RobotSpec, plugin=None)
