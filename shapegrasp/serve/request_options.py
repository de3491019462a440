"""What one request may choose: a small allowlist of options, fixed when the service starts.

A request is data. It never carries Hydra overrides, config groups beyond the allowed ones,
file paths, plugin modules or LLM settings: the pipeline (the LLM backend included) is the
operator's, composed once at start-up from ``--override``. The request's ``options`` field is
a JSON object whose keys are in the allowlist:

- a *choice* (a config group such as ``decomp``): its value is one of the group's option names
  in the installed package's ``conf/<group>/`` (never a path);
- a *parameter* (a dotted key such as ``selector.omega``): its value is a JSON boolean, integer,
  finite number or short name, of the type the operator's config has there; the plugin's own
  ``Params`` then check its range when the stage is built (a 400 naming the key).

The operator may extend the allowlist at start-up (``--allow-option planner.top_quantile``), but
never with what reaches outside a request's data: ``hydra``, ``plugins``, ``llm``,
``components``, ``executor``, the frame's files (``scene.*`` but two), the fields the request
has anyway, or any key naming a file, folder, module, URL, host or environment variable.
"""
from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..errors import ConfigError
from .http_errors import ServiceError

DEFAULT_OPTIONS = ("decomp", "selector.omega", "selector.alpha", "planner.fallback_to_next",
                   "planner.max_alternatives", "seed", "scene.depth_scale", "scene.confidence_threshold")
SCENE_KEYS = ("scene.depth_scale", "scene.confidence_threshold")
NEVER_ROOTS = ("hydra", "plugins", "llm", "components", "pipeline", "executor", "cache_dir", "debug",
               "print_dag", "pictures", "object", "task", "object_attributes", "frames", "variant")
NEVER_LEAF = re.compile(r"(_env$|_dir$|_file$|path|checkpoint|modules|api_base|base_url|url$|host$|port$|key$)",
                        re.IGNORECASE)
KEY = re.compile(r"^[a-z_][a-z0-9_]*(\.[a-z_][a-z0-9_]*)*$")
NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_\-]{0,63}$")
MAX_OPTIONS = 32
MAX_MAGNITUDE = 1e9
KINDS = ("choice", "bool", "int", "float", "name")


@dataclass(frozen=True)
class OptionSpec:
    """One allowed option: its key, the kind of value, and for a choice the names it takes."""

    key: str
    kind: str
    choices: tuple[str, ...] = ()

    def describe(self) -> dict[str, Any]:
        return {"key": self.key, "kind": self.kind, **({"choices": list(self.choices)} if self.choices else {})}


def operator_refusal(key: str) -> str | None:
    """Why ``key`` can never be a request option (None: it may be)."""
    if not KEY.match(key):
        return f"'{key}' is not a config key (lower-case words joined by dots)"
    root, leaf = key.split(".")[0], key.split(".")[-1]
    if key in SCENE_KEYS:
        return None
    if root == "scene":
        return "the frame is the request's upload; of scene.* only scene.depth_scale and scene.confidence_threshold"
    if root in NEVER_ROOTS:
        return f"'{root}' is the operator's (set it with --override) or a field of the request itself"
    if NEVER_LEAF.search(leaf):
        return f"'{leaf}' names a file, folder, module, server, key or environment variable on the server"
    return None


def build_specs(keys: list[str], base_cfg: Any, conf_dir: Path) -> dict[str, OptionSpec]:
    """The allowlist for the operator's config; ConfigError (one line) for a key that cannot be one."""
    from omegaconf import OmegaConf

    specs: dict[str, OptionSpec] = {}
    for key in dict.fromkeys(k.strip() for k in keys if k.strip()):
        problem = operator_refusal(key)
        if problem is not None:
            raise ConfigError(f"--allow-option {key}: not allowed as a request option: {problem}")
        if "." not in key and (conf_dir / key).is_dir():
            if key not in root_groups(conf_dir):
                raise ConfigError(f"--allow-option {key}: conf/{key} is not a group the root config chooses "
                                  f"(choose among {', '.join(sorted(root_groups(conf_dir)))})")
            names = tuple(sorted(f.stem for f in (conf_dir / key).glob("*.yaml") if NAME.match(f.stem)))
            specs[key] = OptionSpec(key, "choice", names)
            continue
        parent, _, leaf = key.rpartition(".")
        node = OmegaConf.select(base_cfg, parent) if parent else base_cfg
        if node is None or not OmegaConf.is_dict(node) or leaf not in node:
            raise ConfigError(f"--allow-option {key}: the service's config has no such key "
                              f"(a config group in conf/ or a parameter of the chosen plugins)")
        value = OmegaConf.select(base_cfg, key)
        if OmegaConf.is_config(value):
            raise ConfigError(f"--allow-option {key}: it is a section, not a parameter; allow its parameters")
        kind = ("bool" if isinstance(value, bool) else "int" if isinstance(value, int) else
                "name" if isinstance(value, str) else "float")
        specs[key] = OptionSpec(key, kind)
    return specs


