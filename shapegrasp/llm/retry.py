"""Backoff for transport failures: exponential with a cap, honouring Retry-After when given."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Backoff:
    """Wait ``initial_s * factor**k`` before retry k+1 (k = 0, 1, ...), at most ``max_s``."""

    initial_s: float = 1.0
    factor: float = 2.0
    max_s: float = 30.0

    def delay(self, retry_index: int, retry_after_s: float | None = None) -> float:
        wait = self.initial_s * (self.factor ** retry_index)
        if retry_after_s is not None and retry_after_s > wait:
            wait = retry_after_s
        return max(0.0, min(wait, self.max_s))


def parse_retry_after(value: str | None) -> float | None:
    """Seconds from a Retry-After header (the delta-seconds form only), else None."""
    if not value:
        return None
    try:
        seconds = float(value.strip())
    except ValueError:
        return None
    return seconds if seconds >= 0 else None
