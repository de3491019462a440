"""The programmatic API the CLI, the benchmark and the grasp service share: one
:class:`Session` composes configs (once per override list, then copied), keeps the plugins
loaded and the components (LLM backends) warm, and builds and runs pipelines.

    from shapegrasp.api import Session
    with Session(["llm=offline", "decomp=2d"]) as session:
        out = session.run(session.config, Path("outputs/my_run"))
        cfg = session.request_config({"object": "mug", "task": "pick up"}, ["decomp=3d"])
        out = session.run(cfg, Path("outputs/my_second_run"))
    out.result["grasped"]

Building a pipeline checks everything that can be checked before any stage runs: the
request (a non-empty object and task), every stage's parameters, the DAG's wiring, and the
components the stages require (an LLM backend with its key, its model string, its server),
which are built from the config's ``components:`` section. This is the one module that
composes configs (``compose_config``; the CLI's own composition is Hydra's ``@hydra.main``).
"""
from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping

from omegaconf import DictConfig, OmegaConf
from pydantic import BaseModel, ConfigDict, ValidationError, field_validator

from .atomic_io import write_json_atomic
from .components import Components
from .conf_dir import CONF_DIR
from .dag import Pipeline
from .errors import ConfigError
from .input_checks import plain_text
from .plugin import PluginContext, RobotSpec
from .registry import load_external_plugins, registry
from .stage_kinds import Stage

__all__ = ["CONF_DIR", "Components", "RunOutput", "RunRequest", "Session", "build_pipeline", "check_request",
           "compose_config", "make_context", "run_pipeline"]


DISABLED = "none"


def compose_config(overrides: Iterable[str] = ()) -> DictConfig:
    """Compose conf/config.yaml with command-line style overrides (inside a running Hydra app,
    such as the benchmark's tuner, with that app's Hydra). A bad override is one ConfigError
    line naming the key and the nearest valid ones. Prefer a :class:`Session`, which composes
    each override list once."""
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    from .config_errors import config_error
    from .config_schema import register_schemas

    overrides = [str(o) for o in overrides]
    register_schemas()
    try:
        if GlobalHydra.instance().is_initialized():
            return compose(config_name="config", overrides=overrides)
        with initialize_config_dir(version_base="1.3", config_dir=str(CONF_DIR), job_name="shapegrasp"):
            return compose(config_name="config", overrides=overrides)
    except Exception as exc:  # noqa: BLE001 - Hydra's and OmegaConf's errors become one line
        problem = config_error(exc, overrides)
        if problem is None:
            raise
        raise problem from None


class RunRequest(BaseModel):
    """What the user asks for (root keys ``object``, ``task``, ``object_attributes``)."""

    model_config = ConfigDict(extra="ignore")
    object: str
    task: str
    object_attributes: list[str] = []

    @field_validator("object", "task", mode="before")
    @classmethod
    def _said(cls, v: Any, info: Any) -> str:
        text = plain_text(info.field_name, v)  # one line of printable text, or InputError
        if not text:
            example = "object=mug" if info.field_name == "object" else "task='pick up'"
            raise ValueError(f"{info.field_name}= is empty: say what the "
                             f"{'object is' if info.field_name == 'object' else 'robot should do'}, "
                             f"e.g. {example}")
        return text


def check_request(cfg: DictConfig) -> RunRequest:
    try:
        return RunRequest(**{k: cfg.get(k) for k in ("object", "task", "object_attributes")})
    except ValidationError as exc:
        raise ConfigError(str(exc.errors()[0]["msg"]).removeprefix("Value error, ")) from None


def make_context(cfg: DictConfig, run_dir: Path, *, write_pictures: bool = True) -> PluginContext:
    try:
        robot = RobotSpec(**OmegaConf.to_container(cfg.robot, resolve=True))  # type: ignore[arg-type]
    except ValidationError as exc:
        err = exc.errors()[0]
        msg = str(err["msg"]).removeprefix("Value error, ")
        raise ConfigError(f"robot: invalid parameter '{'.'.join(map(str, err['loc']))}': {msg}") from None
    return PluginContext(run_dir=Path(run_dir), cache_dir=Path(str(cfg.cache_dir)), robot=robot,
                         seed=int(cfg.seed), write_pictures=bool(write_pictures and cfg.get("pictures", True)))


