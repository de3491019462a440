"""The offline reasoner reads what a task's wording says about the grasp (intent.py).

Phrasings here are written for the test, in the patterns the reader must handle, on made-up
and everyday objects: none is a benchmark item's.
"""
from __future__ import annotations

import pytest
from support.graph_factory import graph, part

from shapegrasp.reasoning.task_reading import TaskReader, normalise
from shapegrasp.reasoning.offline.knowledge import load_knowledge


@pytest.fixture(scope="module")
def read():
    from shapegrasp.reasoning.task_reading import PartVocabulary

    kb = load_knowledge()
    return TaskReader(PartVocabulary(kb.part_terms), kb.language, kb.task_types).read


@pytest.mark.parametrize("task,robot", [
    ("carry the kettle by its handle", ["handle"]),
    ("lift the tray holding the rim", ["rim"]),
    ("grab the vase round its middle", ["body"]),
    ("pick the torch up by the lamp end", ["head"]),
    ("hold the cutter by its metal head, not the handle", ["head"]),
])
def test_the_part_the_robot_is_told_to_hold(read, task, robot):
    it = read(task)
    assert it.robot_parts == robot and not it.receiver_parts


@pytest.mark.parametrize("task,given", [
    ("pass me the ladle so that I can take it by the handle", ["handle"]),
    ("hand him the saw handle first", ["handle"]),
    ("give her the brush with the grip pointing at her", ["handle"]),
    ("could you pass the kettle over? I'll hold it by the handle", ["handle"]),
    ("hand the jug over and leave the handle free", ["handle"]),
])
def test_the_part_a_receiver_takes_in_a_hand_over(read, task, given):
    it = read(task)
    assert it.kind == "handover" and it.receiver_parts == given and not it.robot_parts


def test_a_receiver_who_uses_the_object_at_once(read):
    it = read("give me the watering can so I can water the plants")
    assert it.kind == "handover" and it.receiver_uses and not it.receiver_parts


@pytest.mark.parametrize("task,kind,opens", [
    ("take the lid off the kettle", "open", ["lid"]),
    ("lift the heavy cover off the tin", "open", ["lid"]),
    ("uncap the glue stick", "open", ["cap"]),
    ("hold the tin steady while I open it", "steady", ["lid"]),
])
def test_covers_and_holding_steady(read, task, kind, opens):
    it = read(task)
    assert it.kind == kind and it.opens == opens


@pytest.mark.parametrize("task,hot", [("bring me the steaming cocoa", True), ("pass the soup, it just came off "
                                                                           "the stove", True),
                                      ("bring me the cold lemonade", False)])
def test_heat_in_the_wording(read, task, hot):
    assert read(task).hot is hot


def test_keep_off_and_clause_breaks(read):
    it = read("pick it up by the rod, not the handle")
    assert it.robot_parts == ["shaft"] and it.avoid_parts == ["handle"]
    assert normalise("Hand me the cup, please.") == "hand me the cup , please"


def test_language_decides_over_the_hand_over_convention(offline):
    """A hand-over normally gives the robot the handle; told the receiver takes it, the robot
    holds the body; told the drink is hot, the body too."""
    mug = graph([part("ellipse0", "ellipse", (20, 20), 8.0, 8.0, 0, "white"),
                 part("rect1", "rectangle", (26, 20), 3.0, 1.2, 0, "white")], [("ellipse0", "rect1", 2.0)])
    plain, _ = offline("mug", "hand me the mug", mug)
    receiver, _ = offline("mug", "pass the mug so that I can take it by the handle", mug)
    hot, _ = offline("mug", "give me the mug, the tea is steaming", mug)
    assert plain.top_id == "rect1" and receiver.top_id == "ellipse0" and hot.top_id == "ellipse0"
    assert receiver.scores["rect1"] == 0.0


def test_an_unknown_object_named_parts_are_looked_for(offline):
    """An object the knowledge does not have: the part the task names is expected among the nodes."""
    g = graph([part("ellipse0", "ellipse", (20, 20), 9.0, 8.0, 0, "silver"),
               part("circle1", "circle", (20, 20), 1.8, 1.8, 0, "black"),
               part("rect2", "rectangle", (28, 20), 5.0, 1.5, 0, "black")],
              [("ellipse0", "circle1", 5.0), ("ellipse0", "rect2", 1.5)])
    res, _ = offline("samovar", "lift the samovar by its knob", g)
    assert res.labels["circle1"] == "knob" and res.top_id == "circle1"
    res, _ = offline("samovar", "carry the samovar to the table", g)
    assert res.top_id == "rect2"  # a narrow part fixed to the body: the handle


# ---- the task reader's grammar: phrasings written for these tests (not benchmark items) ----

