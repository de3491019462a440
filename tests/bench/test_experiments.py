"""The report's Table I-III rows are Hydra experiment files that the benchmark reads."""
from __future__ import annotations

import pytest
from omegaconf import OmegaConf

from shapegrasp.api import CONF_DIR, compose_config
from shapegrasp.bench.suites import experiments, suite_variants

EQUIVALENT = {  # experiment -> the plain overrides it stands for
    "paper_2d_only": ["decomp=2d"],
    "paper_3d_only": ["decomp=3d"],
    "paper_heuristic": ["decomp=heuristic"],
    "paper_no_object_name": ["reasoner.use_object_name=false"],
    "paper_ablation_neither": ["reasoner.part_identification=false", "reasoner.task_reasoning=false"],
    "paper_ablation_task_only": ["reasoner.part_identification=false"],
    "paper_ablation_part_id_only": ["reasoner.task_reasoning=false"],
    "backend_gpt4": ["llm=gpt4"],
    "backend_starling": ["llm=starling"],
    "backend_offline": ["llm=offline"],
    "backend_local": ["llm=local"],
    "baseline_gpt4v": ["reasoner=vlm_marks", "llm=gpt4"],
}


@pytest.mark.parametrize("name", sorted(EQUIVALENT))
def test_an_experiment_composes_to_the_configuration_it_names(name):
    exp = OmegaConf.to_container(compose_config([f"+experiment={name}"]), resolve=False)
    plain = OmegaConf.to_container(compose_config(EQUIVALENT[name]), resolve=False)
    assert exp.pop("variant")["name"] == experiments()[name].name
    plain.pop("variant")
    assert exp == plain


def test_every_experiment_file_is_covered_and_the_suites_read_them():
    assert set(experiments()) == {p.stem for p in (CONF_DIR / "experiment").glob("*.yaml")} == set(EQUIVALENT)
    paper = {v.name: v for v in suite_variants("paper", ["gpt4"])}
    assert paper["2d_only"].overrides == ["+experiment=paper_2d_only"]
    assert paper["2d_only"].paper == {"part_selection": 0.86} and paper["2d_only"].table == "table1"
    assert {v.name for v in suite_variants("ablation")} == {"main", "ablation_neither", "ablation_task_only",
                                                           "ablation_part_id_only"}
    assert paper["backend_gpt4"].needs.startswith("OPENAI_API_KEY")
