"""The CLI end to end: sample run, config composition, external plugins, bad input."""
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from omegaconf import OmegaConf

from shapegrasp.app import CONF_DIR, build_pipeline, compose_config, make_context
from shapegrasp.builder import build_plugin

REPO = Path(__file__).resolve().parents[2]
GROUPS = sorted(p.name for p in CONF_DIR.iterdir() if p.is_dir() and p.name != "hydra")


def group_options():
    for group in GROUPS:
        for f in sorted((CONF_DIR / group).glob("*.yaml")):
            yield group, f.stem


@pytest.mark.parametrize("group,option", list(group_options()))
def test_every_option_of_every_group_composes_and_builds(group, option, tmp_path, monkeypatch):
    """Each option composes with the defaults and its plugin(s) build with their parameters."""
    overrides = [f"{group}={option}"]
    if group == "scene" and option == "rgbd":  # the bundled sample's files as a user's frame
        sample = REPO / "shapegrasp" / "data" / "sample"
        overrides += [f"scene.rgb={sample / 'rgb.png'}", f"scene.depth={sample / 'depth.png'}",
                      f"scene.camera={sample / 'camera.json'}", "scene.in_points=[[150,112]]"]
    if group == "llm" and option == "litellm":
        overrides.append("llm.model=openai/test-model")
    if group == "executor" and option == "jaco_sim":
        overrides.append("scene=sim")  # the simulated arm acts in the simulated scene
    if group in ("decomposer", "selector"):
        # options of these groups enter through the decomp presets; build each one directly
        node = OmegaConf.load(CONF_DIR / group / f"{option}.yaml")
        stage = build_plugin(group, node, make_context(compose_config([]), tmp_path), slot=group)
        assert stage.plugin_name == option
        presets = " ".join((CONF_DIR / "decomp" / f).read_text() for f in ("heuristic.yaml", "2d.yaml", "3d.yaml"))
        assert f"{group}" in presets and option in presets
        return
    cfg = compose_config(overrides)
    pipeline = build_pipeline(cfg, make_context(cfg, tmp_path, write_pictures=False))
    assert pipeline.order[0] == "scene"
    if group == "llm":
        monkeypatch.setenv("OPENAI_API_KEY", "sk-test-not-a-real-key")
        make_context(cfg, tmp_path).build_component("llm")


def test_plugin_folders_mirror_config_groups():
    plugin_dir = REPO / "plugins"
    kinds = sorted(p.name for p in plugin_dir.iterdir() if p.is_dir() and not p.name.startswith("_"))
    for kind in kinds:
        modules = {p.stem for p in (plugin_dir / kind).glob("*.py") if not p.stem.startswith("_")}
        configs = {p.stem for p in (CONF_DIR / kind).glob("*.yaml")}
        plugin_names = {OmegaConf.load(CONF_DIR / kind / f"{c}.yaml").get("plugin") for c in configs}
        assert modules <= plugin_names | {None}, f"{kind}: plugins without a config: {modules - plugin_names}"


def test_help_does_not_import_heavy_libraries():
    code = textwrap.dedent("""
        import runpy, sys
        sys.argv = ["shapegrasp", "--help"]
        try:
            runpy.run_module("shapegrasp", run_name="__main__")
        except SystemExit:
            pass
        print("HEAVY", sorted(m for m in ("litellm", "open3d", "sapien", "torch") if m in sys.modules))
    """)
    out = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, timeout=120)
    assert "HEAVY []" in out.stdout, out.stdout + out.stderr
    assert "scene: " in out.stdout or "== Configuration groups ==" in out.stdout


def test_cfg_job_shows_composed_config(run_cli):
    proc = run_cli("llm=starling", "decomp=2d", "--cfg", "job")
    assert proc.returncode == 0, proc.stderr
    cfg = OmegaConf.create(proc.stdout)
    assert cfg.selector.source == "2d" and cfg.decomposer_3d.plugin == "none"
    assert "Starling" in cfg.llm.model


def test_print_dag(run_cli):
    proc = run_cli("print_dag=true")
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.strip().splitlines()
    assert lines[0].startswith("scene") and any(line.startswith("planner") for line in lines)


