"""Shared fixtures: run the CLI in a subprocess with its outputs in a temporary folder."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture
def run_cli(tmp_path):
    """Run `python -m shapegrasp <args>` with run dir and cache under tmp_path."""

    def _run(*args: str, run_dir: Path | None = None, env: dict | None = None, timeout: float = 600):
        run_dir = run_dir or tmp_path / "run"
        full_env = {**os.environ, "SHAPEGRASP_CACHE_DIR": str(tmp_path / "cache"), **(env or {})}
        cmd = [sys.executable, "-m", "shapegrasp", f"hydra.run.dir={run_dir}", *args]
        proc = subprocess.run(cmd, cwd=REPO, env=full_env, capture_output=True, text=True, timeout=timeout)
        proc.run_dir = run_dir  # type: ignore[attr-defined]
        result = run_dir / "result.json"
        proc.result = json.loads(result.read_text()) if result.exists() else None  # type: ignore[attr-defined]
        return proc

    return _run
