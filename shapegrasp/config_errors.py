"""One line for what Hydra or OmegaConf say when an override does not fit the config.

``decomposer_2d.gamma_strat=0.1`` becomes ``unknown key 'decomposer_2d.gamma_strat':
decomposer_2d (coacd_2d) has no key 'gamma_strat'; did you mean decomposer_2d.gamma_start?``
(Hydra prints six lines and suggests ``+decomposer_2d.gamma_strat=``, which then fails too).
Values under secret-looking keys are never repeated; the message is scrubbed of every
secret-looking value the overrides carry.
"""
from __future__ import annotations

import difflib
import re
from typing import Any, Iterable

from .errors import ConfigError
from .secrets import REDACTED, SECRET_KEY, override_secret_values

_MISSING_OPTION = re.compile(r"Could not find '([^']+)'")
_HYDRA_INTERNAL_ROOT = frozenset({"hydra"})


def nearest(word: str, choices: Iterable[str], n: int = 3) -> list[str]:
    """The choices closest to ``word`` (a typo's likely meaning), best first."""
    choices = [str(c) for c in choices]
    close = difflib.get_close_matches(word, choices, n=n, cutoff=0.6)
    return close or [c for c in choices if word and (word in c or c in word)][:n]


def config_error(exc: BaseException, overrides: Iterable[str] = (), *, config: Any = None) -> ConfigError | None:
    """A one-line ConfigError for an exception raised while composing (or updating) a config,
    or None when ``exc`` is not a configuration problem (a bug: let it propagate)."""
    from hydra.errors import HydraException, MissingConfigException, OverrideParseException
    from omegaconf.errors import OmegaConfBaseException

    overrides = [str(o) for o in overrides]
    chain = _chain(exc)
    if not any(isinstance(e, (HydraException, OmegaConfBaseException)) for e in chain):
        return None
    missing = next((e for e in chain if isinstance(e, MissingConfigException)), None)
    omega = next((e for e in chain if isinstance(e, OmegaConfBaseException) and getattr(e, "full_key", None)), None)
    if missing is not None:
        msg = _missing_option(str(missing))
    elif isinstance(exc, OverrideParseException):
        msg = f"cannot read the overrides ({_first_line(str(exc))})"
    elif omega is not None:
        msg = _key_problem(omega)
    else:
        msg = _first_line(str(exc))
    return ConfigError(scrub(msg, overrides))


def scrub(text: str, overrides: Iterable[str]) -> str:
    """``text`` with every secret-looking override value replaced by ***."""
    for value in sorted(set(override_secret_values(overrides)), key=len, reverse=True):
        text = text.replace(value, REDACTED)
    return text


def _chain(exc: BaseException) -> list[BaseException]:
    out: list[BaseException] = []
    cur: BaseException | None = exc
    while cur is not None and cur not in out:
        out.append(cur)
        cur = cur.__cause__ or cur.__context__
    return out


def _first_line(text: str) -> str:
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    return "; ".join(lines[:2]) if lines else "invalid configuration"


def _missing_option(text: str) -> str:
    m = _MISSING_OPTION.search(text)
    if not m:
        return _first_line(text)
    group, _, option = m.group(1).rpartition("/")
    known: list[str] = []
    if "Available options in" in text:
        tail = text.split("Available options in", 1)[1].split("Config search path", 1)[0]
        known = [ln.strip() for ln in tail.splitlines()[1:] if ln.strip()]
    if not group:
        return f"no config {option!r} (conf/{option}.yaml)"
    hint = nearest(option, known)
    return (f"unknown {group} option {option!r}"
            + (f"; did you mean {', '.join(hint)}?" if hint else "")
            + (f" (options: {', '.join(known)})" if known else f" (no conf/{group}/{option}.yaml)"))


def _key_problem(err: Any) -> str:
    from omegaconf.errors import ConfigAttributeError, ConfigKeyError, ValidationError

    full_key = str(err.full_key)
    key = str(getattr(err, "key", None) or full_key.rsplit(".", 1)[-1])
    parent_path = full_key.rsplit(".", 1)[0] if "." in full_key else ""
    parent = getattr(err, "parent_node", None)
    secret = bool(SECRET_KEY.search(key)) and not key.endswith("_env")
    if isinstance(err, (ConfigAttributeError, ConfigKeyError)) and getattr(err, "value", None) is None:
        known = [str(k) for k in (parent.keys() if parent is not None and hasattr(parent, "keys") else ())
                 if not (not parent_path and k in _HYDRA_INTERNAL_ROOT)]
        where = _where(parent_path, parent)
        hint = [f"{parent_path}.{k}" if parent_path else k for k in nearest(key, known)]
        msg = f"unknown key '{full_key}': {where} has no key '{key}'"
        if secret:
            return (msg + "; never put a secret in the config: export it in an environment variable and "
                    "name that variable (e.g. llm.api_key_env=OPENAI_API_KEY)")
        if hint:
            return msg + f"; did you mean {', '.join(hint)}?"
        return msg + (f" (its keys: {', '.join(known[:15])}{', ...' if len(known) > 15 else ''})" if known else "")
    if isinstance(err, ValidationError):
        shown = REDACTED if secret else repr(getattr(err, "value", None))
        why = _first_line(str(getattr(err, "msg", "") or err)).split(";")[0]
        why = re.sub(r"^Value '.*?' of type '(\w+)' could not be converted to (\w+)",
                     lambda m: f"a {m.group(1)} is not a {m.group(2).lower()}", why)
        if secret:
            why = "invalid value"
        return f"invalid value {shown} for '{full_key}': {why}"
    return f"'{full_key}': {_first_line(str(getattr(err, 'msg', '') or err)).split(';')[0]}"


def _where(parent_path: str, parent: Any) -> str:
    if not parent_path:
        return "the root config"
    plugin = parent.get("plugin") if parent is not None and hasattr(parent, "get") else None
    return f"{parent_path} ({plugin})" if plugin else parent_path
