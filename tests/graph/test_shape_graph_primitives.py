"""Primitive fitting on synthetic polygons: the right shape, aspect ratio and angle."""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from shapegrasp.shapes.primitives import ellipse_outline, fit_primitive, image_angle, isosceles_from_three


def rotate(pts, deg, center=(200.0, 150.0)):
    a = math.radians(deg)
    r = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    return np.asarray(pts, float) @ r.T + np.asarray(center)


def rect(length, width):
    return np.array([[-length / 2, -width / 2], [length / 2, -width / 2], [length / 2, width / 2],
                     [-length / 2, width / 2]])


def triangle(base, height):  # apex up (-v), centroid at the origin
    return np.array([[0, -2 * height / 3], [base / 2, height / 3], [-base / 2, height / 3]])


def blunt(pts, cut):
    """Cut every corner by ``cut`` along both adjacent edges (what CoACD outlines look like)."""
    out = []
    for i, a in enumerate(pts):
        prev, nxt = pts[i - 1], pts[(i + 1) % len(pts)]
        out += [a + (prev - a) / np.linalg.norm(prev - a) * cut, a + (nxt - a) / np.linalg.norm(nxt - a) * cut]
    return np.array(out)


def angle_diff(a, b):
    d = abs(a - b) % 180.0
    return min(d, 180.0 - d)


ROTATIONS = list(range(0, 180, 15)) + [7, 89, 91, 179]


@pytest.mark.parametrize("length,width", [(60, 30), (100, 10), (200, 8), (80, 79), (40, 40)])
@pytest.mark.parametrize("deg", ROTATIONS)
def test_rectangles_at_any_rotation(length, width, deg):
    fit = fit_primitive(rotate(rect(length, width), deg))
    assert fit.shape == "rectangle"
    assert fit.aspect_ratio == pytest.approx(length / width, rel=0.02)
    if length / width > 1.1:
        assert angle_diff(fit.angle_deg, deg % 180) < 1.0
    assert fit.params["size"][0] == pytest.approx(length, rel=0.02)


@pytest.mark.parametrize("deg", ROTATIONS)
def test_blunted_and_noisy_rectangles_stay_rectangles(deg):
    rng = np.random.default_rng(deg)
    assert fit_primitive(rotate(blunt(rect(90, 30), 3.0), deg)).shape == "rectangle"
    # many points along the outline with pixel jitter, as a projected hull gives
    edges = []
    r = rect(120, 25)
    for i in range(4):
        a, b = r[i], r[(i + 1) % 4]
        t = rng.uniform(0, 1, 30)[:, None]
        edges.append(a + t * (b - a))
    pts = rotate(np.vstack(edges) + rng.normal(0, 0.4, (120, 2)), deg)
    fit = fit_primitive(pts)
    assert fit.shape == "rectangle"
    assert angle_diff(fit.angle_deg, deg % 180) < 2.0


@pytest.mark.parametrize("base,height", [(40, 40), (20, 60), (60, 20), (10, 80), (50, 43)])
@pytest.mark.parametrize("deg", ROTATIONS)
def test_triangles(base, height, deg):
    fit = fit_primitive(rotate(triangle(base, height), deg))
    assert fit.shape == "triangle"
    assert fit.aspect_ratio == pytest.approx(max(base, height) / min(base, height), rel=0.05)
    verts = np.asarray(fit.params["vertices"])
    legs = np.linalg.norm(verts[1:] - verts[0], axis=1)
    assert legs[0] == pytest.approx(legs[1], rel=1e-3)
    # long dimension: the symmetry axis (height >= base) points along deg + 90 (apex is at -v)
    expected = (deg + 90) % 180 if height >= base else deg % 180
    if max(base, height) / min(base, height) > 1.1:
        assert angle_diff(fit.angle_deg, expected) < 2.0
    blunted = fit_primitive(rotate(blunt(triangle(base, height), 0.05 * min(base, height)), deg))
    assert blunted.shape == "triangle"


