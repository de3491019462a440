"""The paper suite is frozen: its 38 objects (seeds 0, 1, 2) and 49 tasks stay exactly as they were.

The values below are the first 16 hex digits of the SHA-256 of each object's spec per seed,
with every float rounded to 1e-6 (``frozen_values``), and the SHA-256 of the task list. A change
to a paper builder, to the shared primitives, to the palettes or to ``data/tasks.yaml`` larger
than a micrometre (or 1e-6 of a colour channel) makes them fail; the last bits of
trigonometry, which differ between CPUs and libm builds, do not. (They were first recorded as
hashes of the exact floats at commit c8066f1, which two flowers failed on other x86-64 CPUs;
re-derived from the same, unchanged builders, whose exact hashes still matched that record
for the other 36 objects on the machine that re-derived them.)
"""
from __future__ import annotations

import hashlib
import json

import pytest

from shapegrasp.objects import load_tasks, make_object, object_ids, task_id

PAPER_OBJECT_HASHES = {
    "mug_01": ("6c5bc54b6e486771", "37f99be084660d91", "065fbc7c5c86ca39"),
    "mug_02": ("012e0bcb198b3e4a", "5f40bc24600714c0", "ff820d265b77e931"),
    "mug_03": ("cae2fdbd01eebda1", "45690d991eb3762e", "26b315dd5a49c2c8"),
    "mug_04": ("625d218415f3315e", "173826da9d0deadc", "3eef27767b82c361"),
    "teacup_01": ("25eff4d5559acd61", "e707108498a4b0dd", "ef62686e49f99686"),
    "hammer_01": ("9b21c49565f79c7a", "2c3c437b122fe35d", "2399dccf0c357475"),
    "hammer_02": ("17ef75d553c261a7", "fd6840ed9ee218f9", "1149b076320af52b"),
    "hammer_03": ("7bb1c4fbc72759d4", "cb9b1bf74765959a", "4e9c10c74d7d3b72"),
    "screwdriver_01": ("be6516b309646d78", "9d940c2197d0e218", "02f079965590ee77"),
    "screwdriver_02": ("f54abcf9506af39d", "ea11f5b12eb88aed", "bd1126872002730a"),
    "screwdriver_03": ("c91e5d2b814c35da", "fbe78e9aceef4de0", "a07e5c882c21147a"),
    "screwdriver_04": ("2b5b66734611d07b", "5179622402347704", "edb3dbee832db83f"),
    "soldering_iron_01": ("d4dfa62a2794e63c", "dfba355eeae7880c", "fa4235a91a4ecb1a"),
    "soldering_iron_02": ("9c381112b59b678a", "bb89fbfecbc559be", "d14bbca90dfd53f2"),
    "wire_cutter_01": ("6b13cff38a10f622", "93c1496048fe7cd1", "325c473b3f5b3f76"),
    "wire_cutter_02": ("82dc8b73f489ca05", "d884eca40c5714f7", "9e077b17cf3eb357"),
    "sunglasses_01": ("89fd312c60dbae1b", "160aa0342462806a", "466a1a9ad1183212"),
    "sunglasses_02": ("85e48e11f4860d37", "c00adb951b63c806", "e0c0ebcfb22f09f2"),
    "sunglasses_03": ("33c0b97a87e08a9a", "f289292640040035", "967d09a468ed6170"),
    "sunglasses_04": ("ad6019bb674f5c11", "46024eb3df5c9ac7", "2c9676c6fc2bacca"),
    "knife_01": ("762fd1e7781ab365", "8e32ec5b5fa4b818", "713b511c667e61cf"),
    "knife_02": ("5e72f031b0e615cf", "556cec613639b72f", "83536e98f09375f3"),
    "knife_03": ("5088fb86d5151ef5", "473c527fcda52cdf", "cece594ce766d1a8"),
    "knife_04": ("d24d9b95512495c2", "ff08014bb37185c7", "433cb792d74f7106"),
    "spatula_01": ("a06180b0a11ca4d1", "efd207f418ea707a", "1a1ecf6a45073d48"),
    "spatula_02": ("bcfcb337c1e087f7", "71400639e1b31624", "3a92f688216b0d0d"),
    "spatula_03": ("c145662027583bc8", "df05e59e4cd39b32", "8ccb5296318b60ea"),
    "wine_bottle_01": ("6bc1f5f8df906365", "a1c769f7b8dd0ff2", "1f7721fa8fd5b1dd"),
    "wine_bottle_02": ("13b9095314737e15", "1d60bf6531a0f077", "f46325c9e06fcd8c"),
    "wine_bottle_03": ("1fe7284a39534647", "4824a05c6d7807df", "385e661eb27e37f8"),
    "saucepan_01": ("69fb48ab089660e9", "b986ce263592f726", "03573964c89af980"),
    "saucepan_02": ("ef33926cc290086c", "a106a809153842de", "20f5b8f6e0b617e4"),
    "saucepan_03": ("a431c6b94291c8b3", "1b26f0ffa5e53bd7", "35fa4451c4a7acf2"),
    "flower_01": ("6beefe16a44bfc30", "86eed26bc1451d25", "4d9c559d4a81ea2c"),
    "flower_02": ("ea714c7544a45e00", "9e7f1325308ca1da", "9038d257b869d5a4"),
    "flower_03": ("2644d4bc8c0e4cfd", "0d594983eae1eb03", "b791e25bdcc9df7a"),
    "light_bulb_01": ("60d97dd49d801937", "e8df86050de66f8e", "579cbbe7f296005f"),
    "light_bulb_02": ("1ffdc1ed408b87eb", "5948b0a5e5809c53", "40551ce12eee2fa8"),
}
PAPER_TASKS_SHA256 = "5950735cad342d153dc6341fc9023a4c53d279f13b25596e0eef00ce2ec78035"


def test_the_paper_catalog_lists_the_same_objects_in_the_same_order():
    assert object_ids() == list(PAPER_OBJECT_HASHES)


def frozen_values(value):
    """The spec's values as compared: floats rounded to 1e-6 (``-0.0`` as ``0.0``)."""
    if isinstance(value, float):
        return round(value, 6) + 0.0
    if isinstance(value, dict):
        return {k: frozen_values(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [frozen_values(v) for v in value]
    return value


def spec_digest(object_id: str, seed: int) -> str:
    values = frozen_values(make_object(object_id, seed=seed).model_dump())
    return hashlib.sha256(json.dumps(values, sort_keys=True).encode()).hexdigest()[:16]


@pytest.mark.parametrize("object_id", list(PAPER_OBJECT_HASHES))
def test_paper_objects_are_unchanged(object_id):
    assert tuple(spec_digest(object_id, s) for s in (0, 1, 2)) == PAPER_OBJECT_HASHES[object_id]


def test_the_digest_ignores_last_bit_noise_but_not_a_real_change():
    assert frozen_values({"a": [0.1 + 0.2, 3.469446951953614e-18, -1e-18]}) == {"a": [0.3, 0.0, 0.0]}
    assert frozen_values(0.3000004) != frozen_values(0.3000016)


def test_paper_tasks_are_unchanged_and_in_order():
    tasks = load_tasks()
    assert len(tasks) == 49
    digest = hashlib.sha256(json.dumps([t.model_dump() for t in tasks]).encode()).hexdigest()
    assert digest == PAPER_TASKS_SHA256
    assert task_id(0, tasks[0]) == "00_mug_01_hand_over"
    assert task_id(48, tasks[48]) == "48_light_bulb_01_unscrew_from_a_socket"
