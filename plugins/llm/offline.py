"""A deterministic commonsense reasoner that speaks the four-stage protocol with no network.

It reads the same messages a real model would get (object, task, graph text, gripper
width, attributes, which step is asked) and answers with free-form text or the JSON the
chain validates, so the chain runs exactly as with a real model. Its knowledge of object
categories, their parts and tasks is the data file ``shapegrasp/reasoning/knowledge.yaml``.
"""
from __future__ import annotations

import time
from typing import Any

from pydantic import Field

from shapegrasp.errors import StageError
from shapegrasp.llm import LLMBackend, LLMReply
from shapegrasp.reasoning.knowledge import load_knowledge
from shapegrasp.reasoning.offline_reasoner import analyse_conversation, rescale
from shapegrasp.reasoning.offline_text import part_text, task_text
from shapegrasp.reasoning.prompt_parse import dumps_compact, parse_conversation, schema_kind
from shapegrasp.registry import register
from shapegrasp.stage import Params


@register("offline")
class OfflineLLM(LLMBackend):
    """Commonsense part and task reasoning from a knowledge file plus the graph's geometry."""

    class Params(Params):
        knowledge_file: str | None = Field(None, description="YAML of categories, parts and tasks; "
                                           "null: the built-in shapegrasp/reasoning/knowledge.yaml")
        cache: bool = Field(False, description="unused: offline replies are instant and deterministic")

    @property
    def model_name(self) -> str:
        return "offline"

    def complete(self, messages: list[dict[str, str]], *,
                 response_schema: dict[str, Any] | None = None) -> LLMReply:
        t0 = time.perf_counter()
        facts = parse_conversation(messages)
        if not facts.nodes:
            raise StageError("the offline reasoner found no graph node lines ('- <id>: <shape>, ...') in "
                             "the prompt; a custom prompt template must keep $graph_text")
        kind = schema_kind(response_schema) or _step_kind(facts.step)
        analysis = analyse_conversation(facts, load_knowledge(self.params.knowledge_file))
        ids = list((response_schema or {}).get("properties") or {}) or [n.id for n in facts.nodes]
        if kind == "labels":
            text = dumps_compact({i: analysis.labels.get(i) or "part" for i in ids})
        elif kind == "scores":
            lo, hi = facts.score_range
            scores = rescale(analysis, lo, hi)
            text = dumps_compact({i: scores.get(i, lo) for i in ids})
        elif facts.step == "task reasoning" or (facts.step is None and _mentions_task(messages)):
            text = task_text(analysis)
        else:
            text = part_text(analysis)
        return LLMReply(text=text, model="offline", latency_s=time.perf_counter() - t0,
                        prompt_tokens=None, completion_tokens=None, attempts=1, cached=False)


def _step_kind(step: str | None) -> str | None:
    return {"part labels": "labels", "task scores": "scores"}.get(step or "")


def _mentions_task(messages: list[dict[str, str]]) -> bool:
    last = next((m.get("content", "") for m in reversed(messages) if m.get("role") == "user"), "")
    low = last.lower()
    return any(w in low for w in ("suitab", "robot hand", "task reasoning", "safely"))
