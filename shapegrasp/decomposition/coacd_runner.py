"""One CoACD call: mesh + threshold -> the convex parts' vertices, with clear errors."""
from __future__ import annotations

import ctypes
import ctypes.util
from typing import Any

import numpy as np

from ..errors import StageError


def _load_cxx_runtime_first() -> None:
    """Load the system's C++ runtime before CoACD's library. ``lib_coacd.so`` carries a static
    copy of libstdc++ whose facet ids are process-wide unique symbols: loaded first, they become
    every later library's, and C++ code loaded after it then fails to read numbers from text
    (SAPIEN's URDF parser: "Unable to parse component [0.0] to a double"). With libstdc++ loaded
    first, its symbols are the ones that count (tests/sim/test_import_order.py)."""
    name = ctypes.util.find_library("stdc++")
    if name is not None:
        ctypes.CDLL(name, mode=ctypes.RTLD_GLOBAL)


_load_cxx_runtime_first()
import coacd  # noqa: E402  (after the C++ runtime, see above)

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
