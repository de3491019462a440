"""The record of one reasoning conversation, written as ``llm_transcript.json``."""
from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

from .backend import LLMReply, redact
from ..atomic_io import write_json_atomic


class Transcript:
    """Every message sent and every reply, one entry per model call.

    Each call records its stage, whether it was a repair (and the validation error that
    caused it), latency, token counts, transport attempts and whether it came from the
    cache. ``write`` scrubs the given secrets from everything before it touches disk.
    """

    def __init__(self, path: Path | None, *, secrets: list[str] | None = None,
                 meta: dict[str, Any] | None = None) -> None:
        self.path = path
        self.secrets = list(secrets or [])
        self.meta: dict[str, Any] = dict(meta or {})
        self.calls: list[dict[str, Any]] = []
        self.messages: list[dict[str, str]] = []
        self.outcome: dict[str, Any] = {}
        self.started = time.time()

    def record(self, *, stage: str, repair: int, request: list[dict[str, str]],
               reply: LLMReply | None, structured: bool, error: str | None = None) -> dict[str, Any]:
        """Add one call; ``request`` is the messages that were new in this call."""
        entry: dict[str, Any] = {
            "index": len(self.calls), "stage": stage, "structured": structured, "repair": repair,
            "sent": [dict(m) for m in request],
            "reply": reply.text if reply else None,
            "model": reply.model if reply else None,
            "latency_s": round(reply.latency_s, 4) if reply else None,
            "prompt_tokens": reply.prompt_tokens if reply else None,
            "completion_tokens": reply.completion_tokens if reply else None,
            "transport_attempts": reply.attempts if reply else None,
            "cached": reply.cached if reply else False,
            "structured_mode": reply.structured_mode if reply else None,
            "validation_error": None,
            "error": error,
        }
        self.calls.append(entry)
        return entry

    def to_dict(self) -> dict[str, Any]:
        def total(key: str) -> int | None:
            vals = [c[key] for c in self.calls if c.get(key) is not None]
            return sum(vals) if vals else None
        return {
            **self.meta,
            "outcome": self.outcome,
            "totals": {"calls": len(self.calls),
                       "repairs": sum(1 for c in self.calls if c["repair"]),
                       "cached_calls": sum(1 for c in self.calls if c["cached"]),
                       "latency_s": round(sum(c["latency_s"] or 0.0 for c in self.calls), 4),
                       "prompt_tokens": total("prompt_tokens"),
                       "completion_tokens": total("completion_tokens")},
            "calls": self.calls,
            "messages": self.messages,
        }

    def write(self) -> Path | None:
        """Write the transcript (atomically) with secrets scrubbed; no-op without a path."""
        if self.path is None:
            return None
        text = json.dumps(self.to_dict(), ensure_ascii=False, default=str)
        return write_json_atomic(self.path, json.loads(redact(text, self.secrets)))
