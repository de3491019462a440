"""What a benchmark run does: the command line, parsed."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class BenchSettings:
    """What a benchmark run does (the command line, parsed)."""

    out_dir: Path
    overrides: list[str] = field(default_factory=list)  # the user's pipeline overrides
    split: str = "paper"  # paper (the paper's 49 tasks) | dev | test (the task set, every paraphrase)
    tasks: str = "all"  # all | comma-separated item ids, object ids or item indices
    first: int | None = None  # then keep only the first N of those
    sample: int | None = None  # or N of those spread over the categories (bench.sampling), by the seed
    executor: bool = False
    seed: int = 0
    segmenter: str = "mask"
    pictures: bool = False
    cache_dir: Path | None = None  # CoACD/LLM cache; default <out_dir>/cache
    retry_failed: bool = False
    jobs: int = 1  # items run at once, each in its own worker process
    baselines: bool = True  # also score the trivial baselines on every item's graph
    camera: str = "top-down"  # top-down (scene=sim) | oblique (scene=sim_oblique); see items.CAMERAS
    phrasings: str = "all"  # all | first: only each task's first phrasing
