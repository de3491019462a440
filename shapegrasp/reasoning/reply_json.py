"""Every JSON object a model's reply may hold, as candidates: the whole reply, fenced blocks,
each balanced ``{...}`` span, and the reply as repaired by
`json-repair <https://pypi.org/project/json-repair/>`_ (each repair noted), duplicate keys
flagged. :mod:`shapegrasp.reasoning.structured` validates them against a graph's schema."""
from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from typing import Any, Iterator

_FENCE = re.compile(r"```[ \t]*([A-Za-z0-9_-]*)[ \t]*\n?(.*?)(?:```|$)", re.DOTALL)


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


@dataclass
class Candidate:
    """One JSON object found in a reply, and how it was read."""

    value: dict[str, Any]
    how: list[str] = field(default_factory=list)  # deviations from "the reply is exactly this JSON"
    duplicate: str | None = None  # a key named twice (the object is unusable)


def _repair(text: str) -> tuple[Any, list[str]]:
    """``json_repair.loads`` with a short account of what it fixed."""
    from json_repair import loads

    try:
        value, log = loads(text, logging=True)
    except Exception:  # noqa: BLE001 - json-repair gives up on some inputs; that is "no JSON"
        return None, []
    notes = list(dict.fromkeys(str(e.get("text", "")).split(",")[0] for e in log if isinstance(e, dict)))
    return value, notes


def json_candidates(reply: str, *, complete_only: bool = False) -> Iterator[Candidate]:
    """Every JSON object in ``reply``, best-formed first.

    ``complete_only`` (a reply cut at the token limit): only balanced ``{...}`` spans count,
    so nothing the model did not finish is completed by guessing."""
    seen: list[Any] = []
    duplicates: list[str] = []

    def fresh(value: Any) -> bool:
        if value in seen:
            return False
        seen.append(value)
        return True

    def strict_or_repaired(text: str, where: str) -> Iterator[Candidate]:
        try:
            value = _loads(text)
        except _DuplicateKeys as exc:
            duplicates.append(str(exc))
            yield Candidate({}, [where] if where else [], duplicate=str(exc))
            return
        except ValueError:
            value, notes = _repair(text)
            if isinstance(value, dict) and value and fresh(value):
                note = "lenient JSON repaired with json-repair" + (f" ({'; '.join(notes[:3])})" if notes else "")
                yield Candidate(value, [d for d in (where, note) if d])
            return
        if isinstance(value, dict) and fresh(value):
            yield Candidate(value, [where] if where else [])

    text = reply.strip()
    if not complete_only:  # a cut reply: only its balanced spans, below
        if text.startswith("{") and text.endswith("}"):
            yield from strict_or_repaired(text, "")
        for lang, body in _FENCE.findall(reply):
            body = body.strip()
            if lang.lower() in ("", "json", "jsonc", "javascript", "js") and body.startswith("{"):
                yield from strict_or_repaired(body, "taken from a ``` fenced block")
    spans = _balanced_objects(reply)
    for i, span in enumerate(spans):
        where = "taken from surrounding text" + (f" (object {i + 1} of {len(spans)})" if len(spans) > 1 else "")
        yield from strict_or_repaired(span, where)
    if not complete_only and not duplicates:  # json-repair would keep one of the doubled keys
        value, notes = _repair(reply)
        values = value if isinstance(value, list) else [value]
        for v in values:
            if isinstance(v, dict) and v and fresh(v):
                yield Candidate(v, ["lenient JSON repaired with json-repair"
                                    + (f" ({'; '.join(notes[:3])})" if notes else "")])


def extract_json_object(reply: str) -> dict[str, Any]:
    """The first JSON object in a model's reply (see :func:`json_candidates`). Raises ReplyError."""
    duplicate = None
    for cand in json_candidates(reply):
        if cand.duplicate is not None:
            duplicate = duplicate or cand.duplicate
            continue
        return cand.value
    if duplicate is not None:
        raise ReplyError(f"the JSON object names the key {duplicate!r} more than once; "
                         f"give every node exactly once")
    raise ReplyError("the reply contains no JSON object; answer with one JSON object only")
