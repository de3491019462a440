"""The DAG runner: order from declared artifacts; wiring errors fail before anything runs."""
from typing import ClassVar

import pytest

from shapegrasp.artifacts import Artifact
from shapegrasp.errors import InputError, PipelineError, StageError
from shapegrasp.dag import Pipeline
from shapegrasp.stage_kinds import Stage


class Number(Artifact):
    value: float


def make_stage(name, inputs, outputs, fn, ctx, optional=()):
    cls = type(name, (Stage,), {
        "kind": "test", "plugin_name": name.lower(),
        "inputs": {i: Number for i in inputs}, "outputs": {o: Number for o in outputs},
        "optional_inputs": frozenset(optional),
        "run": lambda self, **kw: fn(**kw),
    })
    return cls(Stage.Params(), ctx)


def test_runs_in_dependency_order_whatever_the_declaration_order(ctx):
    calls = []

    def src():
        calls.append("src")
        return Number(value=2)

    def double(a):
        calls.append("double")
        return Number(value=a.value * 2)

    def add(a, b):
        calls.append("add")
        return {"c": Number(value=a.value + b.value)}

    p = Pipeline({
        "add": make_stage("Add", ["a", "b"], ["c"], add, ctx),
        "double": make_stage("Double", ["a"], ["b"], double, ctx),
        "src": make_stage("Src", [], ["a"], src, ctx),
    })
    run = p.run()
    assert calls == ["src", "double", "add"]
    assert run.artifacts["c"].value == 6
    assert set(run.timings_s) == {"src", "double", "add"}
    text = p.describe()
    assert text.index("src") < text.index("double") < text.index("add")


def test_cycle_fails_at_build_time(ctx):
    never = lambda **kw: pytest.fail("ran")  # noqa: E731
    with pytest.raises(PipelineError, match="cycle"):
        Pipeline({"x": make_stage("X", ["b"], ["a"], never, ctx),
                  "y": make_stage("Y", ["a"], ["b"], never, ctx)})


def test_two_producers_of_one_artifact_fail(ctx):
    never = lambda **kw: pytest.fail("ran")  # noqa: E731
    with pytest.raises(PipelineError, match="'a' is produced by two stages: 'x' and 'y'"):
        Pipeline({"x": make_stage("X", [], ["a"], never, ctx),
                  "y": make_stage("Y", [], ["a"], never, ctx)})


def test_missing_producer_fails_naming_stage_and_artifact(ctx):
    never = lambda **kw: pytest.fail("ran")  # noqa: E731
    with pytest.raises(PipelineError, match="stage 'x' .* needs artifact 'missing'"):
        Pipeline({"x": make_stage("X", ["missing"], ["a"], never, ctx)})


def test_optional_input_without_producer_gets_none(ctx):
    seen = {}

    def f(maybe):
        seen["maybe"] = maybe
        return Number(value=1)

    Pipeline({"x": make_stage("X", ["maybe"], ["a"], f, ctx, optional=["maybe"])}).run()
    assert seen == {"maybe": None}


def test_wrong_output_type_and_missing_output_are_stage_errors(ctx):
    with pytest.raises(StageError, match="declared Number"):
        Pipeline({"x": make_stage("X", [], ["a"], lambda: {"a": 3}, ctx)}).run()
    with pytest.raises(StageError, match="did not produce its declared output 'b'"):
        Pipeline({"x": make_stage("X", [], ["a", "b"], lambda: {"a": Number(value=1)}, ctx)}).run()


def test_artifact_validation_error_becomes_input_error_tagged_with_stage(ctx):
    with pytest.raises(InputError) as err:
        Pipeline({"x": make_stage("X", [], ["a"], lambda: Number(value="not a number"), ctx)}).run()
    assert err.value.stage_slot == "x"


def test_run_signature_is_checked_against_declared_inputs():
    from shapegrasp.errors import PluginError

    with pytest.raises(PluginError, match=r"Bad: run\(\) does not take its declared input\(s\) a; "
                                          r"requires other, which is not declared inputs"):
        class Bad(Stage):
            inputs: ClassVar = {"a": Number}
            outputs: ClassVar = {"b": Number}

            def run(self, other):
                return None

    class Fine(Stage):  # extra parameters with defaults, or **inputs, are fine
        inputs: ClassVar = {"a": Number}
        outputs: ClassVar = {"b": Number}

        def run(self, a, scale=2):
            return None

    class AlsoFine(Stage):
        inputs: ClassVar = {"a": Number}
        outputs: ClassVar = {"b": Number}

        def run(self, **inputs):
            return None
