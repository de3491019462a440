"""Fixtures for the decomposition tests: stage builders with a temporary cache."""
from __future__ import annotations

import pytest

from shapegrasp.registry import registry
from shapegrasp.stage import StageContext


@pytest.fixture
def context(tmp_path):
    return StageContext(run_dir=tmp_path / "run", cache_dir=tmp_path / "cache")


@pytest.fixture
def make_stage(context):
    """make_stage("coacd_2d", cache=False, ...) -> a stage built the way the runner builds it."""

    def _make(name: str, kind: str = "decomposer", **params):
        cls = registry(kind).get(name)
        return cls(cls.Params(**params), context)

    return _make

