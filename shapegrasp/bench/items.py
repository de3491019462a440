"""Which benchmark items run, and the config each item runs with.

An item is one object and one phrasing of a task: the paper suite's 49 object-task pairs
(``shapegrasp/objects/data/tasks.yaml``, ``--split paper``) or each paraphrase of the task
set's items (``--split dev`` / ``--split test``, ``shapegrasp/objects/data/taskset/``).
The camera (``--camera``) picks the simulated scene option: ``top-down`` is ``scene=sim``
(the overhead camera), ``oblique`` is ``scene=sim_oblique`` (random azimuth, elevation
30-75 degrees, neighbours touching the object, stereo depth). An oblique item's id ends in
``@oblique``, so both cameras' records and run folders live side by side in one output folder.
Its config is the variant's base config (the user's and the variant's overrides, composed
once per process) with the item's own values (simulated scene, object, task, attributes)
set on a copy, which equals composing everything from scratch (a test checks it).
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from shapegrasp.errors import InputError
from shapegrasp.objects.catalog import load_tasks, object_name, task_id
from shapegrasp.sim.object_spec import TaskSpec

from .settings import BenchSettings
from .suites import Variant


@dataclass(frozen=True)
class BenchItem:
    """One run of the benchmark: an object, one phrasing of a task, and its ground truth.

    ``group`` is the task the phrasing belongs to (the task-set item; for the paper suite the
    item itself), so paraphrases of one task can be compared; ``tags`` say what it tests."""

    index: int
    item_id: str
    task: TaskSpec
    split: str = "paper"
    group: str = ""
    tags: tuple[str, ...] = ()
    phrasing: int = 0
    camera: str = "top-down"

    @property
    def object_id(self) -> str:
        return self.task.object_id


SPLITS = ("paper", "dev", "test")
# camera -> the scene option its items run with (conf/scene/<option>.yaml)
CAMERAS = {"top-down": "sim", "oblique": "sim_oblique"}
PHRASINGS = ("all", "first")


def camera_suffix(camera: str) -> str:
    """What an item id of this camera ends with ('' for the top-down camera)."""
    if camera not in CAMERAS:
        raise InputError(f"--camera: unknown camera {camera!r}; choose one of {', '.join(CAMERAS)}")
    return "" if camera == "top-down" else f"@{camera}"


def base_item_id(item_id: str) -> str:
    """The item id without its camera suffix (the same item seen by either camera)."""
    return item_id.split("@", 1)[0]


def split_key(split: str, camera: str = "top-down") -> str:
    """The metrics' key of one split seen by one camera: 'dev', 'dev@oblique'."""
    return split if camera == "top-down" else f"{split}@{camera}"


def split_items(split: str = "paper") -> list[BenchItem]:
    """Every run of a split: the paper suite's 49 tasks, or each paraphrase of each task-set item."""
    if split == "paper":
        return [BenchItem(i, task_id(i, t), t, "paper", task_id(i, t)) for i, t in enumerate(load_tasks())]
    if split not in SPLITS:
        raise InputError(f"--split: unknown split {split!r}; choose one of {', '.join(SPLITS)}")
    from shapegrasp.objects.taskset import load_taskset

    out: list[BenchItem] = []
    for item in load_taskset(split):
        for k, spec in enumerate(item.task_specs()):
            out.append(BenchItem(len(out), item.phrasing_id(k), spec, split, item.item_id, tuple(item.tags), k))
    return out


def select_items(spec: str = "all", first: int | None = None, split: str = "paper", *,
                 phrasings: str = "all", camera: str = "top-down", sample: int | None = None,
                 seed: int = 0) -> list[BenchItem]:
    """Items of a split by a selection: 'all' or entries, comma-separated; with ``phrasings``
    'first' only each task's first phrasing; then the first N, or (``sample``) N spread over
    the categories for the seed (:mod:`.sampling`); ids suffixed for the camera.

    An entry may be an item index ('7'), an item id ('07_hammer_01_hand_over',
    'dev.mug_01.hot_handover#1'), a task-set item ('dev.mug_01.hot_handover': all its
    phrasings), or an object id ('hammer_01': all its tasks).
    """
    suffix = camera_suffix(camera)
    if phrasings not in PHRASINGS:
        raise InputError(f"--phrasings: choose one of {', '.join(PHRASINGS)}, got {phrasings!r}")
    items = split_items(split)
    spec = str(spec).strip()
    if spec not in ("", "all"):
        items = _pick_items(spec, items)
    if phrasings == "first":
        items = [it for it in items if it.phrasing == 0]
    if first is not None:
        if first < 1:
            raise InputError(f"--first must be at least 1, got {first}")
        items = items[:first]
    if sample is not None:
        if first is not None:
            raise InputError("give --first or --sample, not both")
        from .sampling import sample_spread

        items = sample_spread(items, sample, seed)
    return [replace(it, item_id=it.item_id + suffix, camera=camera) for it in items] if suffix else items


