"""Benchmark variants: which pipeline configurations a suite runs, and on which items.

A variant is a name, the overrides that make it (appended after the user's own
``--override``s) and optionally the items it is limited to. ``--suite paper`` runs every
variant the report's tables and the threshold figure need.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from shapegrasp.sim.object_spec import TaskSpec

# Items of the threshold figure: a geometrically complex and a simple object (paper Fig. 6).
THRESHOLD_OBJECTS = ("sunglasses_01", "screwdriver_01")
THRESHOLD_GAMMAS = tuple(round(0.01 + 0.02 * i, 3) for i in range(17)) + (0.35,)

# Reasoner switches of the ablations (paper Table III) and the "no object name" variant.
PART_ID_OFF = "reasoner.part_identification=false"
TASK_REASONING_OFF = "reasoner.task_reasoning=false"
NO_OBJECT_NAME = "reasoner.use_object_name=false"

# Which LLM backends the paper's Table II compares, and what each needs to run.
BACKENDS = {
    "offline": "the built-in rule-based offline reasoner (no LLM)",
    "gpt4": "OPENAI_API_KEY (llm=gpt4)",
    "starling": "a served Starling-LM-7B, OpenAI-compatible (llm=starling llm.api_base=...)",
}


@dataclass
class Variant:
    """One pipeline configuration of a benchmark run."""

    name: str
    overrides: list[str] = field(default_factory=list)
    object_ids: tuple[str, ...] | None = None  # limit to these objects' first task each
    table: str = ""  # which report part it feeds: main, table1, table2, table3, threshold

    def select(self, items: list[tuple[int, TaskSpec]]) -> list[tuple[int, TaskSpec]]:
        if self.object_ids is None:
            return items
        out, seen = [], set()
        for idx, t in items:
            if t.object_id in self.object_ids and t.object_id not in seen:
                seen.add(t.object_id)
                out.append((idx, t))
        return out


def fixed_gamma_overrides(decomp: str, gamma: float) -> list[str]:
    """Decompose with one fixed threshold (no search): the threshold figure's setting."""
    slot = "decomposer_2d" if decomp == "2d" else "decomposer_3d"
    return [f"decomp={decomp}", f"{slot}.gamma_start={gamma}", f"{slot}.gamma_floor={gamma}"]


def threshold_variants() -> list[Variant]:
    return [Variant(f"gamma_{d}_{g:.3f}", fixed_gamma_overrides(d, g), THRESHOLD_OBJECTS,
                    "threshold")
            for d in ("2d", "3d") for g in THRESHOLD_GAMMAS]


def table1_variants() -> list[Variant]:
    return [Variant("2d_only", ["decomp=2d"], table="table1"),
            Variant("3d_only", ["decomp=3d"], table="table1"),
            Variant("heuristic_no_obj", [NO_OBJECT_NAME], table="table1")]


def table3_variants() -> list[Variant]:
    return [Variant("ablation_neither", [PART_ID_OFF, TASK_REASONING_OFF], table="table3"),
            Variant("ablation_task_only", [PART_ID_OFF], table="table3"),
            Variant("ablation_part_id_only", [TASK_REASONING_OFF], table="table3")]


def backend_variants(backends: list[str]) -> list[Variant]:
    return [Variant(f"backend_{b}", [f"llm={b}"], table="table2") for b in backends]


SUITES = ("main", "paper", "variants", "ablation", "threshold", "backends")


def suite_variants(suite: str, backends: list[str] | None = None) -> list[Variant]:
    """The variants of a suite; ``main`` runs the configuration as given."""
    main = Variant("main", [], table="main")
    if suite == "main":
        return [main]
    if suite == "variants":
        return [main, *table1_variants()]
    if suite == "ablation":
        return [main, *table3_variants()]
    if suite == "threshold":
        return threshold_variants()
    if suite == "backends":
        return [main, *backend_variants(backends or [])]
    if suite == "paper":
        return [main, *table1_variants(), *table3_variants(), *backend_variants(backends or []),
                *threshold_variants()]
    raise ValueError(f"unknown suite {suite!r}: choose one of {', '.join(SUITES)}")
