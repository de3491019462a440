"""Base class of every artifact that flows between stages."""
from __future__ import annotations

from typing import Any

import numpy as np
from pydantic import BaseModel, ConfigDict


class Artifact(BaseModel):
    """A typed value produced by one stage and consumed by others.

    Artifacts may hold numpy arrays. ``result_fields`` returns the JSON-ready keys this
    artifact contributes to ``result.json``; the runner merges them over all artifacts.
    """

    model_config = ConfigDict(arbitrary_types_allowed=True, extra="forbid", validate_assignment=False)

    def result_fields(self) -> dict[str, Any]:
        return {}


def check_array(value: Any, name: str, *, ndim: int | None = None, dtype_kind: str | None = None,
                last_dim: int | None = None) -> np.ndarray:
    """Validate a numpy array field with a message that names the field."""
    if not isinstance(value, np.ndarray):
        raise ValueError(f"{name} must be a numpy array, got {type(value).__name__}")
    if ndim is not None and value.ndim != ndim:
        raise ValueError(f"{name} must have {ndim} dimensions, got shape {value.shape}")
    if last_dim is not None and value.shape[-1] != last_dim:
        raise ValueError(f"{name} must have last dimension {last_dim}, got shape {value.shape}")
    if dtype_kind is not None and value.dtype.kind not in dtype_kind:
        raise ValueError(f"{name} has dtype {value.dtype}, expected kind {dtype_kind!r}")
    return value


def to_jsonable(value: Any) -> Any:
    """Convert numpy scalars/arrays (nested in lists/dicts) to plain Python for json.dump."""
    if isinstance(value, dict):
        return {str(k): to_jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [to_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return to_jsonable(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, float) and not np.isfinite(value):
        return None
    if isinstance(value, BaseModel):
        return to_jsonable(value.model_dump())
    return value