def test_scalene_triangle_becomes_isosceles_keeping_the_apex_angle():
    pts = np.array([[0.0, 0.0], [100.0, 10.0], [20.0, 80.0]])
    tri, apex = isosceles_from_three(pts)
    legs = np.linalg.norm(tri[1:] - tri[0], axis=1)
    assert legs[0] == pytest.approx(legs[1])
    assert np.allclose(tri[0], pts[apex])
    u, v = pts[(apex + 1) % 3] - pts[apex], pts[(apex + 2) % 3] - pts[apex]
    u2, v2 = tri[1] - tri[0], tri[2] - tri[0]
    cos = lambda a, b: a @ b / np.linalg.norm(a) / np.linalg.norm(b)  # noqa: E731
    assert cos(u, v) == pytest.approx(cos(u2, v2))


@pytest.mark.parametrize("axes", [(60, 30), (100, 20), (40, 33), (150, 50)])
@pytest.mark.parametrize("deg", ROTATIONS)
def test_ellipses(axes, deg):
    fit = fit_primitive(ellipse_outline((200, 150), axes, deg, n=48))
    assert fit.shape == "ellipse"
    assert fit.aspect_ratio == pytest.approx(axes[0] / axes[1], rel=0.05)
    # minAreaRect aligns with a hull edge (7.5 deg apart here): loose on near-round ellipses
    assert angle_diff(fit.angle_deg, deg % 180) < (2.0 if axes[0] / axes[1] >= 1.5 else 5.0)
    assert fit.scores["iou_ellipse"] > fit.scores["iou_rectangle"]


@pytest.mark.parametrize("pts", [ellipse_outline((50, 50), (40, 40), 0, n=40),
                                 ellipse_outline((50, 50), (40, 38), 30, n=40),
                                 ellipse_outline((50, 50), (41, 38), 71, n=17),
                                 ellipse_outline((50, 50), (30, 30), 0, n=10)])
def test_circles_and_near_circles(pts):
    fit = fit_primitive(pts)
    assert fit.shape == "circle"
    assert fit.aspect_ratio == 1.0 and 0 <= fit.angle_deg < 180
    assert fit.scores["circularity"] >= 0.9


def test_circle_threshold_decides():
    hexagon = ellipse_outline((0, 0), (40, 40), 0, n=6)  # shape factor 0.83
    assert fit_primitive(hexagon).shape != "circle"
    assert fit_primitive(hexagon, circle_threshold=0.8).shape == "circle"


def test_ellipse_margin_ties_go_to_the_rectangle():
    pts = ellipse_outline((0, 0), (80, 30), 10, n=48)
    assert fit_primitive(pts, ellipse_margin=0.99).shape == "rectangle"


@pytest.mark.parametrize("bad", [[(0, 0), (1, 1)], [(0, 0), (1, 1), (2, 2)], [(3, 3)] * 5])
def test_degenerate_polygons_raise_value_error(bad):
    with pytest.raises(ValueError):
        fit_primitive(bad)


def test_image_angle_range():
    assert image_angle(1, 0) == 0.0
    assert image_angle(-1, 0) == 0.0
    assert image_angle(0, 1) == pytest.approx(90.0)
    assert image_angle(1, -1e-18) < 180.0


@settings(max_examples=150, deadline=None)
@given(st.lists(st.tuples(st.floats(0, 300), st.floats(0, 200)), min_size=3, max_size=30))
def test_random_polygons_give_valid_attributes(points):
    try:
        fit = fit_primitive(points)
    except ValueError:
        return  # degenerate input (collinear / repeated points) is reported, not fitted
    assert fit.shape in {"triangle", "rectangle", "circle", "ellipse"}
    assert fit.aspect_ratio >= 1.0 and math.isfinite(fit.aspect_ratio)
    assert 0.0 <= fit.angle_deg < 180.0
