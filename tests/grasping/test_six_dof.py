"""The `six_dof` planner on frames the tests ray cast (six_dof_scenes.py): side grasps on a tall
upright part, pads kept off avoided parts, blocked approaches scored as colliding, and the paper's
top-down grasp kept as the first candidate."""
import numpy as np
import pytest
from six_dof_scenes import Solid, render
from support.plugins import build_plugin, make_context

from shapegrasp.grasping.approach_samples import Approach, frame_from
from shapegrasp.grasping.scene_cloud import observed_scene
from shapegrasp.grasping.six_dof import Reach, SixDofSettings, hand_geometry, score_candidate
from shapegrasp.plugin import robot_preset
from shapegrasp.shapes.metric import support_frame


@pytest.fixture
def ctx(tmp_path):
    return make_context(tmp_path, write_pictures=False)


@pytest.fixture(scope="module")
def bottle():
    return render([Solid(xy=(0.0, 0.0), radius=0.035, height=0.22, part="body")], elevation_deg=40.0)


def _plan(ctx, fr, scores, option="six_dof", **over):
    return build_plugin("planner", option, context=ctx, **over).run(
        observation=fr.observation, graph=fr.graph, reasoning=fr.reasoning(scores), object_points=fr.object_points,
        mask=fr.mask)


def _ranked(g):
    return [g, *g.candidates]


def _hand():
    r = robot_preset()
    return hand_geometry(r, SixDofSettings())


def _top_down_at(fr, xy_world, height, closing_world):
    """A straight-down candidate at world (x, y, height), closing along ``closing_world`` (camera frame)."""
    c2w = fr.camera_to_world
    pos = c2w[:3, :3].T @ (np.array([*xy_world, height]) - c2w[:3, 3])
    rot = frame_from(-fr.up_camera(), c2w[:3, :3].T @ np.asarray(closing_world, float))
    return Approach(position=pos, rotation=rot, strategy="test")


def _score(fr, ap, scores):
    frame = support_frame(fr.object_points.support_plane)
    scene = observed_scene(fr.observation, fr.object_points, fr.mask, fr.graph, frame)
    idx = {n: i for n, i in fr.parts.items()}
    own = np.array([idx[max(scores, key=scores.get)]])
    avoided = np.array([idx[n] for n, s in scores.items() if s == 0.0] or [-99])
    local = scene.near(ap.position, 0.4)
    return score_candidate(scene, local, ap, _hand(), own, avoided, Reach())


def test_a_tall_upright_bottle_gets_side_grasps_from_the_camera_side(ctx, bottle):
    g = _plan(ctx, bottle, {"body": 1.0}, max_candidates=50)
    up = bottle.up_camera()
    side = [c for c in _ranked(g) if c.strategy == "camera_side" and c.feasible]
    assert side, [(c.strategy, c.score_terms.get("failures")) for c in _ranked(g)]
    best = side[0]
    a = np.asarray(best.approach_camera)
    assert abs(a @ up) < 0.45  # from the side, not from above
    assert np.allclose(a, np.asarray(best.rotation_camera)[:, 2])
    assert 0.06 < best.score_terms["span_m"] < 0.08  # closes across the 7 cm body
    h = (np.asarray(best.position_camera_m) @ up) + bottle.object_points.support_plane[3]
    assert 0.04 < h < 0.21  # on the body's side, above the table
    scores = [c.score for c in _ranked(g)]
    assert all(s is not None for s in scores)
    feasible = [c.score for c in _ranked(g)[1:] if c.feasible]
    assert feasible == sorted(feasible, reverse=True)  # ranked by score after the top-down one


def test_the_top_down_centroid_pca_grasp_stays_the_first_candidate(ctx, bottle):
    paper = _plan(ctx, bottle, {"body": 1.0}, option="centroid_pca")
    g = _plan(ctx, bottle, {"body": 1.0})
    assert g.strategy == "top_down" and g.feasible
    assert np.allclose(g.position_camera_m, paper.position_camera_m)
    assert np.allclose(g.rotation_camera, paper.rotation_camera)
    assert g.score is not None and g.candidates


def test_fingers_closing_on_an_avoided_part_score_below_a_grasp_that_does_not(ctx):
    # a bar lying on the table: handle (-10..0 cm along x) and blade (0..8 cm), 3 cm wide and tall
    fr = render([Solid(xy=(-0.05, 0.0), size=(0.10, 0.03, 0.03), part="handle"),
                 Solid(xy=(0.04, 0.0), size=(0.08, 0.03, 0.03), part="blade")], elevation_deg=70.0,
                target=(0.0, 0.0, 0.0))
    scores = {"handle": 1.0, "blade": 0.0}
    on_handle = _score(fr, _top_down_at(fr, (-0.05, 0.0), 0.03, (0, 1, 0)), scores)
    at_joint = _score(fr, _top_down_at(fr, (-0.005, 0.0), 0.03, (0, 1, 0)), scores)
    assert on_handle.passes, on_handle.check.failures
    assert at_joint.check.pads_on_avoided > 0.25
    assert any("avoided part" in f for f in at_joint.check.failures)
    assert at_joint.score < on_handle.score
    g = _plan(ctx, fr, scores, max_candidates=50)
    assert g.feasible and g.node_id == fr.graph.nodes[fr.parts["handle"]].id
    for c in _ranked(g):
        if c.feasible:
            assert c.score_terms["pads_on_part"] > 0.5


def test_an_approach_blocked_by_a_neighbour_is_scored_as_colliding():
    # a 4 cm cube with an 8 cm high wall 2 cm beside its +x face (not part of the object)
    fr = render([Solid(xy=(0.0, 0.0), size=(0.04, 0.04, 0.04), part="cube"),
                 Solid(xy=(0.055, 0.0), size=(0.03, 0.20, 0.08))], elevation_deg=50.0,
                target=(0.0, 0.0, 0.02))
    towards_wall = _score(fr, _top_down_at(fr, (0.0, 0.0), 0.04, (1, 0, 0)), {"cube": 1.0})
    along_wall = _score(fr, _top_down_at(fr, (0.0, 0.0), 0.04, (0, 1, 0)), {"cube": 1.0})
    assert towards_wall.check.hits_fingers >= 3
    assert any("collides with the observed neighbouring object" in f for f in towards_wall.check.failures)
    assert not towards_wall.passes and towards_wall.terms["clearance"] < 0.5
    assert along_wall.passes, along_wall.check.failures
    assert along_wall.score > towards_wall.score
