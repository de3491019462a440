"""`python -m shapegrasp`: the Hydra entry point.

Errors a user can act on (ShapeGraspError, a bad override, a run directory that cannot be
written) print as one line and exit with status 2; an unexpected exception prints one line
naming the stage and exits with status 3. Set `debug=true` (or HYDRA_FULL_ERROR=1) to see
the full traceback instead. Secret-looking override values never appear in a message.
``--help`` is answered from the config folder without composing (:mod:`.cli_help`).
"""
from __future__ import annotations

import logging
import os
import sys
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator

from .atomic_io import write_json_atomic
from .conf_dir import CONF_DIR
from .config_errors import config_error, scrub
from .errors import ShapeGraspError

log = logging.getLogger("shapegrasp")

EXIT_USER_ERROR = 2
EXIT_INTERNAL_ERROR = 3


def summary_lines(result: dict[str, Any], run_dir: Path) -> list[str]:
    """Two or three lines a person reads after a run."""
    lines = []
    sel = result.get("selected") or {}
    dec = result.get("decomposition") or {}
    verb = "grasp part" if "grasped" in result else "best part"
    lines.append(f"{result.get('object')} / {result.get('task')}: {verb} {sel.get('id')} "
                 f"({sel.get('label') or 'unlabelled'}, score {sel.get('score')}) of {dec.get('n_parts')} parts; "
                 f"{dec.get('source', '?').upper()} decomposition at gamma={dec.get('gamma')} "
                 f"({dec.get('reason', '')})")
    if sel.get("differs_because"):
        lines.append(f"not the reasoner's choice: {sel['differs_because']}")
    g = result.get("grasp")
    if g:
        x, y, z = g["position_camera_m"]
        lines.append(f"grasp at pixel ({g['pixel'][0]:.0f}, {g['pixel'][1]:.0f}), camera xyz "
                     f"({x:.3f}, {y:.3f}, {z:.3f}) m, yaw {g['yaw_deg']:.1f} deg, opening "
                     f"{100 * g['width_m']:.1f} cm{'' if g.get('feasible', True) else ' (WIDER THAN THE GRIPPER)'}")
    ex = result.get("execution")
    if ex:
        lines.append(f"{ex['executor']}: {'LIFTED' if ex['success'] else 'FAILED'}"
                     f"{' - ' + ex['reason'] if ex.get('reason') else ''}; touched {ex.get('touched_parts')}")
    lines.append(f"run dir: {run_dir}")
    return lines


def _fail(exc: BaseException, run_dir: Path, code: int, multirun: bool, overrides: list[str]) -> None:
    slot = getattr(exc, "stage_slot", None)
    where = f" in stage '{slot}'" if slot else ""
    text = scrub(str(exc), overrides)
    if isinstance(exc, ShapeGraspError):
        msg = f"error{where}: {text}"
    else:
        msg = (f"internal error{where}: {type(exc).__name__}: {text} "
               f"(rerun with debug=true for the traceback)")
    print(msg, file=sys.stderr)
    try:
        write_json_atomic(run_dir / "error.json", {"error": text, "type": type(exc).__name__,
                                                   "stage": slot, "exit_code": code})
    except OSError:
        pass
    if not multirun:  # in a sweep, one bad job is recorded and the sweep goes on
        sys.exit(code)


def hydra_main(cfg: Any) -> Any:
    """The task function Hydra calls with the composed config (see :func:`main`)."""
    from hydra.core.hydra_config import HydraConfig
    from hydra.types import RunMode
    from omegaconf import OmegaConf

    from .api import Session
    from .secrets import scrub_run_dir

    hc = HydraConfig.get()
    run_dir = Path(hc.runtime.output_dir)
    multirun = hc.mode == RunMode.MULTIRUN
    task_overrides = list(hc.overrides.task)
    scrub_run_dir(run_dir, OmegaConf.to_container(cfg, resolve=False), task_overrides)
    session = Session(config=cfg)
    try:
        if cfg.print_dag:
            print(session.describe_dag(cfg, run_dir))
            return None
        out = session.run(cfg, run_dir)
    except ShapeGraspError as exc:
        if cfg.debug:
            raise
        _fail(exc, run_dir, EXIT_USER_ERROR, multirun, task_overrides)
        return None
    except Exception as exc:  # noqa: BLE001 - one readable line instead of a library traceback
        if cfg.debug:
            raise
        _fail(exc, run_dir, EXIT_INTERNAL_ERROR, multirun, task_overrides)
        return None
    finally:
        session.close()
    for line in summary_lines(out.result, run_dir):
        log.info(line)
    return (out.result.get("selected") or {}).get("score")


def unknown_group_option(args: list[str], conf_dirs: list[Path]) -> str | None:
    """A one-line message for a ``group=option`` argument naming an option no config folder has
    (``llm=gtp4``), or None. Sweeps (``a,b``) check each; Hydra's own syntax is left to Hydra."""
    for arg in args:
        if arg.startswith("-") or "=" not in arg:
            continue
        key, value = arg.split("=", 1)
        if not key or "." in key or "/" in key or key[0] in "+~" or "(" in value or "$" in value:
            continue
        folders = [d / key for d in conf_dirs if (d / key).is_dir()]
        if not folders:
            continue
        known = sorted({f.stem for d in folders for f in d.glob("*.yaml")})
        for option in (v.strip() for v in value.split(",")):
            if option and option not in known:
                return (f"unknown {key} option {option!r}: choose one of {', '.join(known)} "
                        f"(conf/{key}/*.yaml, plus any folder given with hydra.searchpath)")
    return None


