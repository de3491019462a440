"""Any chat model litellm can reach (OpenAI, Anthropic, vLLM, Ollama, llama.cpp, ...), by model string.

The API key is read from the environment variable named by ``api_key_env``; it is never
part of the config, the cache or the transcript.

Transport: replies are streamed, and a reply that runs past ``timeout_s`` is closed, which
makes OpenAI-compatible servers (llama.cpp, vLLM) stop generating it, before it is tried
again; so a retry never queues behind an abandoned generation. Transient failures (429,
5xx, timeouts, connection errors) are retried here with exponential backoff; litellm's and
the OpenAI SDK's own retries are switched off so the attempts reported are the real ones.

Structured replies: the reply schema is sent in the form the server understands
(``structured_output``; ``auto`` probes the server once, see
:mod:`shapegrasp.llm.structured_output`), and replies are validated by the caller anyway.
"""
from __future__ import annotations

import logging
import os
import threading
import time
from typing import Any, Literal

from pydantic import Field

from shapegrasp.errors import ConfigError, MissingDependencyError, StageError
from shapegrasp.llm import LLMBackend, LLMReply
from shapegrasp.llm import structured_output as so
from shapegrasp.llm.cache import ReplyCache, cache_key
from shapegrasp.llm.litellm_transport import (TRANSIENT, Unsupported, blocking_reply, check_server_reachable,
                                              classify_error, import_litellm, stream_reply)
from shapegrasp.llm.retry import Backoff
from shapegrasp.plugin import Params
from shapegrasp.registry import register

log = logging.getLogger("shapegrasp")

_SECRET_WORDS = ("key", "token", "secret", "password", "authorization")
NO_KEY = "not-needed"  # what OpenAI-compatible local servers (vLLM, Ollama, llama.cpp) accept
_PROBED: dict[tuple[str, str | None], str] = {}  # (model, api_base) -> the form the probe found
_PROBE_LOCK = threading.Lock()


