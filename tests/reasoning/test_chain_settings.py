"""The reasoning chain's settings belong to the chain: the four_stage reasoner's Params extend
them with only its own fields, and the chain's budgets and checks come from them."""
from __future__ import annotations

import typing

import pytest
from pydantic import ValidationError

from shapegrasp.reasoning.chain import ChainSettings, ReasoningChain, token_budget
from shapegrasp.registry import registry


def test_the_reasoner_params_extend_the_chain_settings_without_restating_them():
    params = registry("reasoner").get("four_stage").Params
    assert issubclass(params, ChainSettings)
    assert set(params.__dict__.get("__annotations__", {})) & set(ChainSettings.model_fields) == set()
    assert set(params.model_fields) - set(ChainSettings.model_fields) == {
        "tell_gripper_width", "include_width", "prompts_dir"}
    assert typing.get_type_hints(ReasoningChain.__init__)["p"] is ChainSettings
    assert typing.get_type_hints(token_budget)["p"] is ChainSettings


def test_token_budgets_come_from_the_settings():
    s = ChainSettings(free_form_tokens=10, free_form_tokens_per_node=5, structured_tokens=7,
                      structured_tokens_per_node=3)
    assert (token_budget(s, 2, structured=False), token_budget(s, 2, structured=True)) == (20, 13)
    d = ChainSettings()
    assert token_budget(d, 3, structured=False) == 120 + 50 * 3 and token_budget(d, 3, structured=True) == 24 + 20 * 3


def test_the_settings_are_validated_and_frozen():
    with pytest.raises(ValidationError, match="must exceed score_min"):
        ChainSettings(score_min=5, score_max=5)
    with pytest.raises(ValidationError, match="max_repairs"):
        ChainSettings(max_repairs=-1)
    with pytest.raises(ValidationError, match="frozen"):
        ChainSettings().task_reasoning = False
    with pytest.raises(ValidationError, match="must exceed score_min"):  # the plugin's Params keep the check
        registry("reasoner").get("four_stage").Params(score_min=3, score_max=1)
