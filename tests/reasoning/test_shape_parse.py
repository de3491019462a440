"""The shape rules that name the parts of an object the offline knowledge does not know.

The graphs are layouts of primitives made for these tests (no benchmark object): each test
states the shape rule it checks, and a rotated copy of every layout must get the same names.
"""
from __future__ import annotations

import math

import pytest
import support.graph_factory as gf

from shapegrasp.reasoning.graph_text import parse_graph_text, render_graph_text
from shapegrasp.reasoning.offline.geometry import analyse
from shapegrasp.reasoning.offline.shape_parse import parse_shapes


def _names(graph) -> tuple[dict[str, str], list[str]]:
    nodes, edges = parse_graph_text(render_graph_text(graph))
    geoms, _ = analyse(nodes, edges)
    return parse_shapes(geoms)


def _layout(parts, touching, turn_deg: float = 0.0):
    """``parts``: (id, shape, centre_cm, length_cm, width_cm, angle_deg, colour), turned about (20, 20)."""
    t = math.radians(turn_deg)
    nodes = []
    for pid, shape, (x, y), length, width, angle, colour in parts:
        dx, dy = x - 20, y - 20
        centre = (20 + dx * math.cos(t) - dy * math.sin(t), 20 + dx * math.sin(t) + dy * math.cos(t))
        nodes.append(gf.part(pid, shape, centre, length, width, angle + turn_deg, colour))
    return gf.graph(nodes, touching)


TURNS = [0.0, 37.0, 90.0, 151.0]


@pytest.mark.parametrize("turn", TURNS)
def test_a_wider_part_across_the_end_of_a_long_part_is_its_head(turn):
    g = _layout([("a", "rectangle", (12, 20), 20, 2.5, 0, "olive"),
                 ("b", "rectangle", (23, 20), 3, 9, 0, "gray")], [("a", "b", 2.5)], turn)
    labels, why = _names(g)
    assert labels == {"a": "handle", "b": "head"}
    assert any(w.startswith("b: wider than the long part") for w in why)


@pytest.mark.parametrize("turn", TURNS)
def test_a_long_thin_part_in_line_is_a_shaft_and_the_thick_part_its_handle(turn):
    g = _layout([("a", "rectangle", (14, 20), 10, 3.5, 0, "red"),
                 ("b", "rectangle", (25, 20), 12, 0.8, 0, "silver")], [("a", "b", 0.8)], turn)
    assert _names(g)[0] == {"a": "handle", "b": "shaft"}


@pytest.mark.parametrize("turn", TURNS)
def test_a_short_narrower_part_in_line_is_a_neck_with_a_cap_beyond(turn):
    g = _layout([("a", "rectangle", (15, 20), 18, 8, 0, "green"),
                 ("b", "rectangle", (27, 20), 6, 3, 0, "green"),
                 ("c", "rectangle", (31, 20), 2, 3.2, 0, "black")], [("a", "b", 3), ("b", "c", 3)], turn)
    assert _names(g)[0] == {"a": "body", "b": "neck", "c": "cap"}


@pytest.mark.parametrize("turn", TURNS)
def test_a_short_end_piece_as_wide_as_the_body_is_a_cap_by_its_colour_else_the_body(turn):
    parts = [("a", "rectangle", (17, 20), 14, 2, 0, "white"), ("b", "rectangle", (26, 20), 4, 2, 0, "blue")]
    assert _names(_layout(parts, [("a", "b", 2)], turn))[0] == {"a": "body", "b": "cap"}
    same = [parts[0], ("b", "rectangle", (26, 20), 4, 2, 0, "white")]
    assert _names(_layout(same, [("a", "b", 2)], turn))[0] == {"a": "body", "b": "body"}


@pytest.mark.parametrize("turn", TURNS)
def test_parts_on_top_a_lid_a_knob_and_a_bar_over_the_top(turn):
    g = _layout([("a", "circle", (20, 20), 16, 16, 0, "silver"),
                 ("b", "circle", (20, 20), 8, 8, 0, "gray"),
                 ("c", "circle", (20, 20), 1.5, 1.5, 0, "black")], [("a", "b", 25), ("b", "c", 4.7)], turn)
    assert _names(g)[0] == {"a": "body", "b": "lid", "c": "knob"}
    bar = _layout([("a", "circle", (20, 20), 16, 16, 0, "silver"),
                   ("b", "rectangle", (20, 20), 12, 2, 0, "black")], [("a", "b", 12)], turn)
    assert _names(bar)[0] == {"a": "body", "b": "handle"}