_VALUE_FLAGS = {"--cfg", "-c", "--package", "-p", "--config-path", "-cp", "--config-name", "-cn",
                "--config-dir", "-cd", "--info", "-i", "--experimental-rerun"}


def override_syntax_error(args: list[str]) -> str | None:
    """A one-line message for the first argument Hydra's override grammar cannot read (``none``,
    ``task=[``), or None; flags and their values are Hydra's."""
    from hydra.core.override_parser.overrides_parser import OverridesParser
    from hydra.errors import OverrideParseException

    parser, skip = OverridesParser.create(), False
    for arg in args:
        if skip or arg.startswith("-"):
            skip = arg in _VALUE_FLAGS and not skip
            continue
        try:
            parser.parse_overrides([arg])
        except OverrideParseException as exc:
            why = next((ln.strip() for ln in str(exc).splitlines()[1:]
                        if ln.strip() and not ln.strip().startswith("See ")), "")
            return (f"cannot read the argument {arg!r} as key=value{f' ({why})' if why else ''}; "
                    "see https://hydra.cc/docs/advanced/override_grammar/basic/")
    return None


def _search_dirs(args: list[str]) -> list[Path]:
    dirs = [CONF_DIR]
    for arg in args:
        if arg.startswith("hydra.searchpath="):
            for item in arg.split("=", 1)[1].strip("[]").split(","):
                item = item.strip().strip("'\"")
                if item.startswith("file://"):
                    dirs.append(Path(item[len("file://"):]))
    return dirs


_HELP_FLAGS = ("--help", "-h")


def main() -> None:
    args = sys.argv[1:]
    if any(a in _HELP_FLAGS for a in args):
        from .cli_help import help_text

        print(help_text(CONF_DIR))
        sys.exit(0)
    from .input_checks import experiment_problem

    dirs = _search_dirs(args)
    problem = override_syntax_error(args) or experiment_problem(args, dirs) or unknown_group_option(args, dirs)
    if problem is not None:
        print(f"error: {scrub(problem, args)}", file=sys.stderr)
        sys.exit(EXIT_USER_ERROR)
    import hydra

    from .config_schema import register_schemas

    register_schemas()  # the option files' schemas (derived from the plugins' Params, made when used)
    app = hydra.main(version_base="1.3", config_path=str(CONF_DIR), config_name="config")(hydra_main)
    with _hydra_errors_as_one_line(args):
        app()


@contextmanager
def _hydra_errors_as_one_line(args: list[str]) -> Iterator[None]:
    """While Hydra runs: what it reports before or around the task (a bad override, a run
    directory it cannot create) becomes one line and exit 2 (3 for an unexpected error)
    instead of its several lines, tracebacks and exit 1; and a plain run composes its config
    once (Hydra 1.3 composes it a second time only to read ``hydra.mode``, which no option
    file sets: that first composition runs only when an argument could set it)."""
    from hydra._internal import utils as hydra_utils
    from hydra._internal.hydra import Hydra

    debug = os.environ.get("HYDRA_FULL_ERROR") == "1" or any(
        a.replace(" ", "").lower() in ("debug=true", "debug=1", "+debug=true") for a in args)
    saved_report, saved_mode = hydra_utils.run_and_report, Hydra.get_mode

    def report(func: Any) -> Any:
        try:
            return func()
        except Exception as exc:  # noqa: BLE001 - the one line
            if debug:
                raise
            code, line = setup_error_line(exc, args)
            print(line, file=sys.stderr)
            sys.exit(code)

    def get_mode(self: Any, config_name: Any, overrides: list[str]) -> Any:
        if any("mode" in o or o.startswith(("+", "hydra.searchpath")) for o in overrides):
            return saved_mode(self, config_name=config_name, overrides=overrides)
        return None

    hydra_utils.run_and_report, Hydra.get_mode = report, get_mode
    try:
        yield
    finally:
        hydra_utils.run_and_report, Hydra.get_mode = saved_report, saved_mode


def setup_error_line(exc: BaseException, args: list[str]) -> tuple[int, str]:
    """(exit code, one line) for an exception Hydra raised while composing or preparing a run."""
    problem = config_error(exc, args)
    if problem is not None:
        return EXIT_USER_ERROR, f"error: {problem}"
    if isinstance(exc, OSError):
        where = f" {exc.filename}" if exc.filename else ""
        return EXIT_USER_ERROR, scrub(f"error: cannot write the run directory{where}: "
                                      f"{exc.strerror or exc} (hydra.run.dir / hydra.sweep.dir)", args)
    return EXIT_INTERNAL_ERROR, scrub(f"internal error: {type(exc).__name__}: {exc} "
                                      f"(rerun with debug=true for the traceback)", args)
