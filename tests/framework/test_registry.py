"""Registry: one per kind, duplicates and unknown names fail loudly, built-ins load lazily."""
import sys
import textwrap

import pytest

from shapegrasp.builder import build_plugin, load_external_plugins
from shapegrasp.errors import ConfigError, PluginError
from shapegrasp.registry import Registry, builtin_names, register, registry
from shapegrasp.stage import Params, StageContext
from shapegrasp.stages import Segmenter


def test_duplicate_name_names_both_modules():
    reg = Registry("demo")

    class A:  # noqa: D401
        pass

    class B:
        pass

    reg.add("x", A)
    with pytest.raises(PluginError) as err:
        reg.add("x", B)
    msg = str(err.value)
    assert "registered twice" in msg and "A" in msg and "B" in msg and __name__ in msg


def test_reregistering_the_same_class_is_harmless():
    reg = Registry("demo")

    class A:
        pass

    reg.add("x", A)
    reg.add("x", A)
    assert reg.get("x") is A


def test_unknown_name_lists_known_and_where_it_looked():
    with pytest.raises(PluginError) as err:
        registry("segmenter").get("no_such_segmenter")
    msg = str(err.value)
    assert "unknown segmenter plugin 'no_such_segmenter'" in msg
    for name in builtin_names("segmenter"):
        assert name in msg
    assert "plugins.modules" in msg and "shapegrasp.plugins" in msg


def test_kinds_have_separate_registries():
    @register("same_name_other_kind")
    class MySeg(Segmenter):
        def run(self, observation):
            raise AssertionError

    assert registry("segmenter").get("same_name_other_kind") is MySeg
    with pytest.raises(PluginError):
        registry("reasoner").get("same_name_other_kind")


def test_register_without_kind_fails():
    with pytest.raises(PluginError, match="no 'kind'"):
        @register("orphan")
        class Orphan:
            pass


def test_external_module_from_config_list(tmp_path):
    (tmp_path / "ext_seg_plugin.py").write_text(textwrap.dedent("""
        from shapegrasp.registry import register
        from shapegrasp.stages import Segmenter

        @register("ext_seg")
        class ExtSeg(Segmenter):
            def run(self, observation):
                raise AssertionError
    """))
    try:
        assert load_external_plugins(modules=["ext_seg_plugin"], paths=[tmp_path])[:1] == ["ext_seg_plugin"]
        assert registry("segmenter").get("ext_seg").__module__ == "ext_seg_plugin"
    finally:
        sys.path.remove(str(tmp_path))


def test_missing_external_module_is_a_plugin_error():
    with pytest.raises(PluginError, match="no_such_module_xyz"):
        load_external_plugins(modules=["no_such_module_xyz"])


def test_invalid_parameter_is_one_clear_config_error(tmp_path):
    @register("param_seg")
    class ParamSeg(Segmenter):
        class Params(Params):
            threshold: float = 0.5

        def run(self, observation):
            raise AssertionError

    ctx = StageContext(run_dir=tmp_path, cache_dir=tmp_path)
    stage = build_plugin("segmenter", {"plugin": "param_seg", "threshold": 0.7}, ctx, slot="segmenter")
    assert stage.params.threshold == 0.7
    with pytest.raises(ConfigError, match="invalid parameter 'threshold'"):
        build_plugin("segmenter", {"plugin": "param_seg", "threshold": "high"}, ctx, slot="segmenter")
    with pytest.raises(ConfigError, match="invalid parameter 'colour'"):
        build_plugin("segmenter", {"plugin": "param_seg", "colour": 1}, ctx, slot="segmenter")
    with pytest.raises(PluginError, match="no 'plugin' key"):
        build_plugin("segmenter", {"threshold": 1}, ctx, slot="segmenter")


def test_every_builtin_module_registers_under_its_own_name():
    from shapegrasp.stages import STAGE_KINDS

    for kind in list(STAGE_KINDS) + ["llm"]:
        for name in builtin_names(kind):
            cls = registry(kind).get(name)
            assert cls.plugin_name == name and cls.kind == kind
