"""Each default lives in one place, the plugin's Params: option files hold only what they change.

Every option file of a plugin group starts from its schema (``/schema/<kind>/<name>``, made
from the plugin's Params) or from another option (a preset such as ``llm=gpt4`` from
``litellm``), and every key it sets must be a parameter of that plugin and differ from the
parameter's default. Interpolations (``${object}``) wire a value in and are not defaults.
"""
from __future__ import annotations

import pytest
import yaml
from pydantic_core import PydanticUndefined

from shapegrasp.api import CONF_DIR, compose_config
from shapegrasp.config_schema import schema_dataclass
from shapegrasp.plugin import RobotSpec
from shapegrasp.registry import registry
from shapegrasp.stage_kinds import KINDS

_SLOT = {"coacd_2d": "decomposer_2d", "coacd_3d": "decomposer_3d"}


def _options():
    for kind in sorted(KINDS):
        for f in sorted((CONF_DIR / kind).glob("*.yaml")):
            yield kind, f


def _override(kind: str, option: str) -> str:
    return f"decomposer@{_SLOT.get(option, kind)}={option}" if kind == "decomposer" else f"{kind}={option}"


def option_problems(kind: str, stem: str, raw: dict, folder) -> list[str]:
    """What is wrong with one option file's content (empty: nothing)."""
    raw = dict(raw or {})
    defaults = raw.pop("defaults", [])
    if raw.get("plugin") == "none":  # switches a slot off; nothing else may be set
        return [] if set(raw) == {"plugin"} else [f"a 'none' option sets {sorted(set(raw) - {'plugin'})}"]
    out = []
    if "plugin" in raw:
        out.append("the plugin name comes from the schema in its defaults list")
    schema = [d for d in defaults if isinstance(d, str) and d.startswith("/schema/")]
    presets = [d for d in defaults if isinstance(d, str) and not d.startswith("/") and d != "_self_"]
    if schema != [f"/schema/{kind}/{stem}@_here_"] and not presets:
        out.append(f"start from /schema/{kind}/{stem}@_here_ or from another option")
    name = presets[0] if presets else stem
    while (folder / f"{name}.yaml").exists() and name != stem:  # a preset of a preset
        more = [d for d in (yaml.safe_load((folder / f"{name}.yaml").read_text()) or {}).get("defaults", [])
                if isinstance(d, str) and not d.startswith("/") and d != "_self_"]
        if not more:
            break
        name = more[0]
    params = registry(kind).get(name).Params.model_fields
    base = {}
    for preset in presets:
        base.update({k: v for k, v in (yaml.safe_load((folder / f"{preset}.yaml").read_text()) or {}).items()
                     if k != "defaults"})
    for key, value in raw.items():
        if key == "plugin":
            continue
        if key not in params:
            out.append(f"{key!r} is not a parameter of {kind} plugin {name!r}")
            continue
        if isinstance(value, str) and value.startswith("${"):
            continue
        info = params[key]
        default = info.default_factory() if info.default_factory is not None else info.default
        if default is not PydanticUndefined and value == default:
            out.append(f"{key}: {value!r} restates the default (it lives in {name}'s Params)")
        if key in base and base[key] == value:
            out.append(f"{key}: {value!r} restates its preset")
    return out


@pytest.mark.parametrize("kind,path", list(_options()), ids=lambda x: getattr(x, "stem", x))
def test_option_files_restate_no_default_and_name_only_real_parameters(kind, path):
    raw = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    assert option_problems(kind, path.stem, raw, path.parent) == [], path


def test_the_check_catches_a_restated_default_an_unknown_key_and_a_missing_schema():
    folder = CONF_DIR / "decomposer"
    ok = {"defaults": ["/schema/decomposer/coacd_2d@_here_", "_self_"], "gamma_step": 0.05}
    assert option_problems("decomposer", "coacd_2d", ok, folder) == []
    restated = {**ok, "gamma_start": 0.15}  # coacd_2d's default
    assert any("restates the default" in p for p in option_problems("decomposer", "coacd_2d", restated, folder))
    unknown = {**ok, "gamma_strat": 0.1}
    assert any("'gamma_strat' is not a parameter" in p for p in option_problems("decomposer", "coacd_2d", unknown, folder))
    bare = {"plugin": "coacd_2d", "gamma_step": 0.05}
    assert len(option_problems("decomposer", "coacd_2d", bare, folder)) == 2
    preset = {"defaults": ["litellm", "_self_"], "model": "gpt-4o", "max_retries": 4}
    assert any("max_retries: 4 restates the default" in p
               for p in option_problems("llm", "gpt4", preset, CONF_DIR / "llm"))


