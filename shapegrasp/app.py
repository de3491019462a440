"""Build and run a pipeline from a composed config; write the run directory.

This is the programmatic API the CLI and the benchmark share:

    cfg = compose_config(["llm=offline", "decomp=2d"])
    out = run_pipeline(cfg, Path("outputs/my_run"))
    out.result["selected"]
"""
from __future__ import annotations

import importlib.util
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable

from omegaconf import DictConfig, OmegaConf
from pydantic import ValidationError

from .artifacts import to_jsonable
from .atomic_io import write_json_atomic
from .builder import build_plugin, load_external_plugins
from .errors import ConfigError
from .pipeline import Pipeline
from .stage import RobotSpec, Stage, StageContext

def _find_conf_dir() -> Path:
    """The Hydra config folder: ./conf, installed as the data package ``shapegrasp_conf``."""
    spec = importlib.util.find_spec("shapegrasp_conf")
    for loc in (spec.submodule_search_locations or []) if spec else []:
        if (Path(loc) / "config.yaml").is_file():
            return Path(loc)
    return Path(__file__).resolve().parent.parent / "conf"


CONF_DIR = _find_conf_dir()
DISABLED = "none"


@dataclass
class RunOutput:
    """What one run produced: the result dict (as written to result.json), artifacts, timings."""

    result: dict[str, Any]
    artifacts: dict[str, Any] = field(default_factory=dict)
    timings_s: dict[str, float] = field(default_factory=dict)
    run_dir: Path | None = None


def compose_config(overrides: Iterable[str] = ()) -> DictConfig:
    """Compose conf/config.yaml with command-line style overrides, outside a Hydra app."""
    from hydra import compose, initialize_config_dir

    with initialize_config_dir(version_base="1.3", config_dir=str(CONF_DIR), job_name="shapegrasp"):
        return compose(config_name="config", overrides=list(overrides))


def make_context(cfg: DictConfig, run_dir: Path, *, write_pictures: bool = True) -> StageContext:
    try:
        robot = RobotSpec(**OmegaConf.to_container(cfg.robot, resolve=True))  # type: ignore[arg-type]
    except ValidationError as exc:
        err = exc.errors()[0]
        raise ConfigError(f"robot: invalid parameter '{'.'.join(map(str, err['loc']))}': {err['msg']}") from None
    components = {k: cfg[k] for k in ("llm",) if k in cfg}
    return StageContext(run_dir=Path(run_dir), cache_dir=Path(str(cfg.cache_dir)), robot=robot,
                        seed=int(cfg.seed), components=components,
                        write_pictures=bool(write_pictures and cfg.get("pictures", True)))


def build_pipeline(cfg: DictConfig, context: StageContext) -> Pipeline:
    """Instantiate the stage selected for every slot of ``cfg.pipeline`` and wire the DAG."""
    plugins_cfg = cfg.get("plugins") or {}
    load_external_plugins(modules=list(plugins_cfg.get("modules") or []),
                          paths=list(plugins_cfg.get("paths") or []))
    stages: dict[str, Stage] = {}
    for slot, kind in cfg.pipeline.items():
        node = cfg.get(slot)
        if node is None or str(node.get("plugin", DISABLED)) == DISABLED:
            continue
        stage = build_plugin(str(kind), node, context, slot=str(slot))
        if not isinstance(stage, Stage):
            raise ConfigError(f"{slot}: plugin {node.get('plugin')!r} is a {kind} component, not a stage")
        stages[str(slot)] = stage
    return Pipeline(stages)


def run_pipeline(cfg: DictConfig, run_dir: Path, *, write_pictures: bool = True) -> RunOutput:
    """Run the configured pipeline and write result.json (and pictures) into ``run_dir``.

    On failure nothing is written as a result: the exception propagates (the CLI turns a
    ShapeGraspError into one line and writes error.json instead).
    """
    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    context = make_context(cfg, run_dir, write_pictures=write_pictures)
    pipeline = build_pipeline(cfg, context)
    run = pipeline.run()
    result: dict[str, Any] = {}
    for artifact in run.artifacts.values():
        fields = getattr(artifact, "result_fields", None)
        if fields is not None:
            result.update(fields())
    result["plugins"] = {slot: st.plugin_name for slot, st in pipeline.stages.items()}
    result["llm"] = _llm_summary(cfg)
    result["timings_s"] = dict(run.timings_s)
    result["timings_s"]["total"] = round(sum(run.timings_s.values()), 4)
    result = to_jsonable(result)
    write_json_atomic(run_dir / "result.json", result)
    if context.write_pictures:
        from .run_pictures import write_run_pictures

        write_run_pictures(run_dir, run.artifacts)
    return RunOutput(result=result, artifacts=run.artifacts, timings_s=run.timings_s, run_dir=run_dir)


def _llm_summary(cfg: DictConfig) -> dict[str, Any] | None:
    """Which LLM backend the config names (no secrets: api keys are never in the config)."""
    node = cfg.get("llm")
    if node is None:
        return None
    return {k: node.get(k) for k in ("plugin", "model", "api_base") if k in node}
