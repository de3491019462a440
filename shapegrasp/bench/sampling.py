"""``--sample N``: N items spread over the categories, the same N for the same seed.

``--first N`` takes the first N items of the split's order, which is grouped by object: five
mugs. A sample instead goes round-robin over the categories (in an order drawn from the seed,
so a sample smaller than the number of categories is not always the same few kinds of
object); within a category round-robin over its tasks, and within a task over its phrasings,
each in an order drawn from the seed. The sample is returned in the split's order.
"""
from __future__ import annotations

import random
from functools import lru_cache
from typing import Any, Sequence


@lru_cache(maxsize=None)
def object_category(object_id: str) -> str:
    """The category of a catalog object (built once per process; a few ms)."""
    from shapegrasp.objects.catalog import make_object

    return make_object(object_id, 0).category


def _round_robin(queues: list[list[Any]]) -> list[Any]:
    out: list[Any] = []
    queues = [list(q) for q in queues]
    while any(queues):
        for q in queues:
            if q:
                out.append(q.pop(0))
    return out


def sample_spread(items: Sequence[Any], n: int, seed: int = 0) -> list[Any]:
    """``n`` of ``items`` (objects with ``object_id``, ``group`` and ``index``) spread over their
    categories, then their tasks, then their phrasings; deterministic for a seed; in input order."""
    if n < 1:
        from shapegrasp.errors import InputError

        raise InputError(f"--sample must be at least 1, got {n}")
    rng = random.Random(f"bench-sample:{seed}")
    by_cat: dict[str, dict[str, list[Any]]] = {}
    for it in items:
        by_cat.setdefault(object_category(it.object_id), {}).setdefault(str(it.group or it.item_id), []).append(it)
    cats = sorted(by_cat)
    rng.shuffle(cats)
    per_cat = []
    for cat in cats:
        groups = [by_cat[cat][g] for g in sorted(by_cat[cat])]
        rng.shuffle(groups)
        for g in groups:
            rng.shuffle(g)
        per_cat.append(_round_robin(groups))
    chosen = _round_robin(per_cat)[:n]
    order = {id(it): k for k, it in enumerate(items)}
    return sorted(chosen, key=lambda it: order[id(it)])


def selection_text(settings: dict[str, Any]) -> str:
    """How the run's items were chosen, for the report: all, the first N, or a spread sample."""
    tasks = str(settings.get("tasks") or "all")
    base = "all items" if tasks == "all" else f"items `{tasks}`"
    if settings.get("sample"):
        return (f"{settings['sample']} of {base}, sampled round-robin over categories "
                f"(`--sample`, seed {settings.get('seed', 0)})")
    if settings.get("first"):
        return f"the first {settings['first']} of {base} (`--first`: in split order, so few categories)"
    return base