@register("litellm")
class LiteLLMBackend(LLMBackend):
    """A litellm model string, with its own retries/backoff, constrained decoding and reply cache."""

    class Params(Params):
        model: str = Field(description="litellm model string, e.g. 'gpt-4o' or "
                                        "'openai/<name>' for an OpenAI-compatible server")
        api_base: str | None = Field(None, description="base URL of the server (e.g. "
                                                        "http://localhost:8000/v1); None: provider default")
        api_key_env: str | None = Field(None, description="NAME of the environment variable "
                                                           "holding the API key; None: no key")
        temperature: float = Field(0.0, ge=0, le=2, description="sampling temperature")
        max_tokens: int | None = Field(None, gt=0, description="cap on any reply's length, tokens; the "
                                       "reasoner asks for less per stage (sized from the graph); None: "
                                       "the reasoner's budgets alone")
        timeout_s: float = Field(120.0, gt=0, description="seconds one reply may take in all; a streamed "
                                 "reply is closed then (the server stops generating it) and tried again")
        max_retries: int = Field(4, ge=0, description="retries after the first try on 429/5xx/"
                                                       "timeouts/connection errors")
        backoff_initial_s: float = Field(1.0, ge=0, description="wait before the first retry, s")
        backoff_factor: float = Field(2.0, ge=1, description="each further wait is this much longer")
        backoff_max_s: float = Field(30.0, ge=0, description="cap on one wait (also caps Retry-After), s")
        structured_output: Literal["auto", "llama_cpp", "json_schema", "ollama", "json_object", "none"] = Field(
            "auto", description="how the reply schema is sent for constrained decoding: 'llama_cpp' "
                                "(json_object + schema), 'json_schema' (OpenAI, vLLM), 'ollama' (format), "
                                "'json_object' (JSON, no schema), 'none'; 'auto' probes the server once")
        stream: bool = Field(True, description="stream replies (a reply past timeout_s is closed, which "
                             "stops the server); false: one blocking request per reply")
        vision: bool | None = Field(None, description="the model takes images (reasoner=vlm_marks); "
                                    "null: as litellm's model table says")
        cache: bool = Field(True, description="cache replies on disk under <cache_dir>/llm")
        extra_params: dict[str, Any] = Field(default_factory=dict, description="more litellm.completion "
                                             "arguments (e.g. top_p, seed); no secrets here")

    def __init__(self, params: Params, context: Any, components: Any = None) -> None:
        super().__init__(params, context, components)
        p = self.params
        if not p.model.strip() or p.model.strip() == "???":
            raise ConfigError("llm.model is empty: give a litellm model string, e.g. "
                              "llm.model=gpt-4o or llm.model=openai/<name> with llm.api_base=<url>")
        litellm = import_litellm()
        self.api_base: str | None = p.api_base
        try:
            _, self.provider, _, _ = litellm.get_llm_provider(model=p.model, api_base=p.api_base)
        except Exception:  # litellm's BadRequestError: no provider in the model string
            raise ConfigError(f"llm.model={p.model!r} names no provider litellm knows: give "
                              f"'<provider>/<model>', e.g. gpt-4o, anthropic/claude-3-5-sonnet-20240620, or "
                              f"openai/<served name> with llm.api_base=<url> for an OpenAI-compatible server "
                              f"(https://docs.litellm.ai/docs/providers)") from None
        bad = [k for k in p.extra_params if any(w in k.lower() for w in _SECRET_WORDS)]
        if bad:
            raise ConfigError(f"llm.extra_params must not carry secrets ({', '.join(bad)}); put the key "
                              f"in an environment variable and name it in llm.api_key_env")
        self._key: str | None = None
        if p.api_key_env:
            key = os.environ.get(p.api_key_env, "").strip()
            if not key:
                raise MissingDependencyError(
                    f"llm model {p.model!r} needs an API key in the environment variable "
                    f"{p.api_key_env}; export {p.api_key_env}=..., or use llm=offline")
            self._key = key
        self._cache = ReplyCache(context.cache_dir / "llm") if p.cache else None
        self.backoff = Backoff(p.backoff_initial_s, p.backoff_factor, p.backoff_max_s)
        if p.api_base:
            check_server_reachable(p.api_base, what=f"the server of llm model {p.model!r}")

    @property
    def model_name(self) -> str:
        return self.params.model

    @property
    def title(self) -> str:
        return f"{self.params.model} via litellm" + (f" at {self.api_base}" if self.api_base else "")

    @property
    def supports_vision(self) -> bool:
        if self.params.vision is not None:
            return self.params.vision
        try:
            return bool(import_litellm().supports_vision(model=self.params.model))
        except Exception:  # unknown model strings: litellm cannot tell
            return False

    def secret_values(self) -> list[str]:
        return [self._key] if self._key else []

    def describe(self) -> dict[str, Any]:
        out = super().describe()
        form = _PROBED.get((self.params.model, self.api_base))
        if form is not None:
            out["structured_output_probed"] = form
        return out

    # -- structured output ------------------------------------------------------------------

    def structured_form(self) -> str:
        """The form reply schemas are sent in (``auto``: probed once per model and server)."""
        form = self.params.structured_output
        if form != "auto":
            return form
        key = (self.params.model, self.api_base)
        with _PROBE_LOCK:
            if key not in _PROBED:
                _PROBED[key] = self._probe()
            return _PROBED[key]

    def _probe(self) -> str:
        """Try each candidate form with a tiny request (the result is kept in the reply cache
        too, so a run whose replies are all cached needs no server)."""
        key = cache_key({"structured_output_probe": 1, **self._cache_identity()})
        hit = self._cache.get(key) if self._cache is not None else None
        if hit is not None and hit.get("form") in so.FORMS:
            return str(hit["form"])
        form = self._probe_server()
        if self._cache is not None:
            self._cache.put(key, {"structured_output_probe": 1, **self._cache_identity()}, {"form": form})
        return form

    def _probe_server(self) -> str:
        tried = []
        for form in so.probe_forms(self.provider):
            kwargs = self._kwargs(so.PROBE_MESSAGES, so.request_fields(form, so.PROBE_SCHEMA, provider=self.provider),
                                  so.PROBE_MAX_TOKENS)
            try:
                raw = self._send(kwargs, probe=True)
            except Unsupported as exc:
                tried.append(f"{form}: refused ({exc})")
                continue
            if so.probe_accepts(form, raw["text"]):
                log.info("llm %s%s: structured output form %r (probed)", self.params.model, self._where(), form)
                return form
            tried.append(f"{form}: not enforced (reply {raw['text'][:40]!r})")
        log.warning("llm %s%s: the server honoured no structured output form (%s); replies are only "
                    "validated and repaired", self.params.model, self._where(), "; ".join(tried))
        return "none"

    # -- the call -------------------------------------------------------------------------------

    def complete(self, messages: list[dict[str, Any]], *, response_schema: dict[str, Any] | None = None,
                 max_tokens: int | None = None) -> LLMReply:
        p = self.params
        form = self.structured_form() if response_schema is not None else None
        fields = so.request_fields(form, response_schema, provider=self.provider) if form else {}
        budget = min([b for b in (max_tokens, p.max_tokens) if b] or [0]) or None
        kwargs = self._kwargs(messages, fields, budget)
        material = {**self._cache_identity(), "messages": messages, "temperature": p.temperature,
                    "max_tokens": budget, **fields, "extra": p.extra_params}
        key = cache_key(material)
        if self._cache is not None:
            hit = self._cache.get(key)
            if hit is not None and isinstance(hit.get("text"), str):
                return LLMReply(text=hit["text"], model=hit.get("model") or p.model, latency_s=0.0,
                                prompt_tokens=hit.get("prompt_tokens"),
                                completion_tokens=hit.get("completion_tokens"),
                                finish_reason=hit.get("finish_reason"), max_tokens=budget,
                                attempts=0, cached=True, structured_mode=form)
        raw = self._send(kwargs)
        reply = LLMReply(text=raw["text"], model=raw["model"] or p.model, latency_s=raw["latency_s"],
                         first_token_s=raw["first_token_s"], prompt_tokens=raw["prompt_tokens"],
                         completion_tokens=raw["completion_tokens"], finish_reason=raw["finish_reason"],
                         max_tokens=budget, attempts=raw["attempts"], cached=False, structured_mode=form)
        if self._cache is not None:
            self._cache.put(key, material, {"text": reply.text, "model": reply.model,
                                            "prompt_tokens": reply.prompt_tokens,
                                            "completion_tokens": reply.completion_tokens,
                                            "finish_reason": reply.finish_reason})
        return reply

    def _cache_identity(self) -> dict[str, Any]:
        """What names the model behind the replies in the cache key."""
        return {"model": self.params.model, "api_base": self.api_base}

    def _kwargs(self, messages: list[dict[str, Any]], fields: dict[str, Any], max_tokens: int | None) -> dict[str, Any]:
        p = self.params
        kwargs: dict[str, Any] = {"model": p.model, "messages": messages, "temperature": p.temperature,
                                  "timeout": p.timeout_s, "num_retries": 0, "max_retries": 0,
                                  **p.extra_params, **fields}
        if max_tokens is not None:
            kwargs["max_tokens"] = max_tokens
        if self.api_base:
            kwargs["api_base"] = self.api_base
        api_key = self._key or (NO_KEY if self.api_base else None)
        if api_key is not None:
            kwargs["api_key"] = api_key
        return kwargs

    def _send(self, kwargs: dict[str, Any], *, probe: bool = False) -> dict[str, Any]:
        """One reply, with retries on transient failures; a dict of its text and figures."""
        litellm = import_litellm()
        p = self.params
        attempts = 0
        t_first = time.perf_counter()
        while True:
            attempts += 1
            if self.api_base:  # a restarted managed server listens on a new port
                kwargs = {**kwargs, "api_base": self.api_base}
            try:
                raw = (stream_reply(litellm, kwargs, p.timeout_s) if p.stream
                       else blocking_reply(litellm, kwargs, f"{p.model!r}{self._where()}"))
                raw["attempts"] = attempts
                return raw
            except Exception as exc:  # classified below; nothing from litellm escapes raw
                kind, retry_after, summary = classify_error(litellm, exc, timeout_s=p.timeout_s,
                                                            secrets=self.secret_values(),
                                                            api_key_env=p.api_key_env)
                if probe and kind in ("server", "not_found", "rejected", "other"):
                    raise Unsupported(summary) from None
                if kind == "timeout" and not p.stream:
                    self._abandoned()
                if kind not in TRANSIENT:
                    raise StageError(f"llm {p.model!r}{self._where()}: {summary}") from None
                if attempts > p.max_retries:
                    raise StageError(f"llm {p.model!r}{self._where()} failed {attempts} time(s) in "
                                     f"{time.perf_counter() - t_first:.0f} s, the last: {summary}; check the "
                                     f"server, or raise llm.max_retries / llm.timeout_s") from None
                wait = self.backoff.delay(attempts - 1, retry_after)
                log.warning("llm %s: %s; retry %d/%d in %.2f s", p.model, summary, attempts,
                            p.max_retries, wait)
                time.sleep(wait)

    def _abandoned(self) -> None:
        """A blocking request timed out: the server may still be generating it (a backend
        that owns its server restarts it here)."""

    def _where(self) -> str:
        return f" at {self.api_base}" if self.api_base else ""
