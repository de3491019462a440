"""The record of one reasoning conversation, written as ``llm_transcript.json``."""
from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any, Callable, TypeVar

from .backend import LLMReply, redact
from ..atomic_io import write_json_atomic

T = TypeVar("T")


class Transcript:
    """Every message sent and every reply, one entry per model call.

    Each call records its stage, whether it was a repair (and the validation error that
    caused it), the deviations accepted when its structured reply was read (lenient JSON,
    decorated node ids, numeric strings), its token limit and why it stopped, latency,
    token counts, transport attempts and whether it came from the cache. ``write`` scrubs
    the given secrets from everything before it touches disk.
    """

    def __init__(self, path: Path | None, *, secrets: list[str] | None = None,
                 meta: dict[str, Any] | None = None) -> None:
        self.path = path
        self.secrets = list(secrets or [])
        self.meta: dict[str, Any] = dict(meta or {})
        self.calls: list[dict[str, Any]] = []
        self.messages: list[dict[str, Any]] = []
        self.outcome: dict[str, Any] = {}
        self.started = time.time()

    def record(self, *, stage: str, repair: int, request: list[dict[str, Any]],
               reply: LLMReply | None, structured: bool, error: str | None = None) -> dict[str, Any]:
        """Add one call; ``request`` is the messages that were new in this call."""
        entry: dict[str, Any] = {
            "index": len(self.calls), "stage": stage, "structured": structured, "repair": repair,
            "sent": [dict(m) for m in request],
            "reply": reply.text if reply else None,
            "model": reply.model if reply else None,
            "latency_s": round(reply.latency_s, 4) if reply else None,
            "first_token_s": (round(reply.first_token_s, 4) if reply and reply.first_token_s is not None
                              else None),
            "prompt_tokens": reply.prompt_tokens if reply else None,
            "completion_tokens": reply.completion_tokens if reply else None,
            "max_tokens": reply.max_tokens if reply else None,
            "finish_reason": reply.finish_reason if reply else None,
            "transport_attempts": reply.attempts if reply else None,
            "cached": reply.cached if reply else False,
            "structured_mode": reply.structured_mode if reply else None,
            "validation_error": None,
            "accepted_deviations": [],
            "error": error,
        }
        self.calls.append(entry)
        return entry

    def stats(self) -> dict[str, Any]:
        """The conversation in figures: calls, repairs, latency, tokens and tokens/s.

        Latency and speed count only calls that reached the model (not cached ones);
        ``tokens_per_s`` is completion tokens over the wall time of the calls that report
        them; ``generation_tokens_per_s`` leaves out the time to the first token (prompt
        processing) where the backend streamed."""
        calls = self.calls
        live = [c for c in calls if not c["cached"] and c["latency_s"] is not None]
        latency = sum(c["latency_s"] for c in live)

        def total(key: str, rows: list[dict[str, Any]] = calls) -> int | None:
            vals = [c[key] for c in rows if c.get(key) is not None]
            return sum(vals) if vals else None

        timed = [c for c in live if c.get("completion_tokens")]
        gen = [c for c in timed if c.get("first_token_s") is not None and c["latency_s"] > c["first_token_s"]]
        per_stage: dict[str, dict[str, Any]] = {}
        for c in calls:
            s = per_stage.setdefault(c["stage"], {"calls": 0, "latency_s": 0.0, "completion_tokens": 0})
            s["calls"] += 1
            s["latency_s"] = round(s["latency_s"] + (c["latency_s"] or 0.0), 4)
            s["completion_tokens"] += c.get("completion_tokens") or 0
        return {
            "calls": len(calls),
            "repairs": sum(1 for c in calls if c["repair"]),
            "cached_calls": sum(1 for c in calls if c["cached"]),
            "latency_s": round(latency, 4),
            "latency_per_call_s": round(latency / len(live), 4) if live else None,
            "prompt_tokens": total("prompt_tokens"),
            "completion_tokens": total("completion_tokens"),
            "tokens_per_s": (round(sum(c["completion_tokens"] for c in timed)
                                   / max(sum(c["latency_s"] for c in timed), 1e-9), 2) if timed else None),
            "generation_tokens_per_s": (round(sum(c["completion_tokens"] for c in gen) / max(
                sum(c["latency_s"] - c["first_token_s"] for c in gen), 1e-9), 2) if gen else None),
            "truncated_replies": sum(1 for c in calls if c.get("finish_reason") == "length"),
            "accepted_deviations": sum(len(c.get("accepted_deviations") or []) for c in calls),
            "structured_modes": sorted({c["structured_mode"] for c in calls if c.get("structured_mode")}),
            "per_stage": per_stage,
        }

    def to_dict(self) -> dict[str, Any]:
        return {**self.meta, "outcome": self.outcome, "totals": self.stats(), "calls": self.calls,
                "messages": self.messages}

    def run(self, conversation: Callable[[], T], outcome: Callable[[T], dict[str, Any]]) -> T:
        """``conversation()``, its ``outcome`` recorded (or the error it raised), and the
        transcript written in either case."""
        try:
            result = conversation()
        except Exception as exc:
            self.outcome = {"ok": False, "error": str(exc)}
            raise
        else:
            self.outcome = {"ok": True, **outcome(result)}
            return result
        finally:
            self.write()

    def write(self) -> Path | None:
        """Write the transcript (atomically) with secrets scrubbed; no-op without a path."""
        if self.path is None:
            return None
        text = json.dumps(self.to_dict(), ensure_ascii=False, default=str)
        return write_json_atomic(self.path, json.loads(redact(text, self.secrets)))
