"""The offline commonsense reasoner through the full four-stage chain."""
from __future__ import annotations

import support.graph_factory as gf
import pytest

from shapegrasp.reasoning.offline.knowledge import load_knowledge
from shapegrasp.reasoning.offline.conversation import parse_conversation
from shapegrasp.reasoning.graph_text import render_graph_text
from shapegrasp.plugin import robot_preset


def test_knife_by_the_handle_for_cutting_and_for_hand_over(offline):
    cut, t = offline("knife", "cut the bread", gf.knife())
    assert cut.labels == {"rect0": "handle", "rect1": "blade", "triangle2": "blade"}
    assert cut.top_id == "rect0"
    assert len(t["calls"]) == 4 and t["totals"]["repairs"] == 0
    handover, _ = offline("kitchen knife", "hand over the knife to a person", gf.knife())
    assert handover.labels["rect0"] == "handle"
    # the paper's hand-over convention: hold the handle, keep the blade away from the person
    assert handover.top_id == "rect0"
    assert handover.scores["rect1"] <= 1 and handover.scores["triangle2"] <= 1


def test_hammer_by_the_handle_for_hand_over_and_for_use(offline):
    hand, _ = offline("hammer", "hand over", gf.hammer())
    assert hand.labels == {"rect0": "head", "rect1": "handle"}
    assert hand.ranking == ["rect1", "rect0"]
    use, _ = offline("hammer", "hammer a nail", gf.hammer())
    assert use.ranking == ["rect1", "rect0"]


def test_mug_handle_to_drink_and_hot_body_for_hand_over(offline):
    drink, _ = offline("mug", "drink from it", gf.mug())
    assert drink.labels == {"ellipse0": "body", "rect1": "handle"} and drink.top_id == "rect1"
    hot, t = offline("mug", "hand over", gf.mug(["hot"]))
    assert hot.top_id == "ellipse0"
    task_prompt = t["messages"][5]["content"]
    assert "Object attributes: hot" in task_prompt
    assert "is hot" in t["messages"][6]["content"]  # the free-form task reasoning takes it up
    pick_hot, _ = offline("mug", "pick up", gf.mug(), attributes=["hot"])
    assert pick_hot.top_id == "rect1"  # hot body: lift it by the handle


def test_wine_bottle_switches_to_the_neck_when_the_body_is_too_wide(offline):
    fits, _ = offline("wine bottle", "pick up", gf.wine_bottle(body_width_cm=7.0),
                      robot=robot_preset().model_copy(update={"tell_llm_gripper_width": True}))
    assert fits.labels == {"rect0": "body", "rect1": "neck", "rect2": "cap"}
    assert fits.top_id == "rect0"
    wide, t = offline("wine bottle", "pick up", gf.wine_bottle(body_width_cm=10.0),
                      robot=robot_preset().model_copy(update={"tell_llm_gripper_width": True}))
    assert wide.top_id == "rect1" and wide.labels["rect1"] == "neck"
    prompt = t["messages"][5]["content"]
    assert "Gripper maximum opening width: 8.5 cm" in prompt
    assert "width 10.0 cm" in t["messages"][1]["content"]  # per-node widths enter the graph text
    assert any("8.5 cm" in n for n in wide.notes) and wide.ablations["gripper_width_in_prompt"]
    untold, t2 = offline("wine bottle", "pick up", gf.wine_bottle(body_width_cm=10.0))
    assert untold.top_id == "rect0"  # the paper's default: the body
    assert "width 10.0 cm" not in t2["messages"][1]["content"]


def test_unknown_object_falls_back_to_geometry_and_says_so(offline):
    from shapegrasp.reasoning.offline.knowledge import load_knowledge

    result, t = offline("zorblax", "pick up", gf.hammer())
    assert "geometry only" in t["messages"][2]["content"]
    generic = {p.name for p in load_knowledge().generic_parts}
    assert set(result.labels.values()) <= generic
    # the shape rules: a wider part across the end of the long part is its head, the long part its handle
    assert result.labels == {"rect0": "head", "rect1": "handle"}
    assert "rule: rect0: wider than the long part it ends" in t["messages"][2]["content"]
    assert result.top_id == "rect1"


