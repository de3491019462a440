"""The object catalog: counts, task consistency, determinism, physical plausibility."""
from __future__ import annotations

import numpy as np
import pytest

from shapegrasp.errors import InputError
from shapegrasp.objects import categories, load_tasks, make_object, object_ids, object_name, task_id
from shapegrasp.objects.primitives import bounds, part_points

GRIPPER_MAX_M = 0.085


def test_counts_match_the_paper():
    assert len(object_ids()) == 38
    assert len(set(object_ids())) == 38
    assert len(categories()) == 12
    assert len(load_tasks()) == 49
    assert len({task_id(i, t) for i, t in enumerate(load_tasks())}) == 49


def test_every_object_has_a_task_and_every_task_an_object():
    ids = set(object_ids())
    tasks = load_tasks()
    assert {t.object_id for t in tasks} == ids


@pytest.mark.parametrize("task", load_tasks(), ids=lambda t: f"{t.object_id}:{t.task}")
def test_accepted_and_avoided_parts_exist_on_the_object(task):
    names = set(make_object(task.object_id).part_names())
    assert task.accepted_parts, "a task must accept some part"
    assert set(task.accepted_parts) <= names
    assert set(task.avoid_parts) <= names
    assert not set(task.accepted_parts) & set(task.avoid_parts)


@pytest.mark.parametrize("object_id", object_ids())
def test_objects_rest_on_the_table_and_fit_a_top_down_view(object_id):
    obj = make_object(object_id)
    lo, hi = bounds(obj.parts)
    assert lo[2] == pytest.approx(0.0, abs=1e-9)
    assert abs(lo[0] + hi[0]) < 1e-9 and abs(lo[1] + hi[1]) < 1e-9  # centred in x, y
    assert 0.05 < (hi - lo)[:2].max() < 0.40  # tabletop size
    assert len(set(obj.part_names())) >= 2


def _narrow_width(points: np.ndarray) -> float:
    """Smallest extent of the points' top-down footprint over directions (a caliper width)."""
    xy = points[:, :2] - points[:, :2].mean(axis=0)
    widths = []
    for a in np.linspace(0, np.pi, 90, endpoint=False):
        d = np.array([np.cos(a), np.sin(a)])
        proj = xy @ d
        widths.append(proj.max() - proj.min())
    return float(min(widths))


@pytest.mark.parametrize("task", load_tasks(), ids=lambda t: f"{t.object_id}:{t.task}")
def test_some_accepted_part_fits_the_gripper(task):
    obj = make_object(task.object_id)
    limit = (task.gripper_max_width_cm / 100) if task.gripper_max_width_cm else GRIPPER_MAX_M
    widths = [_narrow_width(part_points(p)) for p in obj.parts if p.name in task.accepted_parts]
    assert min(widths) < limit


def test_width_constrained_wine_task_needs_the_neck():
    t = next(t for t in load_tasks() if t.gripper_max_width_cm)
    obj = make_object(t.object_id)
    body = next(p for p in obj.parts if p.name == "body")
    assert 2 * body.size[0] > t.gripper_max_width_cm / 100  # body too wide: the neck is the answer
    assert t.accepted_parts == ["neck"]


def test_same_seed_same_object_other_seed_other_object():
    a, b = make_object("hammer_01", seed=3), make_object("hammer_01", seed=3)
    assert a.model_dump() == b.model_dump()
    c = make_object("hammer_01", seed=4)
    assert a.model_dump() != c.model_dump()
    assert a.part_names() == c.part_names()
    # instances of one category differ from each other under the same seed
    assert make_object("hammer_02").model_dump()["parts"] != make_object("hammer_01").model_dump()["parts"]


def test_category_name_picks_its_first_instance():
    assert make_object("soldering iron").object_id == "soldering_iron_01"
    assert make_object("soldering_iron").object_id == "soldering_iron_01"
    assert make_object("teacup_01").category == "mug"
    assert object_name("teacup_01") == "teacup"
    assert object_name("mug_02") == "mug"


def test_unknown_object_is_a_clear_error():
    with pytest.raises(InputError, match="unknown object 'toaster'"):
        make_object("toaster")


def test_colours_and_densities_are_plausible():
    for oid in object_ids():
        for p in make_object(oid).parts:
            assert all(0.0 <= c <= 1.0 for c in p.color)
            assert 100 <= p.density <= 10000