def build_pipeline(cfg: DictConfig, context: PluginContext, components: Components) -> Pipeline:
    """Check the request, resolve and validate every selected stage, build the components
    they require, instantiate the stages and wire the DAG: everything before any stage runs."""
    check_request(cfg)
    _load_external(cfg)
    resolved: dict[str, tuple[type, Any]] = {}
    for slot, kind in cfg.pipeline.items():
        node = cfg.get(slot)
        if node is None or str(node.get("plugin", DISABLED)) == DISABLED:
            continue
        slot, kind = str(slot), str(kind)
        cls, params = registry(kind).resolve(node, slot=slot)
        if not issubclass(cls, Stage):
            raise ConfigError(f"{slot}: plugin {cls.plugin_name!r} is a {kind} component, not a stage")
        resolved[slot] = (cls, params)
    built = components.for_stages(cfg, {s: c for s, (c, _) in resolved.items()}, context)
    stages: dict[str, Stage] = {}
    for slot, (cls, params) in resolved.items():
        stages[slot] = cls(params, context, {k: v for k, v in built.items() if k in cls.requires})
    return Pipeline(stages)


@dataclass
class RunOutput:
    """What one run produced: the result dict (as written to result.json), artifacts, timings."""

    result: dict[str, Any]
    artifacts: dict[str, Any] = field(default_factory=dict)
    timings_s: dict[str, float] = field(default_factory=dict)
    run_dir: Path | None = None


def run_pipeline(cfg: DictConfig, run_dir: Path, *, write_pictures: bool = True,
                 components: Components | None = None) -> RunOutput:
    """Build and run the configured pipeline; write result.json (and pictures) into ``run_dir``.

    ``components`` may be kept by the caller across runs (warm LLM backends); otherwise they
    are built here and closed at the end, also when the run fails. On failure nothing is
    written as a result: the exception propagates (the CLI writes error.json instead).
    """
    from .run_result import assemble_result

    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    own = components is None
    comps = components or Components()
    try:
        context = make_context(cfg, run_dir, write_pictures=write_pictures)
        pipeline = build_pipeline(cfg, context, comps)
        run = pipeline.run()
        result = assemble_result(pipeline, run, comps.describe(), frames=cfg.get("frames"))
    finally:
        if own:
            comps.close()
    write_json_atomic(run_dir / "result.json", result)
    if context.write_pictures:
        from .run_pictures import write_run_pictures

        write_run_pictures(run_dir, run.artifacts)
    return RunOutput(result=result, artifacts=run.artifacts, timings_s=run.timings_s, run_dir=run_dir)


