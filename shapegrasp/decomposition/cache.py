"""On-disk store of CoACD results, one small .npz per (mesh input, CoACD options, gamma).

Files are written to a temporary file in the same folder and moved into place with
``os.replace``, so parallel jobs (a joblib multirun) only ever see whole files. A file
that cannot be read is treated as a miss and rewritten.
"""
from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import numpy as np

from ..atomic_io import write_atomic
from . import CODE_VERSION


def digest(*pieces: Any) -> str:
    """A stable hex digest of arrays, bytes and JSON-able values (plus the code version)."""
    h = hashlib.sha256(CODE_VERSION.encode())
    for piece in pieces:
        if isinstance(piece, np.ndarray):
            arr = np.ascontiguousarray(piece)
            h.update(f"nd{arr.dtype.str}{arr.shape}".encode())
            h.update(arr.tobytes())
        elif isinstance(piece, (bytes, bytearray)):
            h.update(bytes(piece))
        else:
            h.update(json.dumps(piece, sort_keys=True, default=str).encode())
        h.update(b"|")
    return h.hexdigest()


class PartsCache:
    """Lists of (K, 3) arrays stored by key under ``folder``; ``folder=None`` disables it."""

    def __init__(self, folder: Path | None) -> None:
        self.folder = Path(folder) if folder is not None else None

    def path(self, key: str) -> Path:
        assert self.folder is not None
        return self.folder / f"{key}.npz"

    def load(self, key: str) -> list[np.ndarray] | None:
        if self.folder is None:
            return None
        path = self.path(key)
        try:
            with np.load(path, allow_pickle=False) as data:
                n = int(data["n_parts"])
                return [np.array(data[f"part_{i}"], dtype=np.float64) for i in range(n)]
        except Exception:  # missing, truncated or foreign file: a miss (BadZipFile, OSError, KeyError...)
            return None

    def save(self, key: str, parts: list[np.ndarray]) -> None:
        if self.folder is None:
            return
        arrays = {f"part_{i}": p for i, p in enumerate(parts)}
        write_atomic(self.path(key), lambda fh: np.savez(fh, n_parts=np.int64(len(parts)),
                                                         allow_pickle=False, **arrays),
                     binary=True, fsync=True)