@pytest.mark.parametrize("task,given", [
    ("hand the trowel across so that my neighbour can grab it by the grip", ["handle"]),
    ("give the ladle to her; she'll take it by its handle", ["handle"]),
    ("pass the saw over so the person can hold the handle", ["handle"]),
])
def test_a_receiver_clause_names_the_receivers_part(read, task, given):
    it = read(task)
    assert it.kind == "handover" and it.receiver_parts == given and not it.robot_parts
    assert f"receiver takes: {given[0]}" in it.decisions


@pytest.mark.parametrize("task,avoid,robot", [
    ("carry the teapot without touching the lid", ["lid"], []),
    ("don't grab the trowel by its blade", ["blade"], []),
    ("keep your fingers off the hot body while you move the kettle", ["body"], []),
    ("lift the pan by anything but the handle", ["handle"], []),
    ("move the saw, never by the blade", ["blade"], []),
    ("grip the brush not by the handle but by the head", ["handle"], ["head"]),
])
def test_negation_and_exclusion_keep_parts_off(read, task, avoid, robot):
    it = read(task)
    assert it.avoid_parts == avoid and it.robot_parts == robot
    assert any(d.startswith(f"keep off: {avoid[0]}") for d in it.decisions)


@pytest.mark.parametrize("task,attrs", [
    ("bring over the scalding teapot", ["hot"]),
    ("careful, the chisel is razor sharp; pass it to me", ["sharp"]),
    ("move the fragile vase to the shelf", ["fragile"]),
    ("move the vase to the shelf", []),
])
def test_attributes_in_the_wording(read, task, attrs):
    it = read(task)
    assert it.attributes == attrs and it.hot is ("hot" in attrs)


@pytest.mark.parametrize("task,kind", [
    ("proffer the trowel to the gardener", "handover"),  # proffer: a sense of "offer"
    ("hoist the kettle", "pickup"),  # hoist: under "raise"
    ("decant the lemonade", "use"),  # decant: under "pour"
    ("scour the frying pan", "clean"),  # scour: a kind of "scrub"/"clean"
    ("stabilise the vase while I arrange the flowers", "steady"),
])
def test_verbs_no_list_names_find_their_intent_through_wordnet(read, task, kind):
    it = read(task)
    assert it.kind == kind
    assert it.verbs and (it.verbs[0].how == "seed" or it.verbs[0].how.startswith("WordNet:"))


def test_a_task_with_no_intent_is_not_placed(read):
    it = read("the teapot, the blue one")
    assert it.kind is None and not it.placed
    assert any(d.startswith("not placed:") for d in it.decisions)


def test_wordings_of_one_task_read_alike(read):
    """Five wordings of "give it, the receiver takes the handle": one reading."""
    wordings = ["hand over the ladle so they can take it by the handle",
                "could you give me the ladle? I'll take it by the handle",
                "pass the ladle handle first",
                "offer the ladle with the handle pointing towards me",
                "give me the ladle and leave the handle free for me"]
    readings = {(read(w).kind, tuple(read(w).receiver_parts)) for w in wordings}
    assert readings == {("handover", ("handle",))}


def test_the_decisions_reach_the_transcript_and_an_unplaced_task_the_result(offline):
    """The receiver takes the handle, so the robot holds the head: both written into the task
    reasoning of the transcript; a task with no intent is scored and says so in the result."""
    hammer = graph([part("rect0", "rectangle", (10, 20), 2.0, 6.0, 0, "gray"),
                    part("rect1", "rectangle", (26, 20), 24.0, 2.0, 0, "maroon")], [("rect0", "rect1", 2.0)])
    res, t = offline("hammer", "pass it over so that they can take it by the handle", hammer)
    assert res.top_id == "rect0"
    task_reasoning = next(c for c in t["calls"] if c["stage"] == "task_reasoning")["reply"]
    assert "receiver takes: handle -> robot holds: head (rect0)" in task_reasoning
    assert not any(n.lower().startswith("task not placed") for n in res.notes)
    res, _ = offline("hammer", "the red one, if you please", hammer)
    assert any(n.lower().startswith("task not placed:") for n in res.notes)


@pytest.mark.parametrize("task,kind", [
    ("the ladle goes back on its hook", "place"),  # the object as the subject, moved to a place
    ("the watering can needs filling", "use"),  # an auxiliary, then the verb
    ("the teapot is still steaming", None),  # says how it is, not what to do
])
def test_the_object_as_the_subject(read, task, kind):
    assert read(task).kind == kind


def test_a_particle_before_a_noun_phrase_is_a_preposition(read):
    it = read("set the trowel on the bench")
    assert it.verbs[0].verb == "set"
    assert read("pick the trowel up by its grip").verbs[0].verb == "pick up"
