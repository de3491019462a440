"""On-disk cache of LLM replies, keyed by model, messages and sampling parameters."""
from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

from ..atomic_io import write_json_atomic


def cache_key(material: dict[str, Any]) -> str:
    """SHA-256 of the canonical JSON of everything that determines a reply.

    Never put secrets in ``material``: the key is derived from it (not stored), but the
    entry stores ``material`` for inspection."""
    blob = json.dumps(material, sort_keys=True, ensure_ascii=False, separators=(",", ":"))
    return hashlib.sha256(blob.encode("utf-8")).hexdigest()


class ReplyCache:
    """One JSON file per reply under ``root/<key[:2]>/<key>.json``, written atomically."""

    def __init__(self, root: str | Path) -> None:
        self.root = Path(root)

    def path(self, key: str) -> Path:
        return self.root / key[:2] / f"{key}.json"

    def get(self, key: str) -> dict[str, Any] | None:
        """The stored reply, or None when absent or unreadable (a broken entry is a miss)."""
        try:
            data = json.loads(self.path(key).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None
        return data.get("reply") if isinstance(data, dict) else None

    def put(self, key: str, material: dict[str, Any], reply: dict[str, Any]) -> Path:
        """Store ``reply`` (a JSON-ready dict) for ``key``; concurrent writers cannot tear it."""
        return write_json_atomic(self.path(key), {"key": key, "request": material, "reply": reply})
