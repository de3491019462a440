"""`python -m shapegrasp`: the Hydra entry point.

Errors a user can act on (ShapeGraspError) print as one line and exit with status 2;
an unexpected exception prints one line naming the stage and exits with status 3.
Set `debug=true` (or HYDRA_FULL_ERROR=1) to see the full traceback instead.
"""
from __future__ import annotations

import logging
import sys
from pathlib import Path
from typing import Any

import hydra
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig, OmegaConf

from .app import CONF_DIR, build_pipeline, make_context, run_pipeline
from .atomic_io import write_json_atomic
from .errors import ShapeGraspError
from .secrets import scrub_run_dir

log = logging.getLogger("shapegrasp")

EXIT_USER_ERROR = 2
EXIT_INTERNAL_ERROR = 3


def summary_lines(result: dict[str, Any], run_dir: Path) -> list[str]:
    """Two or three lines a person reads after a run."""
    lines = []
    sel = result.get("selected") or {}
    dec = result.get("decomposition") or {}
    score = (result.get("scores") or {}).get(sel.get("id"))
    lines.append(f"{result.get('object')} / {result.get('task')}: grasp part {sel.get('id')} "
                 f"({sel.get('label') or 'unlabelled'}, score {score}) of {dec.get('n_parts')} parts; "
                 f"{dec.get('source', '?').upper()} decomposition at gamma={dec.get('gamma')} "
                 f"({dec.get('reason', '')})")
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


def _fail(exc: BaseException, run_dir: Path, code: int, multirun: bool) -> None:
    slot = getattr(exc, "stage_slot", None)
    where = f" in stage '{slot}'" if slot else ""
    if isinstance(exc, ShapeGraspError):
        msg = f"error{where}: {exc}"
    else:
        msg = (f"internal error{where}: {type(exc).__name__}: {exc} "
               f"(rerun with debug=true for the traceback)")
    print(msg, file=sys.stderr)
    try:
        write_json_atomic(run_dir / "error.json", {"error": str(exc), "type": type(exc).__name__,
                                                   "stage": slot, "exit_code": code})
    except OSError:
        pass
    if not multirun:  # in a sweep, one bad job is recorded and the sweep goes on
        sys.exit(code)


@hydra.main(version_base="1.3", config_path=str(CONF_DIR), config_name="config")
def hydra_main(cfg: DictConfig) -> Any:
    hc = HydraConfig.get()
    run_dir = Path(hc.runtime.output_dir)
    multirun = hc.mode == RunMode.MULTIRUN
    scrub_run_dir(run_dir, OmegaConf.to_container(cfg, resolve=False), hc.overrides.task)
    try:
        if cfg.print_dag:
            print(build_pipeline(cfg, make_context(cfg, run_dir, write_pictures=False)).describe())
            return None
        out = run_pipeline(cfg, run_dir)
    except ShapeGraspError as exc:
        if cfg.debug:
            raise
        _fail(exc, run_dir, EXIT_USER_ERROR, multirun)
        return None
    except Exception as exc:  # noqa: BLE001 - one readable line instead of a library traceback
        if cfg.debug:
            raise
        _fail(exc, run_dir, EXIT_INTERNAL_ERROR, multirun)
        return None
    for line in summary_lines(out.result, run_dir):
        log.info(line)
    sel = out.result.get("selected") or {}
    return (out.result.get("scores") or {}).get(sel.get("id"))


def main() -> None:
    hydra_main()