def test_withheld_name_never_reaches_the_messages(offline):
    result, t = offline("hammer", "hand over the hammer", gf.hammer(), use_object_name=False)
    sent = " ".join(m["content"] for m in t["messages"] if m["role"] != "assistant")
    assert "hammer" not in sent.lower() and "hand over the object" in sent
    assert result.ablations["use_object_name"] is False
    assert "geometry only" in t["messages"][2]["content"]  # no name: the parts come from the shape rules
    assert result.labels == {"rect0": "head", "rect1": "handle"}


@pytest.mark.parametrize("part_id,task_r,stages", [
    (True, True, ["part_reasoning", "part_labels", "task_reasoning", "task_scores"]),
    (True, False, ["part_reasoning", "part_labels", "task_scores"]),
    (False, True, ["task_reasoning", "task_scores"]),
    (False, False, ["task_scores"]),
])
def test_ablations_change_the_conversation(offline, part_id, task_r, stages):
    result, t = offline("hammer", "hand over", gf.hammer(), part_identification=part_id,
                        task_reasoning=task_r)
    assert [c["stage"] for c in t["calls"]] == stages
    first_user = t["messages"][1]["content"]
    assert "- rect0: rectangle" in first_user and "Task: hand over" in first_user
    if not part_id:
        assert result.labels == {"rect0": "", "rect1": ""}
        assert any("labels are empty" in n for n in result.notes)
    if not task_r:
        assert "robot hand" in t["messages"][-2]["content"]  # the framing moves into the score prompt
    assert result.ablations == {"part_identification": part_id, "task_reasoning": task_r,
                                "use_object_name": True, "gripper_width_in_prompt": False}
    assert result.top_id == "rect1"


def test_score_range_is_the_prompts(offline):
    result, t = offline("hammer", "hand over", gf.hammer(), score_min=1, score_max=5)
    assert "from 1" in t["messages"][-2]["content"] and "to 5" in t["messages"][-2]["content"]
    assert all(1 <= s <= 5 for s in result.scores.values()) and result.top_id == "rect1"


def test_parser_reads_the_graph_text_back():
    g = gf.wine_bottle(9.0)
    text = render_graph_text(g, include_width=True)
    facts = parse_conversation([{"role": "user", "content": f"Object: wine bottle\nTask: pour\n\n{text}"}])
    assert [n.id for n in facts.nodes] == g.node_ids
    assert facts.nodes[0].width_cm == 9.0 and facts.nodes[1].length_cm == 8.0
    assert facts.nodes[0].area_cm2 == 180.0 and facts.nodes[2].color == "maroon"
    assert {(a, b) for a, b, _ in facts.edges} == {("rect0", "rect1"), ("rect1", "rect2")}
    assert facts.object_name == "wine bottle" and facts.task == "pour"


def test_knowledge_covers_the_benchmark_categories():
    kb = load_knowledge()
    for name in ["mug", "teacup", "hammer", "screwdriver", "soldering iron", "wire cutter", "sunglasses",
                 "knife", "spatula", "wine bottle", "saucepan", "flower", "measuring tape", "corkscrew",
                 "light bulb", "USB dongle"]:
        cat = kb.category(name)
        assert cat is not None, name
        assert len(cat.parts) >= 2 and cat.tasks, name
    assert kb.category("a red claw hammer").name == "hammer"
    assert kb.task_type("hand over the knife", None)[0] == "handover"
    assert kb.task_type("open the lid", kb.category("saucepan"))[0] == "lid"
    assert kb.task_type("screw it in", kb.category("light bulb"))[0] == "install"
