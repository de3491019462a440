"""The pipeline's stage kinds: the ``Stage`` base class and one base class per kind.

A plugin subclasses one of these and registers itself:

    from shapegrasp.registry import register
    from shapegrasp.stage_kinds import Segmenter

    @register("my_segmenter")
    class MySegmenter(Segmenter):
        class Params(Segmenter.Params):
            threshold: float = 0.5
        def run(self, observation):
            return ObjectMask(mask=..., method="my_segmenter")

A stage declares the artifacts it reads (``inputs``) and writes (``outputs``) by name and
type; :class:`shapegrasp.dag.Pipeline` derives the run order from those names. The
component kinds (things stages use but that are not steps of the DAG, such as the LLM
backend) are listed in ``COMPONENT_KINDS``.
"""
from __future__ import annotations

import inspect
from abc import abstractmethod
from pathlib import Path
from typing import Any, ClassVar

from .artifacts import (Decomposition, ExecutionOutcome, GraspPose, ObjectMask, ObjectPoints,
                        Observation, PartReasoning, SelectedDecomposition, ShapeGraph, SupportPlane)
from .errors import StageError
from .llm.backend import LLMBackend
from .plugin import Plugin


class Stage(Plugin):
    """A pipeline step with declared, typed inputs and outputs.

    Subclasses set ``inputs`` and ``outputs`` (artifact name -> artifact type) and
    implement ``run(**inputs)``, returning a dict of outputs (or the single output).
    ``optional_inputs`` may be absent from the pipeline; ``run`` then receives None.
    ``input_hints`` say what to select so that an input is produced (for the error).
    """

    inputs: ClassVar[dict[str, type]] = {}
    outputs: ClassVar[dict[str, type]] = {}
    optional_inputs: ClassVar[frozenset[str]] = frozenset()
    input_hints: ClassVar[dict[str, str]] = {}

    @abstractmethod
    def run(self, **inputs: Any) -> Any:
        """Compute the declared outputs from the declared inputs."""

    def __init_subclass__(cls, **kw: Any) -> None:
        super().__init_subclass__(**kw)
        run = cls.__dict__.get("run")
        if run is not None and not getattr(run, "__isabstractmethod__", False):
            check_run_signature(cls, run)

    def amend(self, inputs: dict[str, Any], outputs: dict[str, Any]) -> dict[str, Any]:
        """Artifacts among this stage's inputs that it hands on revised (name -> new artifact),
        after it ran; the DAG replaces them for the stages that follow. None by default."""
        return {}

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


def check_run_signature(cls: type, run: Any) -> None:
    """A stage's ``run`` must take each declared input by name and require nothing else: a
    plugin that does not is the plugin's error (a PluginError naming its class), at import."""
    from .errors import PluginError

    params = [p for p in list(inspect.signature(run).parameters.values())[1:]]  # without self
    names = {p.name for p in params if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)}
    has_kwargs = any(p.kind is p.VAR_KEYWORD for p in params)
    missing = [n for n in cls.inputs if n not in names and not has_kwargs]
    extra = [p.name for p in params if p.default is p.empty and p.name not in cls.inputs
             and p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY, p.POSITIONAL_ONLY)]
    if missing or extra:
        why = "; ".join(filter(None, [f"does not take its declared input(s) {', '.join(missing)}" if missing else "",
                                      f"requires {', '.join(extra)}, which {'is' if len(extra) == 1 else 'are'} "
                                      f"not declared inputs" if extra else ""]))
        want = ", ".join(["self", *cls.inputs])
        raise PluginError(f"plugin class {cls.__module__}.{cls.__qualname__}: run() {why}; a {cls.kind or 'stage'} "
                          f"stage's run takes its inputs by name: def run({want})")


class SceneSource(Stage):
    """Produces the observation: from files, a bundled sample, or a simulator."""

    kind: ClassVar[str] = "scene"
    inputs: ClassVar[dict[str, type]] = {}
    outputs: ClassVar[dict[str, type]] = {"observation": Observation}


class Segmenter(Stage):
    """Observation + in-points -> object mask. A segmenter that fits the support plane on
    the way adds ``support_plane`` to its outputs; otherwise the point cloud stage fits it."""

    kind: ClassVar[str] = "segmenter"
    inputs: ClassVar[dict[str, type]] = {"observation": Observation}
    outputs: ClassVar[dict[str, type]] = {"mask": ObjectMask}