def root_groups(conf_dir: Path) -> set[str]:
    """The config groups the root config's defaults list chooses, plus ``experiment``."""
    import yaml

    defaults = (yaml.safe_load((conf_dir / "config.yaml").read_text()) or {}).get("defaults") or []
    groups = {"experiment"}
    for entry in defaults:
        if isinstance(entry, dict):
            groups.update(k for k in entry if "/" not in k and not k.startswith("override"))
    return groups


def _no_constants(name: str) -> float:
    raise ValueError(name)


def strict_json(text: str) -> Any:
    """JSON without NaN / Infinity (Python's json reads them; a request may not send them)."""
    return json.loads(text, parse_constant=_no_constants)


class RequestOptions:
    """The allowlist of one service; ``parse`` turns a request's ``options`` into group choices
    (override strings built from known names only) and parameter values."""

    def __init__(self, specs: dict[str, OptionSpec]) -> None:
        self.specs = dict(specs)

    @classmethod
    def for_config(cls, keys: list[str], base_cfg: Any, conf_dir: Path) -> RequestOptions:
        return cls(build_specs(keys, base_cfg, conf_dir))

    def describe(self) -> list[dict[str, Any]]:
        return [s.describe() for s in self.specs.values()]

    def _refuse(self, message: str) -> ServiceError:
        return ServiceError(400, message, type_="ConfigError")

    def parse(self, text: str | None) -> tuple[list[str], dict[str, Any]]:
        if text is None or not text.strip():
            return [], {}
        try:
            raw = strict_json(text)
        except (ValueError, RecursionError):
            raise self._refuse('options must be a JSON object like {"decomp": "2d", "selector.omega": 5} '
                               "(finite numbers only)") from None
        if not isinstance(raw, dict):
            raise self._refuse('options must be a JSON object like {"decomp": "2d"}')
        if len(raw) > MAX_OPTIONS:
            raise self._refuse(f"at most {MAX_OPTIONS} options per request, got {len(raw)}")
        choices: list[str] = []
        values: dict[str, Any] = {}
        for key, value in raw.items():
            spec = self.specs.get(key)
            if spec is None:
                allowed = ", ".join(self.specs) or "none"
                raise self._refuse(f"option {_short(key)} is not one a request may set; this service allows: "
                                   f"{allowed} (the operator extends the list with --allow-option)")
            checked = self._value(spec, value)
            if spec.kind == "choice":
                choices.append(f"{'+' if key == 'experiment' else ''}{key}={checked}")
            else:
                values[key] = checked
        return choices, values

    def _value(self, spec: OptionSpec, value: Any) -> Any:
        wrong = f"option {spec.key}: expected {_what(spec)}, got {_short(value)}"
        if spec.kind == "choice":
            if not isinstance(value, str) or value not in spec.choices:
                raise self._refuse(wrong)
            return value
        if spec.kind == "bool":
            if not isinstance(value, bool):
                raise self._refuse(wrong)
            return value
        if spec.kind == "name":
            if not isinstance(value, str) or not NAME.match(value):
                raise self._refuse(wrong)
            return value
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self._refuse(wrong)
        if spec.kind == "int" and not (isinstance(value, int) or float(value).is_integer()):
            raise self._refuse(wrong)
        if abs(value) > MAX_MAGNITUDE:
            raise self._refuse(f"option {spec.key}: {value!r} is out of range (|value| <= {MAX_MAGNITUDE:g})")
        return int(value) if spec.kind == "int" else float(value)


def _what(spec: OptionSpec) -> str:
    if spec.kind == "choice":
        return "one of " + ", ".join(spec.choices)
    return {"bool": "true or false", "int": "an integer", "float": "a finite number",
            "name": "a name (letters, digits, _ and -)"}[spec.kind]


def _short(value: Any, n: int = 60) -> str:
    text = json.dumps(value, ensure_ascii=True) if not isinstance(value, str) else repr(value)
    return text if len(text) <= n else text[:n] + "..."
