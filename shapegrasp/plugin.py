"""The base of every plugin (stages and components), its parameters and its context.

A plugin is built from one config node ``{plugin: <name>, <param>: <value>, ...}``: the
registry of its kind (:mod:`shapegrasp.registry`) finds the class by name, validates the
other keys against the class's ``Params`` (the one place each parameter and its default
is written; the Hydra schema of the option is derived from it, see
:mod:`shapegrasp.config_schema`) and passes the context and the components the class
``requires`` (e.g. the ``llm`` backend a reasoner talks to), which are built before any
stage runs.
"""
from __future__ import annotations

import logging
from abc import ABC
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar, Mapping

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from .errors import ConfigError


class Params(BaseModel):
    """Base of every plugin's parameter model; unknown keys are an error."""

    model_config = ConfigDict(extra="forbid")


class RobotSpec(BaseModel):
    """The robot the grasp is for (top-level ``robot`` config; the presets are ``conf/robot/*.yaml``)."""

    model_config = ConfigDict(extra="forbid")
    name: str = Field(description="robot model")
    gripper_max_width_cm: float = Field(gt=0, description="widest the gripper opens, cm")
    grasp_margin_cm: float = Field(ge=0, description="extra opening beyond the part width, cm")
    finger_width_cm: float = Field(gt=0, description="width of a finger pad along the part's axis, cm")
    finger_thickness_cm: float = Field(gt=0, description="thickness of a finger along the closing direction, cm")
    finger_spread_cm: float = Field(ge=0, description=(
        "distance between the centres of the two fingers on one side (the thumb opposite, midway), cm"))
    tell_llm_gripper_width: bool = Field(False, description="put the gripper width in the task prompt")


def robot_preset(name: str = "jaco") -> RobotSpec:
    """A robot preset of ``conf/robot/<name>.yaml`` (the Kinova Jaco by default), for code that
    builds plugins without composing a config."""
    import yaml

    from .conf_dir import CONF_DIR

    raw = yaml.safe_load((CONF_DIR / "robot" / f"{name}.yaml").read_text(encoding="utf-8"))
    return RobotSpec(**{k: v for k, v in raw.items() if k != "defaults"})


@dataclass
class PluginContext:
    """What every plugin may use besides its parameters: where to write, what to cache, the robot."""

    run_dir: Path
    cache_dir: Path
    robot: RobotSpec = field(default_factory=robot_preset)
    seed: int = 0
    logger: logging.Logger = field(default_factory=lambda: logging.getLogger("shapegrasp"))
    write_pictures: bool = True


class Plugin(ABC):
    """Anything built from a config node: a pipeline stage or a component (an LLM backend).

    ``requires`` names the components the plugin uses, slot -> base class (a reasoner:
    ``{"llm": LLMBackend}``); the builder passes them, already built, in ``components``.
    """

    kind: ClassVar[str] = ""
    plugin_name: ClassVar[str] = ""
    Params: ClassVar[type[Params]] = Params
    requires: ClassVar[dict[str, type]] = {}

    def __init__(self, params: Params, context: PluginContext,
                 components: Mapping[str, Any] | None = None) -> None:
        self.params = params
        self.context = context
        self.components: dict[str, Any] = dict(components or {})
        missing = sorted(set(self.requires) - set(self.components))
        if missing:
            raise ConfigError(f"{self.kind} plugin {self.plugin_name!r} needs the component(s) "
                              f"{', '.join(missing)}, which were not built")

    @classmethod
    def parse_params(cls, raw: Mapping[str, Any], where: str) -> Params:
        """Validate a config node's parameters; the first problem becomes a one-line ConfigError."""
        try:
            return cls.Params(**dict(raw))
        except ValidationError as exc:
            from .secrets import SECRET_KEY

            err = exc.errors()[0]
            loc = ".".join(str(p) for p in err.get("loc", ())) or "?"
            if SECRET_KEY.search(loc) and not loc.endswith("_env"):
                raise ConfigError(f"{where}: parameter '{loc}' is not accepted: never put a secret in "
                                  f"the config; export it in an environment variable and name that "
                                  f"variable instead (e.g. api_key_env)") from None
            msg = str(err.get("msg", "")).removeprefix("Value error, ")
            if err.get("type") == "extra_forbidden":
                from .config_errors import nearest

                known = list(cls.Params.model_fields)
                hint = nearest(loc, known)
                raise ConfigError(f"{where}: no parameter '{loc}'"
                                  + (f"; did you mean {', '.join(hint)}?" if hint else "")
                                  + f" (its parameters: {', '.join(known) or 'none'})") from None
            if err.get("type") == "missing":
                raise ConfigError(f"{where}: parameter '{loc}' is required: give it on the command "
                                  f"line ({where.split(' ')[0]}.{loc}=...)") from None
            raise ConfigError(f"{where}: invalid parameter '{loc}': {msg} "
                              f"(got {err.get('input')!r})") from None

    def describe(self) -> dict[str, Any]:
        """What this plugin is, for results and reports (no secrets)."""
        return {"kind": self.kind, "plugin": self.plugin_name}

    def close(self) -> None:
        """Release what the plugin holds (a server process, a connection); called once at the end."""
