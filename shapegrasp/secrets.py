"""Keep secrets out of the run directory.

API keys belong in environment variables (`llm.api_key_env` names one). If a user passes a
key as a config override anyway (``llm.api_key=sk-...``), Hydra has already written it into
``.hydra/config.yaml``, ``overrides.yaml`` and ``hydra.yaml`` before the job starts; the CLI
calls :func:`scrub_run_dir` first thing so that no file of the run keeps it, and the LLM
backend then refuses the key with a clear error.
"""
from __future__ import annotations

import re
from pathlib import Path
from typing import Any, Iterable

SECRET_KEY = re.compile(r"(api_?key|secret|token|password|passwd|credential)", re.IGNORECASE)
REDACTED = "***"


def secret_values(node: Any) -> list[str]:
    """String values under config keys that look like secrets (``*_env`` keys name variables)."""
    found: list[str] = []
    if isinstance(node, dict):
        for key, value in node.items():
            k = str(key)
            if isinstance(value, str) and SECRET_KEY.search(k) and not k.endswith("_env") and len(value) >= 6:
                found.append(value)
            else:
                found.extend(secret_values(value))
    elif isinstance(node, (list, tuple)):
        for item in node:
            found.extend(secret_values(item))
    return found


def override_secret_values(overrides: Iterable[str]) -> list[str]:
    """Secret-looking values given as ``key=value`` overrides (also ``+key=``/``++key=``)."""
    found = []
    for ov in overrides:
        key, sep, value = str(ov).partition("=")
        key = key.lstrip("+~").split(".")[-1]
        if sep and SECRET_KEY.search(key) and not key.endswith("_env") and len(value) >= 6:
            found.append(value.strip("'\""))
    return found


def scrub_files(root: Path, values: Iterable[str]) -> list[Path]:
    """Replace every occurrence of the values in the text files under ``root``."""
    values = sorted({v for v in values if v}, key=len, reverse=True)
    changed: list[Path] = []
    if not values or not root.exists():
        return changed
    for path in root.rglob("*"):
        if not path.is_file():
            continue
        try:
            text = path.read_text()
        except (UnicodeDecodeError, OSError):
            continue
        new = text
        for v in values:
            new = new.replace(v, REDACTED)
        if new != text:
            path.write_text(new)
            changed.append(path)
    return changed


def scrub_run_dir(run_dir: Path, cfg_container: dict[str, Any], overrides: Iterable[str]) -> list[Path]:
    """Redact secrets that reached the run dir through the config or the overrides."""
    values = secret_values(cfg_container) + override_secret_values(overrides)
    return scrub_files(Path(run_dir), values)
