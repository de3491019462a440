"""The four-prompt reasoning chain of the paper (Fig. 4), in one conversation.

1. free-form: which semantic part is each node (given the object name and the graph)
2. structured: one part name per node
3. free-form: as a robot hand doing the task safely, how suitable is each part
4. structured: one task score per node

Ablations skip stages 1-2 (part identification) and/or 3 (task reasoning), or withhold the
object name. Structured replies are sent with their schema (constrained decoding where the
server supports it) and validated against it; an invalid reply is re-asked in the same
conversation with the validation error, at most ``max_repairs`` times. Every reply has a
token budget sized from the graph (:func:`token_budget`).
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from pydantic import ConfigDict, Field, model_validator

from ..errors import StageError
from ..llm.backend import LLMBackend, LLMReply, redact
from ..llm.transcript import Transcript
from ..plugin import Params
from .prompts import PromptSet
from .structured import NodeSchema, ReplyError


class ChainSettings(Params):
    """The chain's ablation switches, score range, repairs and token budgets (the base of the
    ``four_stage`` reasoner plugin's ``Params``)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    part_identification: bool = Field(True, description="stages 1-2: name the part each node is")
    task_reasoning: bool = Field(True, description="stage 3: free-form task reasoning before scoring")
    use_object_name: bool = Field(True, description="give the object's name (false: 'an object')")
    score_min: float = Field(0.0, description="lowest task score the LLM may give")
    score_max: float = Field(10.0, description="highest task score the LLM may give")
    max_repairs: int = Field(2, ge=0, description="re-asks after an invalid structured reply")
    free_form_tokens: int = Field(120, ge=1, description="token budget of a free-form reply: this "
                                  "many plus free_form_tokens_per_node for each node")
    free_form_tokens_per_node: int = Field(50, ge=0, description="free-form budget per graph node")
    structured_tokens: int = Field(24, ge=1, description="token budget of a structured (JSON) reply: "
                                   "this many plus structured_tokens_per_node for each node")
    structured_tokens_per_node: int = Field(20, ge=0, description="structured budget per graph node")

    @model_validator(mode="after")
    def _range(self) -> "ChainSettings":
        if self.score_max <= self.score_min:
            raise ValueError(f"score_max ({self.score_max}) must exceed score_min ({self.score_min})")
        return self


@dataclass
class ChainResult:
    """Validated structured replies and the free-form reasoning behind them."""

    labels: dict[str, str] | None
    scores: dict[str, float]
    part_reasoning: str | None = None
    task_reasoning: str | None = None
    repairs: int = 0
    calls: int = 0


def token_budget(p: ChainSettings, n_nodes: int, *, structured: bool) -> int:
    """The token limit of one reply: a base plus a share per node."""
    if structured:
        return int(p.structured_tokens + p.structured_tokens_per_node * n_nodes)
    return int(p.free_form_tokens + p.free_form_tokens_per_node * n_nodes)


def _clean_name(name: str) -> str:
    name = " ".join(name.split())
    return re.sub(r"^(a|an|the)\s+", "", name, flags=re.IGNORECASE)


def withhold_name(task: str, object_name: str) -> str:
    """The task with the object's name replaced by "object" (for the no-name ablation)."""
    name = _clean_name(object_name)
    if not name:
        return task
    return re.sub(rf"\b{re.escape(name)}\b", "object", task, flags=re.IGNORECASE)


