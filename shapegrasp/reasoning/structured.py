"""Structured LLM replies, TypeChat-style: find the JSON in a reply, validate it against a
schema built for this graph's node ids, and say exactly what is wrong when it does not fit.

Replies are read the way real models write them: every JSON object in the reply is a
candidate (the whole reply, fenced blocks, each balanced ``{...}`` span, the reply as
repaired by `json-repair <https://pypi.org/project/json-repair/>`_), and the first one
that validates is taken, so a reply that repeats the labels before giving its scores is
fine. Lenient JSON (trailing commas, single quotes, bare keys, comments), node ids written
with decorations ("Node rect0", "rect_0", "`RECT0`") and scores given as numeric strings
are accepted, and each such deviation is reported (``Parsed.deviations``) so that the
transcript shows it. A reply cut off at the token limit (``finish_reason == "length"``) is
never "repaired" into partial values: only complete objects in it count.
"""
from __future__ import annotations

import json
import math
import re
from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import Any

from .reply_json import Candidate, ReplyError, extract_json_object, json_candidates

__all__ = ["Candidate", "ChoiceSchema", "NodeSchema", "Parsed", "ReplyError", "canonical_id",
           "extract_json_object", "json_candidates"]

_NUMERIC = re.compile(r"^\s*[-+]?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?\s*$")
_ID_PREFIX = re.compile(r"^\s*(node|part|id)(\s*id)?\b[\s:#._-]*", re.IGNORECASE)
LABEL_MAX_CHARS = 40  # the longest part name the server-side schema allows
LABEL_PLACEHOLDER = "<part name>"  # what the prompt's example shows in place of a label
# No "<>" (a small model under a grammar copies the example's "<part name>"), no quote, backslash
# or control character (the class goes into a JSON string grammar as it is), 1-40 characters.
LABEL_PATTERN = r'^[^<>"\\\x00-\x1f]{1,%d}$' % LABEL_MAX_CHARS


def canonical_id(key: str) -> str:
    """A node id as models decorate it, reduced to compare: "Node `Rect_0`" -> "rect0"."""
    key = str(key).strip().strip("`'\"*[](){}<> ")
    key = _ID_PREFIX.sub("", key) or key
    return re.sub(r"[^a-z0-9]", "", key.lower())


@dataclass
class Parsed:
    """A validated structured reply and every deviation accepted on the way."""

    value: dict[str, Any]
    deviations: list[str] = field(default_factory=list)


class _Schema(ABC):
    """What the node and choice schemas share: reading candidates, reporting the best failure."""

    @abstractmethod
    def _check(self, cand: Candidate) -> tuple[dict[str, Any] | None, list[str], list[str]]:
        """(the validated value or None, its problems, the deviations accepted) of one candidate."""

    def parse(self, reply: str, *, finish_reason: str | None = None) -> dict[str, Any]:
        """The validated value; raises ReplyError whose message lists every problem found."""
        return self.parse_reply(reply, finish_reason=finish_reason).value

    def parse_reply(self, reply: str, *, finish_reason: str | None = None) -> Parsed:
        cut = finish_reason == "length"
        best: list[str] | None = None
        best_score = -1
        for cand in json_candidates(reply, complete_only=cut):
            if cand.duplicate is not None:
                problems, score = [f"the JSON object names the key {cand.duplicate!r} more than once; "
                                   f"give every node exactly once"], 0
            else:
                value, deviations, problems = self._check(cand)
                if value is not None:
                    return Parsed(value, [*cand.how, *deviations])
                score = self._closeness(cand)
            if score > best_score:
                best, best_score = problems, score
        if cut:
            head = ("the reply was cut off at the token limit before a complete JSON object; "
                    "give only the JSON object, with short values")
            raise ReplyError(head + (f" (the complete objects had these problems: {'; '.join(best)})"
                                     if best else ""))
        if best is None:
            raise ReplyError("the reply contains no JSON object; answer with one JSON object only")
        raise ReplyError("; ".join(best))

    def _closeness(self, cand: Candidate) -> int:
        return 0


