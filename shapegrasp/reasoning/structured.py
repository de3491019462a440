"""Structured LLM replies, TypeChat-style: pull JSON out of a reply, validate it against a
schema built for this graph's node ids, and say exactly what is wrong when it does not fit.
"""
from __future__ import annotations

import json
import math
import re
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError, create_model

_FENCE = re.compile(r"```[ \t]*([A-Za-z0-9_-]*)[ \t]*\n?(.*?)```", re.DOTALL)


class ReplyError(ValueError):
    """A structured reply that cannot be used; the message is what the model is told."""


class _DuplicateKeys(ValueError):
    pass


def _no_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    seen: dict[str, Any] = {}
    for key, value in pairs:
        if key in seen:
            raise _DuplicateKeys(key)
        seen[key] = value
    return seen


def _loads(text: str) -> Any:
    return json.loads(text, object_pairs_hook=_no_duplicates)


def _balanced_objects(text: str) -> list[str]:
    """Every top-level ``{...}`` span in ``text`` (braces inside JSON strings are skipped)."""
    spans, depth, start, in_str, escape = [], 0, -1, False, False
    for i, ch in enumerate(text):
        if in_str:
            if escape:
                escape = False
            elif ch == "\\":
                escape = True
            elif ch == '"':
                in_str = False
            continue
        if ch == '"' and depth > 0:
            in_str = True
        elif ch == "{":
            if depth == 0:
                start = i
            depth += 1
        elif ch == "}" and depth > 0:
            depth -= 1
            if depth == 0:
                spans.append(text[start:i + 1])
    return spans


def extract_json_object(reply: str) -> dict[str, Any]:
    """The JSON object in a model's reply: a fenced block, the whole reply, or the first
    ``{...}`` that parses once leading/trailing prose is ignored. Raises ReplyError."""
    candidates: list[str] = []
    for lang, body in _FENCE.findall(reply):
        if lang.lower() in ("", "json", "jsonc", "javascript", "js"):
            candidates.append(body.strip())
    candidates.append(reply.strip())
    candidates.extend(_balanced_objects(reply))
    duplicate = None
    for cand in candidates:
        try:
            value = _loads(cand)
        except _DuplicateKeys as exc:
            duplicate = str(exc)
            continue
        except ValueError:
            continue
        if isinstance(value, dict):
            return value
    if duplicate is not None:
        raise ReplyError(f"the JSON object names the key {duplicate!r} more than once; "
                         f"give every node exactly once")
    raise ReplyError("the reply contains no JSON object; answer with one JSON object only")


class NodeSchema:
    """Validator for one structured reply: an object with exactly one entry per node id.

    ``kind`` is "labels" (a non-empty part name per node) or "scores" (a number in
    [lo, hi] per node). The pydantic model is built for this graph's ids, so its JSON
    schema can also be sent as the provider's ``response_format``.
    """

    def __init__(self, kind: str, node_ids: list[str], *, lo: float = 0.0, hi: float = 10.0) -> None:
        if kind not in ("labels", "scores"):
            raise ValueError(f"unknown structured reply kind {kind!r}")
        self.kind, self.node_ids, self.lo, self.hi = kind, list(node_ids), float(lo), float(hi)
        fields: dict[str, Any] = {}
        for i, nid in enumerate(self.node_ids):
            if kind == "labels":
                ann = (str, Field(..., alias=nid, min_length=1, description=f"part name of node {nid}"))
            else:
                ann = (float, Field(..., alias=nid, ge=self.lo, le=self.hi, strict=True,
                                    description=f"task suitability of node {nid}"))
            fields[f"n{i}"] = ann
        name = "PartLabels" if kind == "labels" else "TaskScores"
        self.model: type[BaseModel] = create_model(
            name, __config__=ConfigDict(extra="forbid", populate_by_name=False,
                                        str_strip_whitespace=True), **fields)

    def json_schema(self) -> dict[str, Any]:
        """The JSON schema of a valid reply (property names are the node ids)."""
        return self.model.model_json_schema(by_alias=True)

    def example(self) -> str:
        """A short JSON example of the expected shape, for the prompt."""
        filler = '"<part name>"' if self.kind == "labels" else "<number>"
        return "{" + ", ".join(f'"{nid}": {filler}' for nid in self.node_ids) + "}"

    def parse(self, reply: str) -> dict[str, Any]:
        """Validated ``{node_id: label}`` or ``{node_id: score}``, in graph order.

        Raises ReplyError whose message lists every problem found, for a repair prompt."""
        data = extract_json_object(reply)
        data = self._unwrap(data)
        problems: list[str] = []
        unknown = [k for k in data if k not in self.node_ids]
        if unknown:
            problems.append(f"unknown node id(s) {', '.join(map(repr, unknown))}")
        missing = [n for n in self.node_ids if n not in data]
        if missing:
            problems.append(f"missing node id(s) {', '.join(map(repr, missing))}")
        if kind_problems := self._value_problems({k: v for k, v in data.items() if k in self.node_ids}):
            problems.extend(kind_problems)
        if problems:
            raise ReplyError("; ".join(problems) + f". The valid node ids are exactly: "
                             f"{', '.join(self.node_ids)}")
        try:
            obj = self.model.model_validate(data)
        except ValidationError as exc:  # anything the checks above did not catch
            raise ReplyError(_describe(exc)) from None
        dumped = obj.model_dump(by_alias=True)
        return {nid: dumped[nid] for nid in self.node_ids}

    def _unwrap(self, data: dict[str, Any]) -> dict[str, Any]:
        # Models often wrap the mapping: {"labels": {...}} / {"scores": {...}}.
        if len(data) == 1 and not (set(data) & set(self.node_ids)):
            (inner,) = data.values()
            if isinstance(inner, dict):
                return inner
        return data

    def _value_problems(self, data: dict[str, Any]) -> list[str]:
        out = []
        for nid, value in data.items():
            if self.kind == "labels":
                if not isinstance(value, str):
                    out.append(f"the label of {nid!r} must be a string, got {json.dumps(value)}")
                elif not value.strip():
                    out.append(f"the label of {nid!r} is empty")
            else:
                if isinstance(value, bool) or not isinstance(value, (int, float)):
                    out.append(f"the score of {nid!r} must be a number, got {json.dumps(value)}")
                elif not math.isfinite(value) or not (self.lo <= value <= self.hi):
                    out.append(f"the score of {nid!r} is {value}, outside the range "
                               f"{_num(self.lo)} to {_num(self.hi)}")
        return out


def _num(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else str(x)


def _describe(exc: ValidationError) -> str:
    parts = []
    for err in exc.errors(include_url=False):
        loc = ".".join(str(p) for p in err.get("loc", ())) or "reply"
        parts.append(f"{loc}: {err.get('msg')}")
    return "; ".join(parts)
