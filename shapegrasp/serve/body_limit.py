"""An ASGI middleware that bounds request bodies in size and in time before they are read.

A request whose ``Content-Length`` is over the limit gets 413 at once, without a byte of
its body read; a body without a length (chunked) or longer than it claimed is counted as
it streams in and refused the moment it passes the limit. A body that is still arriving
``body_timeout_s`` after the request began, or that sends nothing for a third of that, gets
408 and the connection is closed (a slow client cannot hold a connection open). The refusals
are raised as ``BaseException`` so that no form parser in between turns them into a 400.
The request line and headers have their own timeout in :mod:`.http_timeouts`.
"""
from __future__ import annotations

import asyncio
import json
import time
from collections.abc import Awaitable, Callable
from typing import Any

Scope = dict[str, Any]
Receive = Callable[[], Awaitable[dict[str, Any]]]
Send = Callable[[dict[str, Any]], Awaitable[None]]


class BodyTooLarge(BaseException):
    """The streamed body passed the limit (a BaseException: parsers catching Exception let it by)."""


class BodyTooSlow(BaseException):
    """The body did not arrive in time."""


def too_large_message(limit_bytes: int, got: int | None = None) -> str:
    size = f" ({got / 2**20:.1f} MiB)" if got is not None else ""
    return (f"request body too large{size}: this server accepts at most {limit_bytes / 2**20:.1f} MiB "
            f"(--max-request-mb); send smaller images (e.g. PNG instead of .npy, or a cropped frame)")


def too_slow_message(timeout_s: float) -> str:
    return (f"request body not received within {timeout_s:g} s (--body-timeout-s): the connection was too slow "
            f"or stalled")


class BodySizeLimit:
    """Wraps an ASGI app; ``max_bytes`` is the largest body accepted, ``timeout_s`` the longest
    its arrival may take (None: no limit)."""

    def __init__(self, app: Any, max_bytes: int, timeout_s: float | None = None) -> None:
        self.app = app
        self.max_bytes = int(max_bytes)
        self.timeout_s = timeout_s

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        length = _content_length(scope)
        if length is not None and length > self.max_bytes:
            await _refuse(send, too_large_message(self.max_bytes, length))
            return
        seen = 0
        started = False
        body_done = False
        deadline = None if self.timeout_s is None else time.monotonic() + self.timeout_s

        async def counted_receive() -> dict[str, Any]:
            nonlocal seen, body_done
            if body_done or deadline is None:
                message = await receive()
            else:
                wait = min(deadline - time.monotonic(), self.timeout_s / 3)
                try:
                    message = await asyncio.wait_for(receive(), max(wait, 0.001))
                except asyncio.TimeoutError:
                    raise BodyTooSlow() from None
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > self.max_bytes:
                    raise BodyTooLarge()
                body_done = not message.get("more_body", False)
            return message

        async def tracked_send(message: dict[str, Any]) -> None:
            nonlocal started
            if message["type"] == "http.response.start":
                started = True
            await send(message)

        try:
            await self.app(scope, counted_receive, tracked_send)
        except BodyTooLarge:
            if not started:
                await _refuse(send, too_large_message(self.max_bytes))
        except BodyTooSlow:
            if not started:
                await _refuse(send, too_slow_message(self.timeout_s or 0), status=408, type_="RequestTimeout")


def _content_length(scope: Scope) -> int | None:
    for name, value in scope.get("headers", []):
        if name == b"content-length":
            try:
                return int(value)
            except ValueError:
                return None
    return None


async def _refuse(send: Send, message: str, status: int = 413, type_: str = "RequestTooLarge") -> None:
    body = json.dumps({"error": message, "type": type_, "stage": None, "status": status}).encode()
    await send({"type": "http.response.start", "status": status,
                "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode()),
                            (b"connection", b"close")]})
    await send({"type": "http.response.body", "body": body})
