"""Sending one chat request through litellm and reading what comes back: the stream closed at
the deadline (so the server stops generating), the blocking form, the token counts, and each
litellm error classified as transient or not, in one line without secrets.

Used by the ``litellm`` backend plugin (``plugins/llm/litellm.py``), which owns retries,
probing and the cache."""
from __future__ import annotations

import logging
import os
import re
import time
from typing import Any

from shapegrasp.errors import ConfigError, MissingDependencyError, StageError

from .backend import redact
from .retry import parse_retry_after

TRANSIENT = frozenset({"rate_limit", "timeout", "connection", "server"})  # error kinds that are retried


class ReplyTimeout(Exception):
    """The streamed reply ran past the timeout (the stream was closed)."""


class Unsupported(Exception):
    """A probe request the server refused (any HTTP error status)."""


def import_litellm() -> Any:
    """litellm, configured: no cost-map download, no telemetry, no retries of its own."""
    os.environ["LITELLM_LOCAL_MODEL_COST_MAP"] = "True"  # never fetch the cost map on import
    try:
        import litellm
    except ImportError as exc:
        raise MissingDependencyError(f"the litellm backend needs the 'litellm' package ({exc}); "
                                     f"pip install litellm, or use llm=offline") from None
    litellm.suppress_debug_info = True
    litellm.telemetry = False
    litellm.num_retries = 0
    logging.getLogger("LiteLLM").setLevel(logging.WARNING)
    return litellm


def check_server_reachable(api_base: str, *, what: str, timeout_s: float = 3.0) -> None:
    """A TCP connect to ``api_base``'s host and port; MissingDependencyError (one line, with
    how to start a server) when nothing listens there, before any stage runs."""
    import socket
    from urllib.parse import urlparse

    url = urlparse(str(api_base))
    if not url.hostname:
        raise ConfigError(f"llm.api_base {api_base!r} is not a URL (e.g. http://127.0.0.1:8000/v1)")
    port = url.port or (443 if url.scheme == "https" else 80)
    try:
        with socket.create_connection((url.hostname, port), timeout=timeout_s):
            return
    except OSError as exc:
        raise MissingDependencyError(
            f"cannot reach {what} at {api_base} ({exc.strerror or exc}): start it first (vLLM: "
            f"`vllm serve MODEL --port {port}`; Ollama: `ollama serve`; llama.cpp: llm=local starts "
            f"one for you), or point llm.api_base at a running server") from None


def stream_reply(litellm: Any, kwargs: dict[str, Any], timeout_s: float) -> dict[str, Any]:
    """One streamed reply as a dict of its text and figures; ReplyTimeout (the stream closed)
    when it runs past ``timeout_s``."""
    t0 = time.perf_counter()
    deadline = t0 + timeout_s
    resp = litellm.completion(**kwargs, stream=True, stream_options={"include_usage": True})
    parts: list[str] = []
    finish = model = usage = first = None
    chunks = 0
    try:
        for chunk in resp:
            choices = getattr(chunk, "choices", None) or []
            if choices:
                content = getattr(choices[0].delta, "content", None)
                if content:
                    parts.append(content)
                    chunks += 1
                    if first is None:
                        first = time.perf_counter() - t0
                finish = getattr(choices[0], "finish_reason", None) or finish
            model = getattr(chunk, "model", None) or model
            usage = getattr(chunk, "usage", None) or usage
            if time.perf_counter() > deadline:
                raise ReplyTimeout()
    finally:
        _close(resp)
    prompt, completion = _tokens(usage, chunks)
    return {"text": "".join(parts), "model": model, "latency_s": time.perf_counter() - t0,
            "first_token_s": first, "prompt_tokens": prompt, "completion_tokens": completion,
            "finish_reason": finish}


