"""The CLI end to end: sample run, config composition, external plugins, bad input."""
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from omegaconf import OmegaConf

from shapegrasp.api import CONF_DIR, Components, build_pipeline, compose_config, make_context
from shapegrasp.registry import registry

REPO = Path(__file__).resolve().parents[2]
GROUPS = sorted(p.name for p in CONF_DIR.iterdir() if p.is_dir() and p.name not in ("hydra", "experiment"))


def group_options():
    for group in GROUPS:
        for f in sorted((CONF_DIR / group).glob("*.yaml")):
            yield group, f.stem


@pytest.mark.parametrize("group,option", list(group_options()))
def test_every_option_of_every_group_composes_and_builds(group, option, tmp_path, monkeypatch):
    """Each option composes with the defaults and its plugin(s) and components build."""
    overrides = [f"{group}={option}"]
    if group == "scene" and option == "rgbd":  # the bundled sample's files as a user's frame
        sample = REPO / "shapegrasp" / "data" / "sample"
        overrides += [f"scene.rgb={sample / 'rgb.png'}", f"scene.depth={sample / 'depth.png'}",
                      f"scene.camera={sample / 'camera.json'}", "scene.in_points=[[150,112]]"]
    if group == "llm" and option == "litellm":
        overrides.append("llm.model=openai/test-model")
    if group == "llm" and option == "starling":  # no server listens: the build says so, before any stage
        from shapegrasp.errors import MissingDependencyError

        cfg = compose_config(overrides + [f"llm.api_base=http://127.0.0.1:{_free_port()}/v1"])
        with pytest.raises(MissingDependencyError, match="cannot reach the server of llm model"):
            build_pipeline(cfg, make_context(cfg, tmp_path, write_pictures=False), Components())
        return
    if group == "reasoner" and option == "vlm_marks":  # needs a vision model; the default llm=offline is none
        from shapegrasp.errors import MissingDependencyError

        cfg = compose_config(overrides)
        with pytest.raises(MissingDependencyError, match="takes no images"):
            build_pipeline(cfg, make_context(cfg, tmp_path, write_pictures=False), Components())
        return
    if group == "executor" and option == "jaco_sim":
        overrides.append("scene=sim")  # the simulated arm acts in the simulated scene
    if group in ("decomposer", "selector"):
        # these options enter through the decomp presets: mount each at its slot
        slot = {"coacd_2d": "decomposer_2d", "coacd_3d": "decomposer_3d"}.get(option, group)
        overrides = [f"decomposer@{slot}={option}" if group == "decomposer" else f"selector={option}"]
        cfg = compose_config(overrides)
        stage = registry(group).build(cfg[slot], make_context(cfg, tmp_path), slot=slot)
        assert stage.plugin_name == option
        return
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-not-a-real-key")
    cfg = compose_config(overrides)
    components = Components()
    try:
        pipeline = build_pipeline(cfg, make_context(cfg, tmp_path, write_pictures=False), components)
        assert pipeline.order[0] == "scene"
        assert "llm" in components.describe()  # the reasoner's backend was built up front
    finally:
        components.close()


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_plugin_folders_mirror_config_groups():
    plugin_dir = REPO / "plugins"
    kinds = sorted(p.name for p in plugin_dir.iterdir() if p.is_dir() and not p.name.startswith("_"))
    for kind in kinds:
        modules = {p.stem for p in (plugin_dir / kind).glob("*.py") if not p.stem.startswith("_")}
        configs = {p.stem for p in (CONF_DIR / kind).glob("*.yaml")}
        plugins = {str(compose_config([_override(kind, c)])[_slot(kind, c)].plugin) for c in configs}
        assert modules <= plugins, f"{kind}: plugins without a config option: {modules - plugins}"


def _slot(kind: str, option: str) -> str:
    return {"coacd_2d": "decomposer_2d", "coacd_3d": "decomposer_3d"}.get(option, kind)


def _override(kind: str, option: str) -> str:
    return f"decomposer@{_slot(kind, option)}={option}" if kind == "decomposer" else f"{kind}={option}"