class NodeSchema(_Schema):
    """Validator for one structured reply: an object with exactly one entry per node id.

    ``kind`` is "labels" (a non-empty part name per node) or "scores" (a number in
    [lo, hi] per node). ``json_schema`` is what a server is given to constrain decoding
    (keys = node ids, labels of 1-40 characters without "<>" (``LABEL_PATTERN``); integer
    scores as an enum, since grammar-based decoders such as llama.cpp do not enforce
    minimum/maximum); validation checks the range either way.
    """

    def __init__(self, kind: str, node_ids: list[str], *, lo: float = 0.0, hi: float = 10.0) -> None:
        if kind not in ("labels", "scores"):
            raise ValueError(f"unknown structured reply kind {kind!r}")
        self.kind, self.node_ids, self.lo, self.hi = kind, list(node_ids), float(lo), float(hi)
        canon = [canonical_id(n) for n in self.node_ids]
        # ids that stay apart once decorations are dropped can be matched leniently
        self._by_canon = {c: n for c, n in zip(canon, self.node_ids) if canon.count(c) == 1 and c}

    def json_schema(self) -> dict[str, Any]:
        """The JSON schema of a valid reply (property names are the node ids)."""
        if self.kind == "labels":
            value: dict[str, Any] = {"type": "string", "minLength": 1, "maxLength": LABEL_MAX_CHARS,
                                     "pattern": LABEL_PATTERN}
        elif self.lo.is_integer() and self.hi.is_integer() and self.hi - self.lo <= 100:
            value = {"type": "integer", "enum": list(range(int(self.lo), int(self.hi) + 1)),
                     "minimum": int(self.lo), "maximum": int(self.hi)}
        else:
            value = {"type": "number", "minimum": self.lo, "maximum": self.hi}
        return {"title": "PartLabels" if self.kind == "labels" else "TaskScores", "type": "object",
                "properties": {nid: dict(value) for nid in self.node_ids},
                "required": list(self.node_ids), "additionalProperties": False}

    def example(self) -> str:
        """A short JSON example of the expected shape, for the prompt."""
        filler = f'"{LABEL_PLACEHOLDER}"' if self.kind == "labels" else "<number>"
        return "{" + ", ".join(f'"{nid}": {filler}' for nid in self.node_ids) + "}"

    def _closeness(self, cand: Candidate) -> int:
        keys = self._unwrap(cand.value)[0]
        return 1 + sum(1 for k in keys if self._match(k) is not None)

    def _match(self, key: str) -> str | None:
        if key in self.node_ids:
            return key
        return self._by_canon.get(canonical_id(key))

    def _unwrap(self, data: dict[str, Any]) -> tuple[dict[str, Any], str | None]:
        # Models often wrap the mapping: {"labels": {...}} / {"scores": {...}}.
        if len(data) == 1 and all(self._match(k) is None for k in data):
            (key, inner), = data.items()
            if isinstance(inner, dict):
                return inner, f"unwrapped from the key {key!r}"
        return data, None

    def _check(self, cand: Candidate) -> tuple[dict[str, Any] | None, list[str], list[str]]:
        data, unwrapped = self._unwrap(cand.value)
        deviations = [unwrapped] if unwrapped else []
        problems: list[str] = []
        mapped: dict[str, Any] = {}
        renamed: list[str] = []
        unknown: list[str] = []
        for key, value in data.items():
            nid = self._match(str(key))
            if nid is None:
                unknown.append(str(key))
                continue
            if nid in mapped:
                problems.append(f"node {nid!r} is given more than once")
                continue
            if key != nid:
                renamed.append(f"{key!r} -> {nid!r}")
            mapped[nid] = value
        if renamed:
            deviations.append("node ids matched leniently: " + ", ".join(renamed))
        if unknown:
            problems.append(f"unknown node id(s) {', '.join(map(repr, unknown))}")
        missing = [n for n in self.node_ids if n not in mapped]
        if missing:
            problems.append(f"missing node id(s) {', '.join(map(repr, missing))}")
        out: dict[str, Any] = {}
        numeric_strings: list[str] = []
        for nid in self.node_ids:
            if nid not in mapped:
                continue
            value = mapped[nid]
            if self.kind == "labels":
                if not isinstance(value, str):
                    problems.append(f"the label of {nid!r} must be a string, got {json.dumps(value)[:60]}")
                elif not value.strip():
                    problems.append(f"the label of {nid!r} is empty")
                elif value.strip().strip("<>[]").strip().lower() == LABEL_PLACEHOLDER.strip("<>"):
                    problems.append(f"the label of {nid!r} is the example's placeholder {LABEL_PLACEHOLDER!r}: "
                                    f"write the name of the part instead")
                else:
                    out[nid] = " ".join(value.split())
                continue
            if isinstance(value, str) and _NUMERIC.match(value):
                numeric_strings.append(nid)
                value = float(value)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                problems.append(f"the score of {nid!r} must be a number, got {json.dumps(value)[:60]}")
            elif not math.isfinite(value) or not (self.lo <= value <= self.hi):
                problems.append(f"the score of {nid!r} is {_num(value)}, outside the range "
                                f"{_num(self.lo)} to {_num(self.hi)}")
            else:
                out[nid] = float(value)
        if numeric_strings:
            deviations.append("scores given as strings: " + ", ".join(numeric_strings))
        if problems and (unknown or missing):
            problems[-1] += f". The valid node ids are exactly: {', '.join(self.node_ids)}"
        return (None if problems else out), deviations, problems


class ChoiceSchema(_Schema):
    """One choice among numbered items: ``{"part": <n>}`` with n in 1..count."""

    def __init__(self, count: int, *, key: str = "part") -> None:
        if count < 1:
            raise ValueError("a choice needs at least one item")
        self.count, self.key = int(count), key

    def json_schema(self) -> dict[str, Any]:
        return {"title": "Choice", "type": "object",
                "properties": {self.key: {"type": "integer", "enum": list(range(1, self.count + 1)),
                                          "minimum": 1, "maximum": self.count}},
                "required": [self.key], "additionalProperties": False}

    def example(self) -> str:
        return f'{{"{self.key}": <number from 1 to {self.count}>}}'

    def _check(self, cand: Candidate) -> tuple[dict[str, Any] | None, list[str], list[str]]:
        data = cand.value
        deviations: list[str] = []
        found = [k for k in data if str(k).strip().strip("`'\"").lower() == self.key]
        if not found:
            return None, [], [f"the object must have the key {self.key!r}, got {', '.join(map(repr, data))}"]
        key = found[0]
        if key != self.key:
            deviations.append(f"key {key!r} read as {self.key!r}")
        value = data[key]
        if isinstance(value, str) and _NUMERIC.match(value):
            deviations.append(f"{self.key} given as a string")
            value = float(value)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not float(value).is_integer():
            return None, deviations, [f"{self.key!r} must be a whole number, got {json.dumps(value)[:60]}"]
        if not 1 <= value <= self.count:
            return None, deviations, [f"{self.key!r} is {_num(value)}, but the parts are numbered 1 to {self.count}"]
        return {self.key: int(value)}, deviations, []


def _num(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else str(x)
