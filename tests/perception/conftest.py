from __future__ import annotations

from pathlib import Path

import pytest

from shapegrasp.perception.synthetic import cluttered_frame, sample_hammer_frame
from shapegrasp.stage import StageContext


@pytest.fixture(scope="session")
def hammer():
    return sample_hammer_frame(seed=3)


@pytest.fixture(scope="session")
def clutter():
    return cluttered_frame(seed=1)


@pytest.fixture
def ctx(tmp_path: Path) -> StageContext:
    return StageContext(run_dir=tmp_path / "run", cache_dir=tmp_path / "cache")