def run_subdir(variant: str, item_id: str) -> str:
    """Where an item's run folder is, relative to the output folder (pictures, result.json)."""
    return f"runs/{variant}/{item_id.replace('#', '_')}"


def _pick_items(spec: str, items: list[BenchItem]) -> list[BenchItem]:
    chosen: dict[int, BenchItem] = {}
    for raw in (s.strip() for s in spec.split(",")):
        if not raw:
            continue
        hits = [it for it in items if raw in (it.item_id, it.object_id, it.group)
                or (raw.isdigit() and int(raw) == it.index)]
        if not hits:
            raise InputError(f"--tasks: no item {raw!r} (give 'all', item indices 0-"
                             f"{len(items) - 1}, item ids or object ids)")
        chosen.update((it.index, it) for it in hits)
    return [chosen[i] for i in sorted(chosen)]


def _quote(value: str) -> str:
    return "'" + value.replace("\\", "\\\\").replace("'", "\\'") + "'"


def _key(override: str) -> str:
    return override.split("=", 1)[0].lstrip("+~")


def as_override(key: str, value: Any) -> str:
    """``key=value`` in Hydra's override grammar for a Python value (strings quoted)."""
    def fmt(v: Any) -> str:
        if isinstance(v, bool):
            return "true" if v else "false"
        if v is None:
            return "null"
        if isinstance(v, (int, float)):
            return repr(v)
        if isinstance(v, (list, tuple)):
            return "[" + ",".join(fmt(x) for x in v) + "]"
        return _quote(str(v))

    return f"{key}={fmt(value)}"


def shared_choices(settings: BenchSettings) -> dict[str, str]:
    """The config groups every item of a run selects: the camera's scene, segmenter, executor."""
    return {"scene": CAMERAS[settings.camera], "segmenter": settings.segmenter,
            "executor": "jaco_sim" if settings.executor else "none"}


def shared_values(settings: BenchSettings) -> dict[str, Any]:
    """The config values every item of a run shares: the seeds and the cache folder."""
    cache = settings.cache_dir or (settings.out_dir / "cache")
    return {"scene.seed": settings.seed, "seed": settings.seed, "cache_dir": str(Path(cache).resolve())}


def item_values(task: TaskSpec) -> dict[str, Any]:
    """The item's own config values: the simulated object, its name, the task, attributes."""
    out: dict[str, Any] = {"scene.object": task.object_id, "object": object_name(task.object_id),
                           "task": task.task, "object_attributes": list(task.attributes)}
    if task.gripper_max_width_cm is not None:
        out["robot.gripper_max_width_cm"] = task.gripper_max_width_cm
        out["robot.tell_llm_gripper_width"] = True
    return out


def shared_overrides(settings: BenchSettings) -> list[str]:
    """What every item shares, as overrides (the groups, then the values)."""
    return ([f"{k}={v}" for k, v in shared_choices(settings).items()]
            + [as_override(k, v) for k, v in shared_values(settings).items()])


def item_overrides(task: TaskSpec, settings: BenchSettings) -> list[str]:
    """The overrides that put one item into the simulator scene (the values above, as text:
    for a config composed from scratch and for the records; runs set the item's values on a
    copy of the shared config instead, see :func:`compose_item`)."""
    return shared_overrides(settings) + [as_override(k, v) for k, v in item_values(task).items()]


def merge_overrides(*groups: list[str]) -> list[str]:
    """Later groups replace earlier overrides of the same key; order otherwise kept."""
    merged: dict[str, str] = {}
    for group in groups:
        for ov in group:
            merged.pop(_key(ov), None)
            merged[_key(ov)] = ov
    return list(merged.values())


def compose(overrides: list[str]) -> Any:
    """Compose the root config from scratch (also inside a running Hydra app, the tuner)."""
    from shapegrasp.api import compose_config

    return compose_config(overrides)


def compose_item(task: TaskSpec, settings: BenchSettings, variant: Variant, session: Any = None) -> Any:
    """The item's config: the session's config for the overrides every item of the variant
    shares (composed once per session), with the item's own values set on a copy.

    Hydra applies plain ``key=value`` overrides after composing the defaults list, so setting
    them on a copy of the composed config gives the config composing ``item_overrides`` would
    (a test checks they are equal, ``hydra`` node aside); composing costs ~0.2 s, the copy a
    few ms. Item keys the user's or the variant's overrides set are left to those overrides.
    Without a ``session`` a new one composes (nothing is kept)."""
    from shapegrasp.api import Session

    base = merge_overrides(shared_overrides(settings), settings.overrides, variant.overrides)
    taken = {_key(ov) for ov in [*settings.overrides, *variant.overrides]}
    values = {k: v for k, v in item_values(task).items() if k not in taken}
    return (session or Session()).request_config(values, base)