class ReasoningChain:
    """Runs the chain against one backend, recording every call in ``transcript``.

    ``p``: its settings (the ablation switches, the score range, ``max_repairs``, the token
    budgets); ``gripper_width_cm`` is told to the model when given, and
    ``attributes`` (e.g. ["hot"]) enter the task prompt.
    """

    def __init__(self, backend: LLMBackend, prompts: PromptSet, transcript: Transcript, p: ChainSettings, *,
                 gripper_width_cm: float | None = None, attributes: list[str] | None = None) -> None:
        self.backend, self.prompts, self.transcript, self.s = backend, prompts, transcript, p
        self.gripper_width_cm = gripper_width_cm
        self.attributes = list(attributes or [])
        self.messages: list[dict[str, str]] = []
        self._n_nodes = 0
        self._sent = 0  # how many messages the backend has already seen
        self._calls = 0
        self._repairs = 0

    def run(self, object_name: str, task: str, graph_text: str, node_ids: list[str]) -> ChainResult:
        s = self.s
        if not node_ids:
            raise StageError("the shape graph has no nodes, so there is nothing to reason about")
        self._n_nodes = len(node_ids)
        name = _clean_name(object_name)
        if s.use_object_name and name:
            obj_line, obj_ref, task_text = name, f"the {name}", task
        else:
            obj_line, obj_ref, task_text = "an object", "the object", withhold_name(task, object_name)
        context = self.prompts.render("context", object=obj_line, task=task_text, graph_text=graph_text)
        self.messages = [{"role": "system", "content": self.prompts.render("system")}]
        self.transcript.messages = self.messages
        first = [True]

        def take_context() -> str:
            if first[0]:
                first[0] = False
                return context
            return ""

        result = ChainResult(labels=None, scores={})
        if s.part_identification:
            result.part_reasoning = self._free("part_reasoning", self.prompts.render(
                "part_reasoning", context=take_context(), object_ref=obj_ref))
            schema = NodeSchema("labels", node_ids)
            result.labels = self._structured("part_labels", self.prompts.render(
                "part_labels", node_ids=", ".join(node_ids), example=schema.example()), schema)

        labels_hint = ""
        if result.labels:
            labels_hint = "Use the part names you assigned: " + ", ".join(
                f"{k} = {v}" for k, v in result.labels.items()) + "."
        intro = self.prompts.render("task_intro", object_ref=obj_ref, task=task_text,
                                    labels_hint=labels_hint, constraints=self._constraints())
        if s.task_reasoning:
            result.task_reasoning = self._free("task_reasoning", self.prompts.render(
                "task_reasoning", context=take_context(), task_intro=intro))
        schema = NodeSchema("scores", node_ids, lo=s.score_min, hi=s.score_max)
        scores = self._structured("task_scores", self.prompts.render(
            "task_scores", context=take_context(), task_intro="" if s.task_reasoning else intro,
            lo=_num(s.score_min), hi=_num(s.score_max), node_ids=", ".join(node_ids),
            example=schema.example()), schema)
        result.scores = {k: float(v) for k, v in scores.items()}
        result.repairs, result.calls = self._repairs, self._calls
        return result

    def _constraints(self) -> str:
        lines = []
        if self.gripper_width_cm is not None:
            lines.append(f"- Gripper maximum opening width: {_num(self.gripper_width_cm)} cm "
                         f"(a part wider than this cannot be grasped).")
        attrs = [a.strip() for a in self.attributes if a and a.strip()]
        if attrs:
            lines.append(f"- Object attributes: {', '.join(attrs)} (take them into account).")
        return self.prompts.render("constraints", lines="\n".join(lines)) if lines else ""

    def _call(self, stage: str, repair: int, schema: NodeSchema | None) -> tuple[LLMReply, dict[str, Any]]:
        new = self.messages[self._sent:]
        self._sent = len(self.messages)
        self._calls += 1
        try:
            reply = self.backend.complete(
                list(self.messages), response_schema=schema.json_schema() if schema else None,
                max_tokens=token_budget(self.s, self._n_nodes, structured=schema is not None))
        except StageError as exc:
            self.transcript.record(stage=stage, repair=repair, request=new, reply=None,
                                   structured=schema is not None, error=str(exc))
            raise
        entry = self.transcript.record(stage=stage, repair=repair, request=new, reply=reply,
                                       structured=schema is not None)
        self.messages.append({"role": "assistant", "content": reply.text})
        self._sent = len(self.messages)
        return reply, entry

    def _free(self, stage: str, prompt: str) -> str:
        self.messages.append({"role": "user", "content": prompt})
        reply, _ = self._call(stage, 0, None)
        return reply.text

    def _structured(self, stage: str, prompt: str, schema: NodeSchema) -> dict[str, Any]:
        self.messages.append({"role": "user", "content": prompt})
        for repair in range(self.s.max_repairs + 1):
            reply, entry = self._call(stage, repair, schema)
            try:
                parsed = schema.parse_reply(reply.text, finish_reason=reply.finish_reason)
            except ReplyError as exc:
                entry["validation_error"] = str(exc)
                if repair >= self.s.max_repairs:
                    what = "part labels" if schema.kind == "labels" else "task scores"
                    msg = redact(str(exc), self.backend.secret_values())
                    if len(msg) > 300:
                        msg = msg[:297] + "..."
                    raise StageError(f"the LLM ({self.backend.model_name}) gave no valid {what} in "
                                     f"{repair + 1} tries (llm_transcript.json has them); last problem: "
                                     f"{msg}") from None
                self._repairs += 1
                self.messages.append({"role": "user", "content": self.prompts.render(
                    "repair", error=str(exc).rstrip("."), node_ids=", ".join(schema.node_ids),
                    example=schema.example())})
            else:
                entry["accepted_deviations"] = parsed.deviations
                return parsed.value
        raise AssertionError("unreachable")  # pragma: no cover


def _num(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else f"{x:g}"