def test_help_lists_the_slots_and_their_options_without_composing():
    code = textwrap.dedent("""
        import runpy, sys
        sys.argv = ["shapegrasp", "--help"]
        try:
            runpy.run_module("shapegrasp", run_name="__main__")
        except SystemExit:
            pass
        print("LOADED", sorted(m for m in ("litellm", "open3d", "sapien", "torch", "numpy", "hydra", "omegaconf")
                               if m in sys.modules), [m for m in sys.modules if m.startswith("shapegrasp_plugins")])
    """)
    out = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, timeout=120)
    assert "LOADED [] []" in out.stdout, out.stdout + out.stderr
    lines = out.stdout.splitlines()
    row = {ln.split()[0]: ln for ln in lines if ln.startswith("  ") and ln.split()}
    assert "depth_plane*" in row["segmenter"] and "sam" in row["segmenter"]
    assert "offline*" in row["llm"] and "gpt4" in row["llm"]
    assert "both*" in row["decomp"] and "heuristic" in row["decomp"]
    assert "schema" not in out.stdout and "decomposer " not in out.stdout and "coacd_2d" not in out.stdout
    for group in GROUPS:  # every group a user chooses is listed
        if group != "decomposer":
            assert group in row, group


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
        from shapegrasp.stage_kinds import Segmenter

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


@pytest.mark.parametrize("arg", ["none", "task=["])
def test_an_argument_that_is_not_an_override_is_one_line_and_exit_2(run_cli, arg):
    proc = run_cli(arg)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: cannot read the argument") and repr(arg) in lines[0]
    assert "Traceback" not in proc.stderr


@pytest.mark.parametrize("signature,needle", [
    ("def run(self, obs)", "run() does not take its declared input(s) observation"),
    ("def run(self, observation, threshold)", "run() requires threshold, which is not declared inputs"),
])
def test_a_plugin_whose_run_does_not_fit_its_inputs_is_named_as_the_plugins_error(run_cli, tmp_path, signature,
                                                                                   needle):
    plugin_dir = tmp_path / "bad_plugins"
    plugin_dir.mkdir()
    (plugin_dir / "bad_segmenter.py").write_text(textwrap.dedent(f"""
        from shapegrasp.registry import register
        from shapegrasp.stage_kinds import Segmenter

        @register("bad_segmenter")
        class BadSegmenter(Segmenter):
            {signature}:
                return None
    """))
    proc = run_cli(f"plugins.paths=[{plugin_dir}]", "plugins.modules=[bad_segmenter]", "print_dag=true")
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "plugin class bad_segmenter.BadSegmenter" in lines[0] and needle in lines[0]
    assert "internal error" not in lines[0]


@pytest.mark.parametrize("args,needle", [
    (["decomposer_2d.gamma_strat=0.1"], "did you mean decomposer_2d.gamma_start"),
    (["+selector.omga=3"], "no parameter 'omga'; did you mean omega?"),
    (["decomposer_2d.gamma_start=abc"], "invalid value 'abc' for 'decomposer_2d.gamma_start'"),
    (["llm.api_key=sk-live-abcdefgh12345"], "never put a secret in the config"),
    (["llm=gpt4", "+llm.api_key=sk-live-abcdefgh12345"], "never put a secret in the config"),
])
def test_unknown_keys_wrong_values_and_secrets_are_one_line_exit_2_without_the_secret(run_cli, args, needle):
    proc = run_cli(*args, env={"OPENAI_API_KEY": "sk-test-not-real"})
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0], proc.stderr
    assert "sk-live" not in proc.stderr + proc.stdout


@pytest.mark.parametrize("run_dir", ["/proc/x", "/etc/passwd/x", "/dev/null/run"])
def test_a_run_dir_that_cannot_be_written_is_one_line_exit_2(run_cli, run_dir):
    proc = run_cli(run_dir=Path(run_dir))
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: cannot write the run directory") and run_dir in lines[0]
