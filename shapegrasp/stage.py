"""Stage and component base machinery: declared artifacts, typed parameters, context."""
from __future__ import annotations

import inspect
from abc import ABC, abstractmethod
import logging
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar, Mapping

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from .errors import ConfigError, StageError


class Params(BaseModel):
    """Base of every plugin's parameter model; unknown keys are an error."""

    model_config = ConfigDict(extra="forbid")


class RobotSpec(BaseModel):
    """The robot the grasp is for (top-level ``robot`` config)."""

    model_config = ConfigDict(extra="forbid")
    name: str = Field("kinova_jaco_j2n6s300", description="robot model")
    gripper_max_width_cm: float = Field(8.5, gt=0, description="widest the gripper opens, cm")
    grasp_margin_cm: float = Field(1.0, ge=0, description="extra opening beyond the part width, cm")
    tell_llm_gripper_width: bool = Field(False, description="put the gripper width in the task prompt")


@dataclass
class StageContext:
    """What every stage may use besides its inputs: where to write, what to cache, the robot."""

    run_dir: Path
    cache_dir: Path
    robot: RobotSpec = field(default_factory=RobotSpec)
    seed: int = 0
    components: Mapping[str, Any] = field(default_factory=dict)  # non-stage config sections, e.g. llm
    logger: logging.Logger = field(default_factory=lambda: logging.getLogger("shapegrasp"))
    write_pictures: bool = True

    def build_component(self, kind: str) -> Any:
        """Instantiate the component configured under ``kind`` (e.g. the ``llm`` backend)."""
        from .builder import build_plugin  # local: builder imports this module

        node = self.components.get(kind)
        if node is None:
            raise ConfigError(f"no '{kind}' section in the config")
        return build_plugin(kind, node, self, slot=kind)


class Plugin(ABC):
    """Anything built from a config node ``{plugin: <name>, <param>: <value>, ...}``."""

    kind: ClassVar[str] = ""
    plugin_name: ClassVar[str] = ""
    Params: ClassVar[type[Params]] = Params

    def __init__(self, params: Params, context: StageContext) -> None:
        self.params = params
        self.context = context

    @classmethod
    def parse_params(cls, raw: Mapping[str, Any], where: str) -> Params:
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
            raise ConfigError(f"{where}: invalid parameter '{loc}': {msg} "
                              f"(got {err.get('input')!r})") from None


class Stage(Plugin):
    """A pipeline step with declared, typed inputs and outputs.

    Subclasses set ``inputs`` and ``outputs`` (artifact name -> artifact type) and
    implement ``run(**inputs)``, returning a dict of outputs (or the single output).
    ``optional_inputs`` may be absent from the pipeline; ``run`` then receives None.
    The runner, not the stage, decides the order from these declarations.
    """

    inputs: ClassVar[dict[str, type]] = {}
    outputs: ClassVar[dict[str, type]] = {}
    optional_inputs: ClassVar[frozenset[str]] = frozenset()
    input_hints: ClassVar[dict[str, str]] = {}  # input -> what to select so that it is produced

    @abstractmethod
    def run(self, **inputs: Any) -> Any:
        """Compute the declared outputs from the declared inputs."""

    def __init_subclass__(cls, **kw: Any) -> None:
        super().__init_subclass__(**kw)
        run = cls.__dict__.get("run")
        if run is not None and cls.inputs:
            params = inspect.signature(run).parameters
            has_kwargs = any(p.kind is p.VAR_KEYWORD for p in params.values())
            missing = [n for n in cls.inputs if n not in params]
            if missing and not has_kwargs:
                raise TypeError(f"{cls.__qualname__}.run does not accept declared input(s) {missing}")

    def collect_outputs(self, returned: Any, slot: str) -> dict[str, Any]:
        """Normalise and type-check what ``run`` returned."""
        if not isinstance(returned, dict):
            if len(self.outputs) != 1:
                raise StageError(f"stage '{slot}' returned {type(returned).__name__}, expected a dict "
                                 f"with {sorted(self.outputs)}")
            returned = {next(iter(self.outputs)): returned}
        for name, typ in self.outputs.items():
            if name not in returned:
                raise StageError(f"stage '{slot}' did not produce its declared output '{name}'")
            if not isinstance(returned[name], typ):
                raise StageError(f"stage '{slot}' produced '{name}' as {type(returned[name]).__name__}, "
                                 f"declared {typ.__name__}")
        return {k: returned[k] for k in self.outputs}

    def picture_path(self, filename: str) -> Path | None:
        """Where to write a picture, or None when pictures are off."""
        if not self.context.write_pictures:
            return None
        self.context.run_dir.mkdir(parents=True, exist_ok=True)
        return self.context.run_dir / filename
