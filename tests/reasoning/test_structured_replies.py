"""JSON extraction and the per-graph schema of the structured replies."""
from __future__ import annotations

import pytest

from shapegrasp.reasoning.structured import NodeSchema, ReplyError, extract_json_object

IDS = ["rect0", "ellipse1", "triangle2"]


@pytest.mark.parametrize("reply", [
    '{"a": 1}',
    'Sure, here it is:\n```json\n{"a": 1}\n```\nHope that helps.',
    '```\n{"a": 1}\n```',
    'The answer is {"a": 1} as requested.',
    'Reasoning {not json} then {"a": 1}',
    '{"a": 1, "note": "braces } inside { strings"}',
])
def test_json_is_found_in_prose_and_fences(reply):
    assert extract_json_object(reply)["a"] == 1


@pytest.mark.parametrize("reply", ["no json here", "[1, 2, 3]", '{"a": 1', ""])
def test_replies_without_an_object_are_rejected(reply):
    with pytest.raises(ReplyError, match="no JSON object"):
        extract_json_object(reply)


def test_labels_schema_accepts_exactly_the_graphs_nodes():
    schema = NodeSchema("labels", IDS)
    assert schema.parse('{"rect0": " handle ", "ellipse1": "head", "triangle2": "tip"}') == {
        "rect0": "handle", "ellipse1": "head", "triangle2": "tip"}
    js = schema.json_schema()
    assert js["required"] == IDS and js["additionalProperties"] is False
    with pytest.raises(ReplyError) as err:
        schema.parse('{"rect0": "handle", "ellipse1": "", "rect9": "x"}')
    msg = str(err.value)
    assert "unknown node id(s) 'rect9'" in msg and "missing node id(s) 'triangle2'" in msg
    assert "label of 'ellipse1' is empty" in msg and "rect0, ellipse1, triangle2" in msg
    with pytest.raises(ReplyError, match="more than once"):
        schema.parse('{"rect0": "a", "rect0": "b", "ellipse1": "c", "triangle2": "d"}')


def test_scores_schema_checks_type_and_range():
    schema = NodeSchema("scores", IDS, lo=0, hi=10)
    assert schema.parse('{"scores": {"rect0": 0, "ellipse1": 10, "triangle2": 7.5}}') == {
        "rect0": 0.0, "ellipse1": 10.0, "triangle2": 7.5}
    with pytest.raises(ReplyError) as err:
        schema.parse('{"rect0": 10.5, "ellipse1": "7", "triangle2": true}')
    msg = str(err.value)
    assert "score of 'rect0' is 10.5, outside the range 0 to 10" in msg
    assert "score of 'ellipse1' must be a number" in msg and "score of 'triangle2' must be a number" in msg
    assert schema.json_schema()["properties"]["rect0"]["minimum"] == 0
