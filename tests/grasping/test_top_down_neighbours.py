"""The `centroid_pca` planner keeps the fingers off other objects standing beside the part
(``avoid_neighbours``): rendered frames of a bar with a taller box next to it that is not in
the object's mask, as a touching neighbour is in a cluttered scene."""
import numpy as np
import pytest
from support.plugins import build_plugin, make_context

from shapegrasp.artifacts import ObjectMask, ObjectPoints, PartReasoning, SelectedDecomposition
from shapegrasp.shapes.synthetic import FlatPart, rectangle_m, render_flat_parts

BAR = FlatPart(rectangle_m(0.20, 0.03), 0.06, (200, 40, 40))  # 20 x 3 cm, 6 cm high, along x


@pytest.fixture
def ctx(tmp_path):
    return make_context(tmp_path, write_pictures=False)


def _scene_with_neighbour(neighbour: FlatPart | None):
    """The bar's frame with ``neighbour`` rendered beside it but left out of the mask, the points
    and the parts (what the segmenter gives when a depth edge separates them)."""
    scene = render_flat_parts([BAR] + ([neighbour] if neighbour else []), width=640, height=480, f=600.0)
    own = scene.part_masks[0]
    pix = np.asarray(scene.object_points.pixels)
    keep = own[pix[:, 1], pix[:, 0]]
    pts = scene.object_points
    scene.mask = ObjectMask(mask=own, method="synthetic")
    scene.object_points = ObjectPoints(points=np.asarray(pts.points)[keep], pixels=pix[keep], depth_confidence=1.0,
                                       n_mask_pixels=int(own.sum()), n_invalid=0, n_outliers=0,
                                       support_plane=pts.support_plane)
    scene.parts = SelectedDecomposition(source="2d", gamma=0.1, reason="synthetic", parts=scene.parts.parts[:1])
    return scene


def _plan(ctx, scene, **over):
    graph = build_plugin("graph", "shape_graph", context=ctx).run(
        observation=scene.observation, mask=scene.mask, object_points=scene.object_points, parts=scene.parts)
    ids = graph.node_ids
    reasoning = PartReasoning(labels={n: "handle" for n in ids}, scores={n: 1.0 for n in ids}, ranking=list(ids),
                              backend="test")
    return build_plugin("planner", "centroid_pca", context=ctx, **over).run(
        observation=scene.observation, graph=graph, reasoning=reasoning, object_points=scene.object_points,
        mask=scene.mask)


def _in_plane(scene, p_cam):
    d = np.asarray(p_cam) - scene.origin
    return np.array([d @ scene.e1, d @ scene.e2])


def test_the_hand_slides_along_the_bar_away_from_a_box_beside_its_middle(ctx):
    # a 4 x 4 cm box, 9 cm high, 8 mm from the bar's side at its middle: where a finger comes down
    box = FlatPart(rectangle_m(0.04, 0.04, center=(0.0, 0.015 + 0.008 + 0.02)), 0.09, (60, 60, 200))
    scene = _scene_with_neighbour(box)
    blind = _plan(ctx, scene, avoid_neighbours=False)
    seen = _plan(ctx, scene)
    assert abs(_in_plane(scene, blind.position_camera_m)[0]) < 0.005  # across the middle, onto the box
    assert seen.feasible
    x = abs(_in_plane(scene, seen.position_camera_m)[0])
    assert x >= 0.03, f"the grasp is {x * 100:.1f} cm from the box's middle"  # thumb's pad (2 cm) clears the 4 cm box
    assert any("slid" in n and "neighbouring object" in n for n in seen.notes), seen.notes


def test_a_box_the_hand_cannot_get_around_makes_the_part_infeasible(ctx):
    # a 24 cm long wall 9 cm high, 8 mm from the bar along its whole length, and no other part
    wall = FlatPart(rectangle_m(0.24, 0.03, center=(0.0, 0.015 + 0.008 + 0.015)), 0.09, (60, 60, 200))
    g = _plan(ctx, _scene_with_neighbour(wall))
    assert not g.feasible
    assert "neighbouring object" in " ".join(g.notes + [t.get("reason", "") for t in g.tried])


def test_a_neighbour_lower_than_the_fingertips_reach_is_passed_over_and_none_changes_nothing(ctx):
    alone = _scene_with_neighbour(None)
    g_alone, g_blind = _plan(ctx, alone), _plan(ctx, alone, avoid_neighbours=False)
    assert np.allclose(g_alone.position_camera_m, g_blind.position_camera_m)
    # a 1.5 cm high mat beside the bar: below the open fingertips (3.5 cm below the bar's 6 cm top)
    mat = FlatPart(rectangle_m(0.04, 0.04, center=(0.0, 0.015 + 0.008 + 0.02)), 0.015, (60, 60, 200))
    g = _plan(ctx, _scene_with_neighbour(mat))
    assert g.feasible and abs(_in_plane(alone, g.position_camera_m)[0]) < 0.005
