"""The components (LLM backends, ...) the selected stages require, kept warm across runs.

A :class:`Components` is held by a :class:`shapegrasp.api.Session`; stages declare what they
require (``requires = {"llm": LLMBackend}``) and the config's ``components:`` section maps
component slots to kinds.
"""
from __future__ import annotations

import json
from typing import Any

from omegaconf import DictConfig, OmegaConf

from .errors import ConfigError
from .plugin import Plugin, PluginContext
from .registry import registry
from .stage_kinds import COMPONENT_KINDS


class Components:
    """The components (LLM backends, ...) the selected stages require, built once from the
    config's ``components:`` section (slot -> kind) and closed together.

    Kept across runs (the grasp service keeps one per worker), a component whose config
    node is unchanged is reused warm; ``close`` releases them all (a managed server stops).
    """

    def __init__(self) -> None:
        self._built: dict[tuple[str, str], Plugin] = {}

    def for_stages(self, cfg: DictConfig, stage_classes: dict[str, type], context: PluginContext
                   ) -> dict[str, Plugin]:
        slots = (cfg.get("components") or {})
        out: dict[str, Plugin] = {}
        for stage_slot, cls in stage_classes.items():
            for slot, base in getattr(cls, "requires", {}).items():
                if slot in out:
                    continue
                kind = slots.get(slot)
                if kind is None or cfg.get(slot) is None:
                    raise ConfigError(f"stage '{stage_slot}' ({cls.plugin_name}) needs the component "
                                      f"'{slot}', but the config has no '{slot}' section (and "
                                      f"components.{slot} naming its kind)")
                out[slot] = self._build(cfg, str(slot), str(kind), base, context)
        return out

    def _build(self, cfg: DictConfig, slot: str, kind: str, base: type, context: PluginContext) -> Plugin:
        node = OmegaConf.to_container(cfg[slot], resolve=True)
        key = (slot, json.dumps(node, sort_keys=True, default=str))
        if key not in self._built:
            if kind not in COMPONENT_KINDS:
                raise ConfigError(f"components.{slot}={kind!r} is not a component kind "
                                  f"({', '.join(COMPONENT_KINDS)})")
            comp = registry(kind).build(node, context, slot=slot)
            if not isinstance(comp, base):
                raise ConfigError(f"{slot}: plugin {node.get('plugin')!r} is not a {base.__name__}")
            self._built[key] = comp
        return self._built[key]

    def describe(self) -> dict[str, Any]:
        return {slot: comp.describe() for (slot, _), comp in self._built.items()}

    def close(self) -> None:
        for comp in reversed(list(self._built.values())):
            comp.close()
        self._built.clear()

