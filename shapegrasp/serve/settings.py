"""The grasp service's settings: command-line flags of ``python -m shapegrasp.serve``, each
also readable from an environment variable ``SHAPEGRASP_SERVE_<NAME>``."""
from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from .request_options import DEFAULT_OPTIONS
from .run_dirs import Retention

ENV_PREFIX = "SHAPEGRASP_SERVE_"
LIST_FIELDS = ("overrides", "allow_options")


class ServiceSettings(BaseModel):
    """What the operator chooses when starting the service (none of it comes from a request)."""

    model_config = ConfigDict(extra="forbid")

    host: str = Field("127.0.0.1", description="interface to listen on (0.0.0.0 for every interface)")
    port: int = Field(8080, ge=0, le=65535, description="TCP port (0: any free port, printed at start)")
    workers: int = Field(2, ge=1, le=64, description="worker processes (each runs one request at a time)")
    output_root: Path = Field(Path("outputs/serve"), description=(
        "run dirs go to <output_root>/<date>/<request-id>; unfinished ones under <output_root>/.staging"))
    overrides: list[str] = Field(default_factory=list, description=(
        "Hydra overrides applied to every request, before the request's own (e.g. llm=gpt4); "
        "the operator's, so they may set what requests may not (paths, plugins, *_env)"))
    max_request_mb: float = Field(64.0, gt=0, description="largest request body accepted (MiB); larger: 413")
    max_pixels: int = Field(25_000_000, ge=1, description="largest image accepted (width x height); larger: 413")
    request_timeout_s: float = Field(300.0, gt=0, description=(
        "a request still running after this long is stopped (its worker is replaced): 504"))
    max_queue: int = Field(64, ge=0, description="requests waiting for a free worker beyond which new ones get 503")
    recycle_after: int = Field(0, ge=0, description="replace a worker after this many requests (0: never)")
    warmup: str = Field("sample", pattern="^(sample|imports)$", description=(
        "what a new worker does before taking requests: 'sample' also runs the bundled sample "
        "(with the offline LLM only; warms CoACD and the caches), 'imports' only imports and composes"))
    keep_inputs: bool = Field(True, description="keep the uploaded files in each run dir (inputs/)")
    allow_options: list[str] = Field(default_factory=list, description=(
        "per-request options allowed beyond the default list (a config group such as planner, or a plugin "
        "parameter such as planner.top_quantile); never paths, plugins, LLM or hydra settings"))
    keep_runs: int = Field(1000, ge=0, description="run dirs kept (the oldest go first; 0: no limit)")
    keep_days: float = Field(7.0, ge=0, description="run dirs older than this many days go (0: no limit)")
    keep_mb: float = Field(2048.0, ge=0, description="run dirs kept within this many MiB together (0: no limit)")
    min_free_mb: float = Field(256.0, ge=0, description=(
        "below this much free disk (MiB) under the output root, new requests get 503 and /health says degraded"))
    header_timeout_s: float = Field(10.0, gt=0, description=(
        "a connection whose request line and headers are not in after this long is closed"))
    body_timeout_s: float = Field(30.0, gt=0, description=(
        "a request body still arriving after this long (or silent for a third of it) gets 408"))
    log_level: str = Field("info", description="uvicorn's log level")

    @property
    def retention(self) -> Retention:
        return Retention(keep_runs=self.keep_runs, keep_days=self.keep_days, keep_mb=self.keep_mb,
                         min_free_mb=self.min_free_mb)

    @property
    def option_keys(self) -> list[str]:
        """The per-request options: the default list plus the operator's."""
        return list(dict.fromkeys([*DEFAULT_OPTIONS, *self.allow_options]))

    @property
    def max_request_bytes(self) -> int:
        return int(self.max_request_mb * 1024 * 1024)

    @classmethod
    def from_env(cls, **given: Any) -> ServiceSettings:
        """Settings from ``SHAPEGRASP_SERVE_*`` variables, then ``given`` (flags) over them."""
        raw: dict[str, Any] = {}
        for name in cls.model_fields:
            value = os.environ.get(ENV_PREFIX + name.upper())
            if value is None:
                continue
            raw[name] = [v for v in value.split(";") if v.strip()] if name in LIST_FIELDS else value
        raw.update({k: v for k, v in given.items() if v is not None})
        return cls(**raw)
