"""The interface every LLM backend implements (litellm-backed, offline, or a user's own)."""
from __future__ import annotations

from typing import Any, ClassVar

from pydantic import BaseModel

from ..stage import Plugin


class LLMReply(BaseModel):
    """One reply from a chat model."""

    text: str
    model: str
    latency_s: float = 0.0
    prompt_tokens: int | None = None
    completion_tokens: int | None = None
    attempts: int = 1  # transport-level tries (rate limits, timeouts, server errors)
    cached: bool = False


class LLMBackend(Plugin):
    """A chat model. ``messages`` are OpenAI-style dicts {role, content}.

    ``response_schema`` (a JSON schema) asks for a structured JSON reply where the provider
    supports it; callers still validate the reply themselves.
    """

    kind: ClassVar[str] = "llm"

    def complete(self, messages: list[dict[str, str]], *,
                 response_schema: dict[str, Any] | None = None) -> LLMReply:  # pragma: no cover
        raise NotImplementedError

    @property
    def model_name(self) -> str:
        return self.plugin_name
