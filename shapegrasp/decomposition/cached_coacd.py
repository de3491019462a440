"""CoACD behind the on-disk cache: the key is the exact mesh, CoACD's options and gamma."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from .cache import PartsCache, digest
from .coacd_runner import run_coacd


class CachedCoacd:
    """``self(gamma) -> (parts, from_cache)`` for one mesh; ``folder=None`` disables caching."""

    def __init__(self, vertices: np.ndarray, faces: np.ndarray, options: dict[str, Any],
                 folder: Path | None) -> None:
        self.vertices, self.faces, self.options = vertices, faces, options
        self.cache = PartsCache(folder)
        self._mesh_key = digest("coacd-mesh", vertices, faces, options) if folder is not None else ""

    def __call__(self, gamma: float) -> tuple[list[np.ndarray], bool]:
        key = digest(self._mesh_key, round(float(gamma), 6)) if self.cache.folder is not None else ""
        parts = self.cache.load(key) if key else None
        if parts is not None:
            return parts, True
        parts = run_coacd(self.vertices, self.faces, gamma, **self.options)
        if key:
            self.cache.save(key, parts)
        return parts, False
