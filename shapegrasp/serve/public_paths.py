"""Answers name no path on the server: a file of the request's run dir by its name inside the
run dir (``inputs/rgb.png``), any other absolute path (the package's knowledge file, a model
under site-packages) by its file name only. The run dir itself is named relative to the
service's output root by :class:`~.run_dirs.RunDirs`."""
from __future__ import annotations

import os
import re
from pathlib import Path
from typing import Any

UPLOADS = "inputs"
ABSOLUTE = re.compile(r"(?<![\w.:/])/(?:[^\s/'\"(),;]+/)+[^\s/'\"(),;]*")


def public_path(text: str, run_dir: Path) -> str:
    """One absolute path as the answer names it."""
    try:
        return Path(text).resolve().relative_to(Path(run_dir).resolve()).as_posix() or "."
    except ValueError:
        return Path(text).name or text


def public_text(text: str, run_dir: Path, *, uploads_by_name: bool = False) -> str:
    """``text`` with every absolute path in it made public (see :func:`public_path`);
    ``uploads_by_name``: an upload (``inputs/rgb.png``) as the client sent it (``rgb.png``)."""
    def public(m: re.Match[str]) -> str:
        name = public_path(m.group(0), run_dir)
        return name.removeprefix(f"{UPLOADS}/") if uploads_by_name else name

    return ABSOLUTE.sub(public, text)


def public_paths(data: Any, run_dir: Path) -> Any:
    """``data`` (JSON-ready) with every string that is or holds an absolute path made public."""
    if isinstance(data, dict):
        return {k: public_paths(v, run_dir) for k, v in data.items()}
    if isinstance(data, list):
        return [public_paths(v, run_dir) for v in data]
    if isinstance(data, str) and os.sep in data:
        return public_text(data, run_dir)
    return data
