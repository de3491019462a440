"""Fixtures: the four_stage reasoner with the offline backend, on hand-made graphs."""
from __future__ import annotations

import json

import pytest

from shapegrasp.builder import build_plugin
from shapegrasp.stage import RobotSpec, StageContext


@pytest.fixture
def offline(tmp_path):
    """``offline(obj, task, graph, robot=None, **reasoner_params)`` -> (PartReasoning, transcript)."""
    import graph_factory as gf

    def _run(obj, task, graph, *, robot=None, attributes=(), **params):
        ctx = StageContext(run_dir=tmp_path / "run", cache_dir=tmp_path / "cache",
                           robot=robot or RobotSpec(), components={"llm": {"plugin": "offline"}})
        stage = build_plugin("reasoner", {"plugin": "four_stage", **params}, ctx, slot="reasoner")
        result = stage.run(observation=gf.observation(obj, task, attributes), graph=graph)
        return result, json.loads((tmp_path / "run" / "llm_transcript.json").read_text())

    return _run
