"""`python -m shapegrasp --help`: the stage slots and their options, read from the config folder.

Made from ``conf/config.yaml`` (its defaults list and ``pipeline:``/``components:`` sections)
and the option files' names, without composing a config or importing Hydra or a plugin, so
it answers at once. Internal groups (``schema/*``, ``hydra/*``, the ``decomposer`` options
the ``decomp`` presets mount) are not listed.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

# Slots without a group of their own: which group chooses them.
_CHOSEN_BY = {"decomposer_2d": "decomp", "decomposer_3d": "decomp"}
_INTERNAL = frozenset({"hydra", "schema", "decomposer", "experiment"})


def _defaults(root: dict[str, Any]) -> dict[str, str]:
    out: dict[str, str] = {}
    for entry in root.get("defaults") or []:
        if isinstance(entry, dict):
            for key, value in entry.items():
                if not str(key).startswith("override "):
                    out[str(key)] = str(value)
    return out


def _options(conf_dir: Path, group: str) -> list[str]:
    return sorted(p.stem for p in (conf_dir / group).glob("*.yaml"))


def _row(name: str, options: list[str], default: str | None, note: str = "") -> str:
    """One slot's line: the default first (marked *), then the other options."""
    shown = ([f"{default}*"] if default in options else []) + [o for o in options if o != default]
    return f"  {name:<14} {', '.join(shown)}{f'   ({note})' if note else ''}"


def help_text(conf_dir: Path) -> str:
    """The help page."""
    import yaml

    root = yaml.safe_load((conf_dir / "config.yaml").read_text(encoding="utf-8")) or {}
    info = yaml.safe_load((conf_dir / "hydra" / "help" / "shapegrasp.yaml").read_text(encoding="utf-8")) or {}
    defaults = _defaults(root)
    lines = [str(info.get("header", "")).rstrip(), "", "== Stage slots: slot=option (* the default) =="]
    listed: set[str] = set()
    for slot, kind in (root.get("pipeline") or {}).items():
        group = _CHOSEN_BY.get(str(slot), str(slot))
        if group in listed or not (conf_dir / group).is_dir():
            continue
        listed.add(group)
        note = ""
        if group != slot:
            chosen = sorted(s for s, g in _CHOSEN_BY.items() if g == group)
            note = f"chooses {', '.join(chosen)} and the selector"
        elif str(kind) != str(slot):
            note = f"a {kind} plugin"
        if group == slot and group not in defaults:
            note = "set by the decomp option unless given"
        lines.append(_row(group, _options(conf_dir, group), defaults.get(group), note))
    lines += ["", "== Components: slot=option =="]
    for slot in (root.get("components") or {}):
        if (conf_dir / str(slot)).is_dir():
            lines.append(_row(str(slot), _options(conf_dir, str(slot)), defaults.get(str(slot))))
            listed.add(str(slot))
    others = sorted(p.name for p in conf_dir.iterdir()
                    if p.is_dir() and p.name not in listed and p.name not in _INTERNAL and not p.name.startswith("_"))
    lines += ["", "== Presets =="]
    for group in others:
        lines.append(_row(group, _options(conf_dir, group), defaults.get(group)))
    lines.append(_row("+experiment", _options(conf_dir, "experiment"), None, "the benchmark's table rows"))
    plain = [k for k, v in root.items() if k not in ("defaults", "pipeline", "components", "hydra", "variant")
             and not isinstance(v, dict)]
    lines += ["", "== Settings: key=value ==", f"  {', '.join(plain)}",
              "  frames.*, plugins.modules, plugins.paths; a slot's parameters: <slot>.<name>=value",
              "  (a slot's parameters and their values: python -m shapegrasp --cfg job --package <slot>)",
              "", str(info.get("footer", "")).rstrip()]
    return "\n".join(lines)
