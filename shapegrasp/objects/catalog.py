"""The benchmark's object catalog: which objects exist, how to build one, and the tasks.

The lists are data (``data/objects.yaml``, ``data/tasks.yaml``); the geometry comes from
the per-category builders in :mod:`shapegrasp.objects.generators`. Building is
deterministic: the same object id and seed give the same object, another seed gives
other dimensions and colours.
"""
from __future__ import annotations

import zlib
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from shapegrasp.errors import InputError
from shapegrasp.sim.object_spec import ObjectSpec, TaskSpec

from .generators import BUILDERS
from .primitives import rest_on_table

DATA_DIR = Path(__file__).resolve().parent / "data"


@lru_cache(maxsize=None)
def _objects_data() -> dict[str, Any]:
    with open(DATA_DIR / "objects.yaml", encoding="utf-8") as f:
        return yaml.safe_load(f)


def _entries() -> dict[str, dict[str, Any]]:
    return {e["id"]: e for e in _objects_data()["objects"]}


def _norm(name: str) -> str:
    return " ".join(name.replace("_", " ").replace("-", " ").lower().split())


def object_ids() -> list[str]:
    """All object ids, in catalog order (e.g. 'mug_01')."""
    return [e["id"] for e in _objects_data()["objects"]]


def categories() -> list[str]:
    """All categories, in catalog order (e.g. 'mug', 'soldering iron')."""
    seen: dict[str, None] = {}
    for e in _objects_data()["objects"]:
        seen.setdefault(e["category"], None)
    return list(seen)


def object_name(object_id: str) -> str:
    """What a person calls this object (the object name given to the pipeline)."""
    e = _resolve(object_id)
    return e.get("name", e["category"])


def _resolve(object_id_or_category: str) -> dict[str, Any]:
    entries = _entries()
    if object_id_or_category in entries:
        return entries[object_id_or_category]
    wanted = _norm(object_id_or_category)
    for e in entries.values():
        if _norm(e["id"]) == wanted:
            return e
    for e in entries.values():
        if _norm(e["category"]) == wanted:
            return e
    raise InputError(f"unknown object {object_id_or_category!r}: give an object id such as "
                     f"'hammer_01' or a category ({', '.join(categories())})")


def make_object(object_id_or_category: str, seed: int = 0) -> ObjectSpec:
    """Build one object: by id ('hammer_02'), or by category ('hammer', its first instance)."""
    e = _resolve(object_id_or_category)
    category = e["category"]
    palette = _objects_data()["palettes"][category]
    rng = np.random.default_rng([zlib.crc32(e["id"].encode("utf-8")), int(seed) & 0xFFFFFFFF])
    parts = BUILDERS[category](rng, palette, **e.get("style", {}))
    return ObjectSpec(object_id=e["id"], category=category, parts=rest_on_table(parts),
                      friction=float(e.get("friction", 1.0)))


@lru_cache(maxsize=None)
def _tasks_data() -> tuple[TaskSpec, ...]:
    with open(DATA_DIR / "tasks.yaml", encoding="utf-8") as f:
        raw = yaml.safe_load(f)["tasks"]
    return tuple(TaskSpec(**t) for t in raw)


def load_tasks() -> list[TaskSpec]:
    """The benchmark's object-task pairs, in order."""
    return [t.model_copy(deep=True) for t in _tasks_data()]


def task_id(index: int, task: TaskSpec) -> str:
    """A stable, readable id for one benchmark item, e.g. '07_hammer_01_hand_over'."""
    slug = "_".join(_norm(task.task).split())
    return f"{index:02d}_{task.object_id}_{slug}"