class PointCloudBuilder(Stage):
    """Mask + depth + intrinsics -> the object's 3D points, depth confidence and support plane."""

    kind: ClassVar[str] = "pointcloud"
    inputs: ClassVar[dict[str, type]] = {"observation": Observation, "mask": ObjectMask,
                                         "support_plane": SupportPlane}
    optional_inputs: ClassVar[frozenset[str]] = frozenset({"support_plane"})
    outputs: ClassVar[dict[str, type]] = {"object_points": ObjectPoints}


class Decomposer(Stage):
    """A convex decomposition with its threshold search (``decomposer_2d`` / ``decomposer_3d`` slots)."""

    kind: ClassVar[str] = "decomposer"


class Decomposer2D(Decomposer):
    """Mask -> convex parts C2D."""

    inputs: ClassVar[dict[str, type]] = {"observation": Observation, "mask": ObjectMask}
    outputs: ClassVar[dict[str, type]] = {"parts_2d": Decomposition}


class Decomposer3D(Decomposer):
    """Object points -> convex parts C3D projected to the image."""

    inputs: ClassVar[dict[str, type]] = {"observation": Observation, "mask": ObjectMask,
                                         "object_points": ObjectPoints}
    outputs: ClassVar[dict[str, type]] = {"parts_3d": Decomposition}


class DecompositionSelector(Stage):
    """C2D and/or C3D -> the decomposition C* the graph is built from."""

    kind: ClassVar[str] = "selector"
    inputs: ClassVar[dict[str, type]] = {"parts_2d": Decomposition, "parts_3d": Decomposition,
                                         "object_points": ObjectPoints}
    optional_inputs: ClassVar[frozenset[str]] = frozenset({"parts_2d", "parts_3d"})
    outputs: ClassVar[dict[str, type]] = {"parts": SelectedDecomposition}


class GraphBuilder(Stage):
    """C* -> shape graph G with attributes and edges."""

    kind: ClassVar[str] = "graph"
    inputs: ClassVar[dict[str, type]] = {"observation": Observation, "mask": ObjectMask,
                                         "object_points": ObjectPoints, "parts": SelectedDecomposition}
    outputs: ClassVar[dict[str, type]] = {"graph": ShapeGraph}


class Reasoner(Stage):
    """Object name + task + G -> part label and task score per node."""

    kind: ClassVar[str] = "reasoner"
    inputs: ClassVar[dict[str, type]] = {"observation": Observation, "graph": ShapeGraph}
    outputs: ClassVar[dict[str, type]] = {"reasoning": PartReasoning}

    def amend(self, inputs: dict[str, Any], outputs: dict[str, Any]) -> dict[str, Any]:
        """The graph handed on with each node's label set from the reasoning (planners and
        result.json see labelled nodes; the graph stage's own artifact is left as it was)."""
        graph, reasoning = inputs.get("graph"), outputs.get("reasoning")
        labels = dict(getattr(reasoning, "labels", None) or {})
        if graph is None or not labels:
            return {}
        nodes = [n.model_copy(update={"label": labels.get(n.id, n.label)}) for n in graph.nodes]
        return {"graph": graph.model_copy(update={"nodes": nodes})}


class GraspPlanner(Stage):
    """Ranked nodes + object points -> grasp pose."""

    kind: ClassVar[str] = "planner"
    inputs: ClassVar[dict[str, type]] = {"observation": Observation, "graph": ShapeGraph,
                                         "reasoning": PartReasoning, "object_points": ObjectPoints}
    outputs: ClassVar[dict[str, type]] = {"grasp": GraspPose}


class Executor(Stage):
    """Grasp pose -> outcome of a (real or simulated) grasp-and-lift."""

    kind: ClassVar[str] = "executor"
    inputs: ClassVar[dict[str, type]] = {"observation": Observation, "grasp": GraspPose}
    outputs: ClassVar[dict[str, type]] = {"execution": ExecutionOutcome}


STAGE_KINDS: dict[str, type[Stage]] = {cls.kind: cls for cls in (
    SceneSource, Segmenter, PointCloudBuilder, Decomposer, DecompositionSelector, GraphBuilder,
    Reasoner, GraspPlanner, Executor)}
"""Stage kind -> its base class (the ``pipeline:`` section of the config maps slots to kinds)."""

COMPONENT_KINDS: dict[str, type[Plugin]] = {LLMBackend.kind: LLMBackend}
"""Component kind -> its base class (the ``components:`` section maps component slots to kinds)."""

KINDS: dict[str, type[Plugin]] = {**STAGE_KINDS, **COMPONENT_KINDS}
