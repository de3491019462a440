"""CoACD loaded before SAPIEN in one process: the arm's URDF still parses (CoACD's library
carries its own C++ runtime; see shapegrasp/decomposition/coacd_runner.py)."""
from __future__ import annotations

import subprocess
import sys

import pytest

pytest.importorskip("sapien")

SCRIPT = """
import numpy as np
import shapegrasp.decomposition.coacd_runner  # CoACD first, as a pipeline run without a simulated scene does
import coacd
from shapegrasp.sim.jaco import Jaco
from shapegrasp.sim.scene_builder import new_scene
jaco = Jaco(new_scene(0.004, render=False), np.eye(4))
print("parsed", len(jaco.robot.get_active_joints()))
"""


def test_the_arm_loads_after_coacd_in_the_same_process():
    out = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "Unable to parse" not in out.stderr
    assert out.stdout.split()[-2:][0] == "parsed" and int(out.stdout.split()[-1]) >= 6


def test_without_the_fix_the_arm_does_not_load():
    """The failure the fix prevents (so the test above can fail): CoACD's library loaded alone first."""
    script = SCRIPT.replace("import shapegrasp.decomposition.coacd_runner  # CoACD first, as a pipeline run "
                            "without a simulated scene does\n", "")
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert out.returncode != 0 and "Unable to parse" in out.stderr
