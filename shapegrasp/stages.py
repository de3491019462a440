"""One base class per stage kind. A plugin subclasses one of these and registers itself:

    from shapegrasp.registry import register
    from shapegrasp.stages import Segmenter

    @register("my_segmenter")
    class MySegmenter(Segmenter):
        class Params(Segmenter.Params):
            threshold: float = 0.5
        def run(self, observation):
            return ObjectMask(mask=..., method="my_segmenter")
"""
from __future__ import annotations

from typing import ClassVar

from .artifacts import (Decomposition, ExecutionOutcome, GraspPose, ObjectMask, ObjectPoints,
                        Observation, PartReasoning, SelectedDecomposition, ShapeGraph)
from .stage import Stage


class SceneSource(Stage):
    """Produces the observation: from files, a bundled sample, or a simulator."""

    kind: ClassVar[str] = "scene"
    inputs: ClassVar[dict[str, type]] = {}
    outputs: ClassVar[dict[str, type]] = {"observation": Observation}


class Segmenter(Stage):
    """Observation + in-points -> object mask."""

    kind: ClassVar[str] = "segmenter"
    inputs: ClassVar[dict[str, type]] = {"observation": Observation}
    outputs: ClassVar[dict[str, type]] = {"mask": ObjectMask}


class PointCloudBuilder(Stage):
    """Mask + depth + intrinsics -> the object's 3D points and depth confidence."""

    kind: ClassVar[str] = "pointcloud"
    inputs: ClassVar[dict[str, type]] = {"observation": Observation, "mask": ObjectMask}
    outputs: ClassVar[dict[str, type]] = {"object_points": ObjectPoints}


class Decomposer2D(Stage):
    """Mask -> convex parts C2D (with its threshold search)."""

    kind: ClassVar[str] = "decomposer"
    inputs: ClassVar[dict[str, type]] = {"observation": Observation, "mask": ObjectMask}
    outputs: ClassVar[dict[str, type]] = {"parts_2d": Decomposition}


class Decomposer3D(Stage):
    """Object points -> convex parts C3D projected to the image (with its threshold search)."""

    kind: ClassVar[str] = "decomposer"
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


class GraspPlanner(Stage):
    """Best node + object points -> grasp pose."""

    kind: ClassVar[str] = "planner"
    inputs: ClassVar[dict[str, type]] = {"observation": Observation, "graph": ShapeGraph,
                                         "reasoning": PartReasoning, "object_points": ObjectPoints}
    outputs: ClassVar[dict[str, type]] = {"grasp": GraspPose}


class Executor(Stage):
    """Grasp pose -> outcome of a (real or simulated) grasp-and-lift."""

    kind: ClassVar[str] = "executor"
    inputs: ClassVar[dict[str, type]] = {"observation": Observation, "grasp": GraspPose}
    outputs: ClassVar[dict[str, type]] = {"execution": ExecutionOutcome}


STAGE_KINDS: dict[str, type[Stage]] = {
    "scene": SceneSource, "segmenter": Segmenter, "pointcloud": PointCloudBuilder,
    "decomposer": Stage, "selector": DecompositionSelector, "graph": GraphBuilder,
    "reasoner": Reasoner, "planner": GraspPlanner, "executor": Executor,
}
