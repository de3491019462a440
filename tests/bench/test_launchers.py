"""Hydra launcher and sweeper configs compose (where their plugin is installed) and run."""
from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

PLUGINS = {
    "shapegrasp_slurm": ("hydra_plugins.hydra_submitit_launcher", "hydra-submitit-launcher==1.2.0",
                         "hydra_plugins.hydra_submitit_launcher.submitit_launcher.SlurmLauncher"),
    "shapegrasp_submitit_local": ("hydra_plugins.hydra_submitit_launcher", "hydra-submitit-launcher==1.2.0",
                                  "hydra_plugins.hydra_submitit_launcher.submitit_launcher.LocalLauncher"),
    "shapegrasp_ray": ("hydra_plugins.hydra_ray_launcher", "hydra-ray-launcher==1.2.1 (it pins "
                       "cloudpickle==2.2.1, which breaks joblib>=1.4, so it is not in the dev venv)",
                       "hydra_plugins.hydra_ray_launcher.ray_launcher.RayLauncher"),
}


def _installed(module: str) -> bool:
    try:
        return importlib.util.find_spec(module) is not None
    except ModuleNotFoundError:
        return False


def _cli(*args: str, module: str = "shapegrasp", cwd: Path = REPO, timeout: float = 300):
    return subprocess.run([sys.executable, "-m", module, *args], cwd=cwd, capture_output=True,
                          text=True, timeout=timeout)


@pytest.mark.parametrize("launcher", sorted(PLUGINS))
def test_launcher_config_composes(launcher):
    module, requirement, target = PLUGINS[launcher]
    if not _installed(module):
        pytest.skip(f"{module} is not installed: pip install {requirement}")
    proc = _cli("--cfg", "hydra", f"hydra/launcher={launcher}")
    assert proc.returncode == 0, proc.stderr
    assert f"_target_: {target}" in proc.stdout


def test_optuna_sweeper_config_composes():
    if not _installed("hydra_plugins.hydra_optuna_sweeper"):
        pytest.skip("hydra_plugins.hydra_optuna_sweeper is not installed: pip install hydra-optuna-sweeper==1.2.0")
    proc = _cli("--cfg", "hydra", "hydra/sweeper=shapegrasp_optuna")
    assert proc.returncode == 0, proc.stderr
    assert "OptunaSweeper" in proc.stdout and "direction: maximize" in proc.stdout
    for key in ("decomposer_2d.gamma_start", "selector.omega", "selector.alpha"):
        assert key in proc.stdout


@pytest.mark.slow
def test_joblib_sweep_runs_every_job(tmp_path):
    sweep = tmp_path / "sweep"
    proc = _cli("-m", "hydra/launcher=joblib", "hydra.launcher.n_jobs=2", f"hydra.sweep.dir={sweep}",
                f"cache_dir={tmp_path / 'cache'}", "pictures=false",
                "decomposer_2d.gamma_start=0.1,0.2", "selector.omega=5")
    assert proc.returncode == 0, proc.stderr[-2000:]
    results = sorted(sweep.glob("*/result.json"))
    assert len(results) == 2
    gammas = {json.loads(p.read_text())["decomposition"]["candidates"]["2d"]["trials"][0]["gamma"]
              for p in results}
    assert gammas == {0.1, 0.2}


@pytest.mark.slow
def test_optuna_tunes_part_selection_over_a_small_benchmark(tmp_path):
    if not _installed("hydra_plugins.hydra_optuna_sweeper"):
        pytest.skip("hydra_plugins.hydra_optuna_sweeper is not installed: pip install hydra-optuna-sweeper==1.2.0")
    sweep = tmp_path / "sweep"
    proc = _cli("-m", "hydra/sweeper=shapegrasp_optuna", "hydra.sweeper.n_trials=2",
                f"hydra.sweep.dir={sweep}", "+bench.tasks=06_hammer_01_hammer_a_nail",
                module="shapegrasp.bench.tune", timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    best = (sweep / "optimization_results.yaml").read_text()
    assert "best_value" in best and "selector.omega" in best
    trials = sorted(sweep.glob("*/bench/metrics.json"))
    assert len(trials) == 2
    for t in trials:
        m = json.loads(t.read_text())["variants"]["main"]["metrics"]
        assert m["n_items"] == 1 and m["part_selection"] in (0.0, 1.0)


@pytest.mark.parametrize("bad, needle", [("none", "cannot read the argument 'none'"),
                                         ("segmenter.no_such_key=1", "no_such_key")])
def test_a_bad_override_fails_in_one_line_before_any_item_runs(tmp_path, capsys, bad, needle):
    from shapegrasp.bench.cli import main

    assert main(["--split", "dev", "--first", "1", "--out", str(tmp_path / "b"), bad]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error:") and needle in err[0]
    assert not (tmp_path / "b" / "results.jsonl").exists()


def test_the_tuner_refuses_the_test_split():
    proc = _cli("+bench.split=test", "+bench.first=1", module="shapegrasp.bench.tune", timeout=120)
    assert proc.returncode != 0
    assert "the test split is never tuned on" in proc.stderr
