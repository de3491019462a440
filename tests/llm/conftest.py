"""Fixtures for the LLM backend tests: a reasoner wired to a scripted OpenAI-compatible server."""
from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "reasoning"))

from shapegrasp.builder import build_plugin  # noqa: E402
from shapegrasp.stage import StageContext  # noqa: E402


@pytest.fixture
def make_reasoner(tmp_path):
    """Build the four_stage reasoner with a litellm backend pointed at ``server``."""

    def _make(server, *, llm: dict | None = None, **params):
        node = {"plugin": "litellm", "model": "openai/scripted-model", "api_base": server.api_base,
                "timeout_s": 5.0, "max_retries": 3, "backoff_initial_s": 0.01,
                "backoff_max_s": 0.05, "cache": False, **(llm or {})}
        ctx = StageContext(run_dir=tmp_path / "run", cache_dir=tmp_path / "cache", components={"llm": node})
        return build_plugin("reasoner", {"plugin": "four_stage", **params}, ctx, slot="reasoner")

    return _make