def blocking_reply(litellm: Any, kwargs: dict[str, Any], who: str) -> dict[str, Any]:
    """One reply without streaming, as :func:`stream_reply` gives it (``who`` names the model
    and server in the error of a reply without content)."""
    t0 = time.perf_counter()
    resp = litellm.completion(**kwargs)
    try:
        choice = resp.choices[0]
        text = choice.message.content or ""
    except (AttributeError, IndexError, TypeError):
        raise StageError(f"llm {who} returned a reply without choices[0].message.content") from None
    usage = getattr(resp, "usage", None)
    return {"text": text, "model": getattr(resp, "model", None), "latency_s": time.perf_counter() - t0,
            "first_token_s": None, "prompt_tokens": getattr(usage, "prompt_tokens", None),
            "completion_tokens": getattr(usage, "completion_tokens", None),
            "finish_reason": getattr(choice, "finish_reason", None)}


def classify_error(litellm: Any, exc: Exception, *, timeout_s: float, secrets: list[str],
                   api_key_env: str | None) -> tuple[str, float | None, str]:
    """(kind, Retry-After seconds, one-line summary without secrets); the kinds in
    ``TRANSIENT`` are retried."""
    if isinstance(exc, StageError):
        return "other", None, str(exc)
    if isinstance(exc, ReplyTimeout):
        return "timeout", None, (f"no complete reply within {timeout_s:g} s (timeout; the "
                                 f"stream was closed, so the server stopped generating it)")
    ex = litellm.exceptions
    exc = _unwrap(exc)
    status = getattr(exc, "status_code", None)
    msg = " ".join(str(getattr(exc, "message", None) or exc).split())
    msg = re.sub(r"^(litellm\.\w+:\s*)?(\w+Error:\s*)?(\w+Exception\s*-\s*)?", "", msg)
    msg = redact(msg, secrets)[:300]
    retry_after = None
    response = getattr(exc, "response", None)
    headers = getattr(response, "headers", None) or getattr(exc, "headers", None)
    if headers is not None:
        try:
            retry_after = parse_retry_after(headers.get("retry-after"))
        except Exception:
            retry_after = None
    if isinstance(exc, ex.AuthenticationError):
        return "auth", None, (f"the server rejected the API key"
                              f"{f' from {api_key_env}' if api_key_env else ' (none was sent; set llm.api_key_env)'}"
                              f": {msg}")
    if isinstance(exc, ex.RateLimitError):
        return "rate_limit", retry_after, f"rate limited (HTTP 429): {msg}"
    if isinstance(exc, ex.Timeout) or "timed out" in msg.lower():
        return "timeout", None, f"no reply within {timeout_s:g} s (timeout)"
    if isinstance(exc, ex.APIConnectionError) or "connection error" in msg.lower():
        return "connection", None, f"cannot reach the server (connection error: {msg})"
    if isinstance(exc, (ex.InternalServerError, ex.ServiceUnavailableError, ex.BadGatewayError)) or \
            (isinstance(status, int) and status >= 500):
        return "server", retry_after, f"server error (HTTP {status}): {msg}"
    if isinstance(exc, ex.NotFoundError):
        return "not_found", None, f"model or endpoint not found (HTTP 404): {msg}"
    if isinstance(exc, (ex.BadRequestError, ex.UnprocessableEntityError)):
        return "rejected", None, f"the request was rejected (HTTP {status}): {msg}"
    return "other", None, f"{type(exc).__name__}: {msg}"


def _tokens(usage: Any, chunks: int) -> tuple[int | None, int | None]:
    """(prompt, completion) tokens of a streamed reply: the usage litellm reports (the
    server's where it sends one, else litellm's own count), the chunk count as a fallback."""
    prompt = getattr(usage, "prompt_tokens", None) if usage is not None else None
    completion = getattr(usage, "completion_tokens", None) if usage is not None else None
    return prompt, completion if completion else (chunks or None)


def _unwrap(exc: BaseException) -> BaseException:
    """The error behind litellm's mid-stream wrapper (MidStreamFallbackError)."""
    inner = getattr(exc, "original_exception", None)
    return inner if isinstance(inner, BaseException) else exc


def _close(resp: Any) -> None:
    """Close a litellm stream's HTTP connection (the server then stops generating)."""
    for obj in (getattr(resp, "completion_stream", None), resp):
        close = getattr(obj, "close", None)
        if callable(close):
            try:
                close()
            except Exception:  # noqa: BLE001 - closing a broken stream must not mask its error
                pass
            return