@pytest.mark.parametrize("turn", TURNS)
def test_parts_fixed_at_one_end_a_handle_and_the_tapering_spout_opposite(turn):
    g = _layout([("a", "circle", (20, 20), 12, 12, 0, "white"),
                 ("b", "rectangle", (29, 20), 7, 2.5, 0, "white"),
                 ("c", "triangle", (11, 20), 6, 2, 180, "white")], [("a", "b", 2.5), ("a", "c", 2)], turn)
    assert _names(g)[0] == {"a": "body", "b": "handle", "c": "spout"}
    two = _layout([("a", "circle", (20, 20), 12, 12, 0, "white"),
                   ("b", "rectangle", (28.5, 20), 5, 2, 0, "white"),
                   ("c", "rectangle", (11.5, 20), 5, 2, 0, "white")], [("a", "b", 2), ("a", "c", 2)], turn)
    assert _names(two)[0] == {"a": "body", "b": "handle", "c": "handle"}


def test_a_part_lying_along_the_body_is_not_a_handle_fixed_at_one_end():
    g = _layout([("a", "circle", (20, 20), 12, 12, 0, "white"),
                 ("b", "rectangle", (27, 20), 8, 2, 75, "white")], [("a", "b", 8)])
    assert "b" not in _names(g)[0]  # tangent to the body: no rule names it


@pytest.mark.parametrize("turn", TURNS)
def test_two_long_parts_side_by_side_are_a_pair_of_handles(turn):
    g = _layout([("a", "rectangle", (20, 18.8), 16, 2.2, -3, "red"),
                 ("b", "rectangle", (20, 21.2), 15, 2.2, 3, "red")], [("a", "b", 10)], turn)
    assert _names(g)[0] == {"a": "handle", "b": "handle"}


def test_unknown_object_uses_the_shape_rules_and_the_part_the_task_names(offline):
    lidded = _layout([("a", "circle", (20, 20), 16, 16, 0, "silver"),
                      ("b", "circle", (20, 20), 8, 8, 0, "gray"),
                      ("c", "circle", (20, 20), 1.5, 1.5, 0, "black"),
                      ("d", "rectangle", (31, 20), 7, 2.5, 0, "black")],
                     [("a", "b", 25), ("b", "c", 4.7), ("a", "d", 2.5)])
    opened, t = offline("zorblax", "take the lid off", lidded)
    assert opened.labels == {"a": "body", "b": "lid", "c": "knob", "d": "handle"}
    assert opened.top_id == "c"  # a cover taken off by its knob
    assert "rule: c: a small part on top of b -> knob" in t["messages"][2]["content"]
    carried, _ = offline("zorblax", "carry it by the handle", lidded)
    assert carried.top_id == "d"
    # a lid the task names, where no node lies on top: seen from above, the round body is the lid
    pot = gf.graph([gf.part("a", "circle", (20, 20), 14, 14, 0, "gray"),
                    gf.part("b", "rectangle", (31, 20), 8, 2.5, 0, "black")], [("a", "b", 2.5)])
    lidded_pot, t = offline("zorblax", "lift the lid off", pot)
    assert lidded_pot.labels == {"a": "lid", "b": "handle"} and lidded_pot.top_id == "a"
    assert "a: the task names a lid; seen from above it covers the round body -> lid" in t["messages"][2]["content"]
    plain, _ = offline("zorblax", "carry it to the sink", pot)
    assert plain.labels == {"a": "body", "b": "handle"} and plain.top_id == "b"
    # opened without naming the cover: no node looks like one, so the round top is taken off
    uncovered, _ = offline("zorblax", "uncover it", pot)
    assert uncovered.labels == {"a": "body", "b": "handle"} and uncovered.top_id == "a"