class Session:
    """The one object that sets up runs: the composed configs, the loaded plugins and the warm
    components; the CLI, the benchmark and the grasp service each hold one.

    ``Session(overrides)`` composes the root config with ``overrides`` (once, lazily:
    :attr:`config`); :meth:`compose` adds more overrides (composed once per list, then
    copied: a copy costs milliseconds, composing ~0.1 s); :meth:`request_config` sets a run's
    own values (files, in-points, object, task) on such a copy. :meth:`run` builds and runs
    a pipeline with the session's components, which stay built (a managed LLM server keeps
    running) until :meth:`close`. A config Hydra already composed (the CLI's ``@hydra.main``)
    is passed as ``config=``. Cached configs are read-only; every config a method returns
    for changing is a copy.
    """

    def __init__(self, overrides: Iterable[str] = (), *, config: DictConfig | None = None,
                 cache_size: int = 32) -> None:
        self.overrides: tuple[str, ...] = tuple(str(o) for o in overrides)
        self.components = Components()
        self._cache_size = max(1, int(cache_size))
        self._configs: OrderedDict[tuple[str, ...], DictConfig] = OrderedDict()
        if config is not None:
            self._configs[()] = _frozen(config)

    # -- configs ---------------------------------------------------------------------------
    @property
    def config(self) -> DictConfig:
        """The session's base config (read-only; :meth:`compose` gives a copy to change)."""
        return self._composed(())

    def compose(self, overrides: Iterable[str] = ()) -> DictConfig:
        """A copy of the config for the session's overrides followed by ``overrides``."""
        import copy

        cfg = copy.deepcopy(self._composed(tuple(str(o) for o in overrides)))
        OmegaConf.set_readonly(cfg, None)
        return cfg

    def request_config(self, values: Mapping[str, Any] | None = None, overrides: Iterable[str] = ()
                       ) -> DictConfig:
        """:meth:`compose` with ``values`` ({dotted key: Python value}) set on the copy.

        Setting plain values after composing gives the config Hydra would compose with them as
        ``key=value`` overrides; a key the config does not have, or a value of the wrong type,
        is a one-line ConfigError naming the key."""
        from .config_errors import config_error

        cfg = self.compose(overrides)
        for key, value in (values or {}).items():
            try:
                OmegaConf.update(cfg, key, value, merge=False)
            except Exception as exc:  # noqa: BLE001 - OmegaConf's validation errors become one line
                problem = config_error(exc, [f"{key}={value!r}"], config=cfg)
                if problem is None:
                    raise
                raise problem from None
        return cfg

    def _composed(self, extra: tuple[str, ...]) -> DictConfig:
        if extra in self._configs:
            self._configs.move_to_end(extra)
            return self._configs[extra]
        cfg = _frozen(compose_config([*self.overrides, *extra]))
        self._configs[extra] = cfg
        while len(self._configs) > self._cache_size:
            self._configs.popitem(last=False)
        return cfg

    # -- plugins and pipelines ---------------------------------------------------------------
    def load_plugins(self, cfg: DictConfig | None = None) -> dict[str, type]:
        """Import the external plugin modules and the selected plugins (slot -> class), so a
        worker's first request finds them loaded; an unknown plugin is a PluginError."""
        cfg = self.config if cfg is None else cfg
        _load_external(cfg)
        out: dict[str, type] = {}
        for slot, kind in cfg.pipeline.items():
            node = cfg.get(slot)
            if node is not None and str(node.get("plugin", DISABLED)) != DISABLED:
                out[str(slot)] = registry(str(kind)).get(str(node.plugin))
        return out

    def pipeline(self, cfg: DictConfig, run_dir: Path, *, write_pictures: bool = False) -> Pipeline:
        """Build (and so check) the pipeline for ``cfg``: request, parameters, wiring, components."""
        return build_pipeline(cfg, make_context(cfg, Path(run_dir), write_pictures=write_pictures),
                              self.components)

    def describe_dag(self, cfg: DictConfig | None = None, run_dir: Path | None = None) -> str:
        """The stage graph of ``cfg`` as text (``print_dag=true``)."""
        cfg = self.config if cfg is None else cfg
        return self.pipeline(cfg, Path(run_dir or cfg.cache_dir)).describe()

    def run(self, cfg: DictConfig | None, run_dir: Path, *, write_pictures: bool = True) -> RunOutput:
        """Build and run the pipeline of ``cfg`` (default: :attr:`config`) into ``run_dir``."""
        cfg = self.config if cfg is None else cfg
        return run_pipeline(cfg, run_dir, write_pictures=write_pictures, components=self.components)

    def close(self) -> None:
        """Close the components (a managed LLM server stops); the session can still compose."""
        self.components.close()

    def __enter__(self) -> "Session":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


def _frozen(cfg: DictConfig) -> DictConfig:
    OmegaConf.set_readonly(cfg, True)
    return cfg


def _load_external(cfg: DictConfig) -> list[str]:
    plugins_cfg = cfg.get("plugins") or {}
    return load_external_plugins(modules=list(plugins_cfg.get("modules") or []),
                                 paths=list(plugins_cfg.get("paths") or []))