def test_schemas_carry_every_parameter_with_its_default():
    for kind in KINDS:
        for name in registry(kind).known():
            cls = registry(kind).get(name)
            schema = schema_dataclass("S", cls.Params, plugin=name)
            fields = {f.name: f for f in schema.__dataclass_fields__.values()}
            assert set(fields) == {"plugin", *cls.Params.model_fields}, name
            cfg = compose_config([_override(kind, name)]) if (CONF_DIR / kind / f"{name}.yaml").exists() else None
            if cfg is None:
                continue
            node = cfg[_SLOT.get(name, kind)]
            for key, info in cls.Params.model_fields.items():
                if info.default is PydanticUndefined or key not in node or OmegaConfIsInterp(node, key):
                    continue
                raw = yaml.safe_load((CONF_DIR / kind / f"{name}.yaml").read_text()) or {}
                if key in raw:
                    continue  # the option changes it
                default = info.default_factory() if info.default_factory is not None else info.default
                value = node[key]
                assert (list(value) if hasattr(value, "__len__") and not isinstance(value, str) else value) == \
                    (list(default) if isinstance(default, tuple) else default), f"{name}.{key}"


def OmegaConfIsInterp(node, key) -> bool:  # noqa: N802 - reads like the OmegaConf helper it wraps
    from omegaconf import OmegaConf

    return OmegaConf.is_interpolation(node, key)


def test_unknown_or_mistyped_keys_fail_at_composition():
    from shapegrasp.errors import ConfigError

    with pytest.raises(ConfigError, match="gamma_strat"):
        compose_config(["decomposer_2d.gamma_strat=0.1"])
    with pytest.raises(ConfigError, match="gamma_start"):
        compose_config(["decomposer_2d.gamma_start=abc"])


def test_the_robot_preset_is_complete_and_the_schema_has_no_defaults_of_its_own():
    raw = yaml.safe_load((CONF_DIR / "robot" / "jaco.yaml").read_text())
    robot = RobotSpec(**{k: v for k, v in raw.items() if k != "defaults"})
    assert robot.gripper_max_width_cm == 8.5
    required = {k for k, f in RobotSpec.model_fields.items() if f.default is PydanticUndefined}
    assert required == {"name", "gripper_max_width_cm", "grasp_margin_cm", "finger_width_cm",
                        "finger_thickness_cm", "finger_spread_cm"}  # the preset gives them


def test_presets_compose_through_the_defaults_list():
    gpt4 = yaml.safe_load((CONF_DIR / "llm" / "gpt4.yaml").read_text())
    starling = yaml.safe_load((CONF_DIR / "llm" / "starling.yaml").read_text())
    assert "litellm" in gpt4["defaults"] and "litellm" in starling["defaults"]
    assert len(set(gpt4) - {"defaults"}) <= 3 and len(set(starling) - {"defaults"}) <= 4
    cfg = compose_config(["llm=starling"])
    assert cfg.llm.plugin == "litellm" and cfg.llm.max_retries == 4  # from LiteLLMBackend.Params


def test_the_schema_cache_gives_every_plugin_the_schema_its_params_give(tmp_path, monkeypatch):
    """Each built-in plugin's schema read back from the cache equals the one made from its
    Params: the same keys, types, defaults (the cache is what composing uses)."""
    import dataclasses

    from omegaconf import OmegaConf

    from shapegrasp.config_schema import imported_schema
    from shapegrasp.registry import builtin_kinds, builtin_names
    from shapegrasp.schema_cache import cached_schema, from_spec, to_spec

    monkeypatch.setenv("SHAPEGRASP_CACHE_DIR", str(tmp_path))
    n = 0
    for kind in builtin_kinds():
        for name in builtin_names(kind):
            made = imported_schema(kind, name)
            spec = to_spec(made)
            assert spec is not None, f"{kind}/{name}: a default JSON cannot hold"
            again = from_spec(made.__name__, spec)
            assert [(f.name, f.type) for f in dataclasses.fields(again)] == \
                [(f.name, f.type) for f in dataclasses.fields(made)], f"{kind}/{name}"
            assert OmegaConf.to_yaml(OmegaConf.structured(again)) == OmegaConf.to_yaml(OmegaConf.structured(made))
            cached_schema(kind, name, lambda m=made: m)  # writes the cache
            read = cached_schema(kind, name, lambda: pytest.fail("not read from the cache"))
            assert OmegaConf.to_yaml(OmegaConf.structured(read)) == OmegaConf.to_yaml(OmegaConf.structured(made))
            n += 1
    assert n >= 20


def test_composing_with_a_warm_schema_cache_imports_no_plugin(tmp_path):
    import subprocess
    import sys

    code = ("import sys\nfrom shapegrasp.api import compose_config\ncfg = compose_config(['decomp=heuristic'])\n"
            "assert cfg.selector.plugin == 'heuristic' and cfg.decomposer_2d.gamma_start > 0\n"
            "print('PLUGINS', sorted(m for m in sys.modules if m.count('.') == 2 and m.startswith('shapegrasp_plugins')))")
    env = {**__import__("os").environ, "SHAPEGRASP_CACHE_DIR": str(tmp_path)}
    first = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert "PLUGINS [" in first.stdout and "coacd_2d" in first.stdout, first.stderr  # cold: imported, cached
    second = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert "PLUGINS []" in second.stdout, second.stdout + second.stderr
