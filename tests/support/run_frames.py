"""The two frames the picture tests run the whole pipeline on: the bundled sample (no overrides)
and the real knife frame shipped in tests/data/shapegrasp_knife (MIT), clicked as a user would."""
from __future__ import annotations

from pathlib import Path

KNIFE = Path(__file__).resolve().parents[1] / "data" / "shapegrasp_knife"
FRAMES = {
    "sample": [],
    "knife": ["scene=rgbd", f"scene.rgb={KNIFE / 'knife_rgb.png'}", f"scene.depth={KNIFE / 'knife_depth.npy'}",
              f"scene.camera={KNIFE / 'camera.json'}", f"scene.confidence={KNIFE / 'knife_confidence.png'}",
              "scene.in_points=[[400,230],[700,220]]", "object=knife", "task=cut"],
}


def run_frame(name: str, run_dir: Path):
    """The pipeline's result on frame ``name`` of :data:`FRAMES`, written to ``run_dir``."""
    from shapegrasp.api import compose_config, run_pipeline

    return run_pipeline(compose_config(FRAMES[name]), run_dir)
