"""Registry: one per kind, duplicates and unknown names fail loudly, built-ins load lazily."""
import sys
import textwrap

import pytest

from shapegrasp.errors import ConfigError, PluginError
from shapegrasp.plugin import Params
from shapegrasp.registry import Registry, builtin_names, load_external_plugins, register, registry
from shapegrasp.stage_kinds import Segmenter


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


def test_kinds_have_separate_registries(clean_registry):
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


def test_external_module_from_config_list(tmp_path, clean_registry):
    (tmp_path / "ext_seg_plugin.py").write_text(textwrap.dedent("""
        from shapegrasp.registry import register
        from shapegrasp.stage_kinds import Segmenter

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


def test_invalid_parameter_is_one_clear_config_error(ctx, clean_registry):
    @register("param_seg")
    class ParamSeg(Segmenter):
        class Params(Params):
            threshold: float = 0.5

        def run(self, observation):
            raise AssertionError

    build = registry("segmenter").build
    stage = build({"plugin": "param_seg", "threshold": 0.7}, ctx, slot="segmenter")
    assert stage.params.threshold == 0.7
    with pytest.raises(ConfigError, match="invalid parameter 'threshold'"):
        build({"plugin": "param_seg", "threshold": "high"}, ctx, slot="segmenter")
    with pytest.raises(ConfigError, match=r"no parameter 'colour' \(its parameters: threshold\)"):
        build({"plugin": "param_seg", "colour": 1}, ctx, slot="segmenter")
    with pytest.raises(ConfigError, match="no parameter 'treshold'; did you mean threshold"):
        build({"plugin": "param_seg", "treshold": 1}, ctx, slot="segmenter")
    with pytest.raises(PluginError, match="no 'plugin' key"):
        build({"threshold": 1}, ctx, slot="segmenter")


def test_registering_a_class_of_the_wrong_kind_fails(clean_registry):
    from shapegrasp.stage_kinds import Reasoner

    class NotASegmenter(Reasoner):
        kind = "segmenter"

        def run(self, observation, graph):
            raise AssertionError

    with pytest.raises(PluginError, match="does not subclass shapegrasp.stage_kinds.Segmenter"):
        register("wrong_kind")(NotASegmenter)


def test_restored_registries_undo_registrations():
    from shapegrasp.registry import restored_registries

    with restored_registries():
        @register("temporary_seg")
        class Temp(Segmenter):
            def run(self, observation):
                raise AssertionError

        assert registry("segmenter").get("temporary_seg") is Temp
    with pytest.raises(PluginError, match="unknown segmenter plugin 'temporary_seg'"):
        registry("segmenter").get("temporary_seg")


def test_every_builtin_module_registers_under_its_own_name():
    from shapegrasp.stage_kinds import KINDS

    assert "decomposer" in KINDS and "llm" in KINDS
    for kind, base in KINDS.items():
        for name in builtin_names(kind):
            cls = registry(kind).get(name)
            assert cls.plugin_name == name and cls.kind == kind and issubclass(cls, base)
