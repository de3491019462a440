"""One CoACD call: mesh + threshold -> the convex parts' vertices, with clear errors."""
from __future__ import annotations

from typing import Any

import coacd
import numpy as np

from ..errors import StageError

# Number of CoACD runs made in this process (lets tests and benchmarks see cache hits).
calls = 0


def run_coacd(vertices: np.ndarray, faces: np.ndarray, threshold: float, **options: Any) -> list[np.ndarray]:
    """Run CoACD at concavity ``threshold``; return each part's convex-hull vertices (K, 3).

    ``options`` go to ``coacd.run_coacd`` unchanged (preprocess_mode, resolution, ...).
    A CoACD exception, or a result with no part of at least 4 finite vertices, raises
    StageError. Parts CoACD returns degenerate (fewer than 4 finite vertices) are dropped.
    """
    global calls
    coacd.set_log_level("error")
    calls += 1
    try:
        mesh = coacd.Mesh(np.asarray(vertices, dtype=np.float64), np.asarray(faces, dtype=np.int32))
        result = coacd.run_coacd(mesh, threshold=float(threshold), **options)
    except Exception as exc:  # CoACD's own errors come as assorted Python exceptions
        raise StageError(f"CoACD failed at threshold {threshold:g} on a mesh of {len(vertices)} vertices "
                         f"and {len(faces)} faces: {type(exc).__name__}: {exc}") from None
    parts = [np.asarray(v, dtype=np.float64) for v, _ in result
             if len(v) >= 4 and np.isfinite(v).all()]
    if not parts:
        raise StageError(f"CoACD returned no usable convex part at threshold {threshold:g} "
                         f"(mesh of {len(vertices)} vertices, {len(faces)} faces); the mesh is "
                         f"probably empty or degenerate")
    return parts
