"""Surface materials of the catalog's parts: valid, consistent per part name, and commonsense."""
from __future__ import annotations

import pytest

from shapegrasp.objects import make_object, object_ids
from shapegrasp.sim.object_spec import MATERIALS, PartSpec


@pytest.mark.parametrize("object_id", object_ids())
def test_materials_are_valid_and_one_per_part_name(object_id):
    for seed in (0, 1, 2):
        obj = make_object(object_id, seed=seed)
        by_name: dict[str, set[str]] = {}
        for p in obj.parts:
            assert p.material in MATERIALS
            by_name.setdefault(p.name, set()).add(p.material)
        # the simulator labels pixels by part name, so parts sharing a name share a material
        assert all(len(m) == 1 for m in by_name.values()), by_name


@pytest.mark.parametrize("object_id, part, material", [
    ("wine_bottle_01", "body", "glass"), ("wine_bottle_01", "neck", "glass"), ("wine_bottle_01", "cork", "matte"),
    ("light_bulb_01", "glass", "glass"), ("light_bulb_01", "base", "metal"),
    ("sunglasses_01", "lens", "glass"), ("sunglasses_01", "arm", "glossy"),
    ("knife_01", "blade", "metal"), ("knife_01", "handle", "matte"),
    ("screwdriver_01", "shaft", "metal"), ("saucepan_01", "lid", "metal"),
    ("hammer_01", "handle", "matte"), ("mug_01", "body", "glossy"), ("flower_01", "petal", "matte"),
])
def test_commonsense_materials(object_id, part, material):
    obj = make_object(object_id)
    assert {p.material for p in obj.parts if p.name == part} == {material}


def test_a_palette_finish_follows_the_colour():
    """Saucepan bodies are polished steel when grey, coated / enamelled otherwise."""
    seen = set()
    for seed in range(12):
        body = next(p for p in make_object("saucepan_01", seed=seed).parts if p.name == "body")
        steel = min(body.color) > 0.65
        assert body.material == ("metal" if steel else "glossy")
        seen.add(body.material)
    assert seen == {"metal", "glossy"}


def test_material_defaults_to_matte_and_rejects_unknown():
    assert PartSpec(name="x", shape="box", size=(0.01, 0.01, 0.01)).material == "matte"
    with pytest.raises(ValueError):
        PartSpec(name="x", shape="box", size=(0.01, 0.01, 0.01), material="chrome")