@pytest.mark.slow
def test_sample_runs_end_to_end_offline(run_cli):
    proc = run_cli(env={"OPENAI_API_KEY": ""})
    assert proc.returncode == 0, proc.stderr
    r = proc.result
    for key in ("object", "task", "decomposition", "nodes", "edges", "scores", "selected", "grasp", "timings_s"):
        assert key in r, key
    assert r["object"] == "hammer" and r["task"] == "hand over"
    assert set(r["decomposition"]) >= {"source", "gamma", "n_parts", "reason"}
    assert r["decomposition"]["source"] in ("2d", "3d") and r["decomposition"]["n_parts"] >= 2
    ids = [n["id"] for n in r["nodes"]]
    assert len(ids) == r["decomposition"]["n_parts"] == len(set(ids))
    for n in r["nodes"]:
        assert {"id", "shape", "polygon_px", "centroid_px", "area_px", "aspect_ratio", "angle_deg",
                "color", "label"} <= set(n)
        assert len(n["polygon_px"]) >= 3
    for e in r["edges"]:
        assert e["a"] in ids and e["b"] in ids and e["length_px"] >= 0
    assert set(r["scores"]) == set(ids)
    assert r["selected"]["id"] in ids
    assert set(r["grasp"]) >= {"pixel", "position_camera_m", "yaw_deg", "width_m"}
    assert {"scene", "segmenter", "graph", "reasoner", "planner", "total"} <= set(r["timings_s"])
    for pic in ("overlay.png", "mask.png"):
        assert (proc.run_dir / pic).stat().st_size > 0
    assert (proc.run_dir / ".hydra" / "config.yaml").exists()
    assert "grasp part" in proc.stdout


def test_external_plugin_selected_from_command_line(run_cli, tmp_path):
    plugin_dir = tmp_path / "my_plugins"
    plugin_dir.mkdir()
    (plugin_dir / "my_segmenters.py").write_text(textwrap.dedent("""
        import numpy as np
        from shapegrasp.artifacts import ObjectMask
        from shapegrasp.registry import register
        from shapegrasp.stages import Segmenter

        @register("box_around_points")
        class BoxAroundPoints(Segmenter):
            '''Marks a box around the in-points as the object (a user's toy segmenter).'''

            class Params(Segmenter.Params):
                pad_px: int = 3

            def run(self, observation):
                pts = np.array(observation.in_points)
                mask = np.zeros(observation.depth.shape, bool)
                (u0, v0), (u1, v1) = pts.min(0) - self.params.pad_px, pts.max(0) + self.params.pad_px
                mask[max(v0, 0):v1 + 1, max(u0, 0):u1 + 1] = True
                print("BOX_SEGMENTER_RAN", int(mask.sum()))
                return ObjectMask(mask=mask, method="box_around_points")
    """))
    conf = tmp_path / "my_conf" / "segmenter"
    conf.mkdir(parents=True)
    (conf / "box_around_points.yaml").write_text("plugin: box_around_points\npad_px: 3\n")
    common = [f"hydra.searchpath=[file://{tmp_path / 'my_conf'}]", "segmenter=box_around_points",
              f"plugins.paths=[{plugin_dir}]", "plugins.modules=[my_segmenters]"]
    proc = run_cli(*common, "print_dag=true")
    assert proc.returncode == 0, proc.stderr
    assert "segmenter/box_around_points" in proc.stdout
    proc = run_cli(*common, "segmenter.pad_px=6", "decomp=2d")
    assert proc.returncode == 0, proc.stderr
    assert "BOX_SEGMENTER_RAN" in proc.stdout
    assert proc.result["plugins"]["segmenter"] == "box_around_points"
    assert proc.result["mask"]["method"] == "box_around_points"


@pytest.mark.parametrize("args,needle", [
    (["segmenter.plugin=no_such_plugin"], "unknown segmenter plugin 'no_such_plugin'; known:"),
    (["robot.gripper_max_width_cm=-3"], "robot: invalid parameter 'gripper_max_width_cm'"),
    (["plugins.modules=[no_such_module_abc]"], "no_such_module_abc"),
])
def test_bad_configuration_is_one_line_and_nonzero_exit(run_cli, args, needle):
    proc = run_cli(*args)
    assert proc.returncode == 2, proc.stderr
    assert needle in proc.stderr
    assert "Traceback" not in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert (proc.run_dir / "error.json").exists() and not (proc.run_dir / "result.json").exists()


def test_unknown_config_key_and_group_option_fail(run_cli):
    for args in (["segmenter.no_such_key=1"], ["segmenter=no_such_option"]):
        proc = run_cli(*args)
        assert proc.returncode != 0
        assert "Traceback" not in proc.stderr
        assert "no_such" in proc.stderr
