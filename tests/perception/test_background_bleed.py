"""A stereo camera's depth bleeds past a foreground object's edge onto the table behind it: the
depth_plane mask leaves out a thin band that has the table's colour and lies along the table
(seams.grow_object's bleeds rule), yet still joins a region of another colour that belongs
to the object (thicker than bleed_width_px, or not coloured like the table). And the
surface normals (integral-image style) on synthetic planes, spheres and cylinders.

The frames are made here: a top-down camera, a table at 0.6 m, a 5 cm tall red box."""
from __future__ import annotations

import numpy as np
import pytest

from plugins.segmenter.depth_plane import DepthPlaneSegmenter
from shapegrasp.artifacts import CameraIntrinsics
from shapegrasp.perception.depth_segment import segment_by_depth_plane
from shapegrasp.perception.surface import point_map, surface_normals

H, W = 240, 320
K = CameraIntrinsics(fx=300.0, fy=300.0, cx=160.0, cy=120.0)
TABLE = (150, 130, 110)
YELLOW = (230, 200, 40)
ROWS, U0, U1 = slice(80, 150), 100, 170  # the 70 x 70 px box; the band lies along its right edge
CLICK = (135, 115)


def box_with_band(band_px: int, band_colour, seed: int = 0):
    """rgb, depth, the box's and the band's pixels. The band, ``band_px`` wide along the
    box's right edge, has the box's top depth (0.55 m) and ``band_colour``."""
    rng = np.random.default_rng(seed)
    depth = np.full((H, W), 0.6, np.float32)
    rgb = np.empty((H, W, 3), np.float32)
    rgb[:] = TABLE
    box = np.zeros((H, W), bool)
    box[ROWS, U0:U1] = True
    band = np.zeros((H, W), bool)
    band[ROWS, U1:U1 + band_px] = True
    depth[box | band] = 0.55
    rgb[box] = (200, 40, 40)
    rgb[band] = band_colour
    depth += rng.normal(0.0, 0.0005, depth.shape).astype(np.float32)
    rgb = np.clip(rgb + rng.normal(0.0, 1.5, rgb.shape), 0, 255).astype(np.uint8)
    return rgb, depth, box, band


def segment(band_px: int, band_colour, **params):
    rgb, depth, box, band = box_with_band(band_px, band_colour)
    res = segment_by_depth_plane(rgb, depth, K, [CLICK], DepthPlaneSegmenter.Params(**params))
    return res, box, band


def bled_notes(res) -> list[str]:
    return [n for n in res.notes if "depth bled" in n]


@pytest.mark.parametrize("band_px", [5, 8])
def test_a_thin_table_coloured_band_with_bled_depth_is_left_out(band_px):
    res, box, band = segment(band_px, TABLE)
    assert (res.mask & box).sum() > 0.98 * box.sum()
    assert (res.mask & band).sum() == 0
    assert (res.mask & ~box).sum() == 0
    notes = bled_notes(res)
    assert len(notes) == 1 and notes[0].startswith("left out 1 region(s) of another colour (")
    assert "continue the table or floor next to them in colour: depth bled onto them past the object's edge" in notes[0]


def test_without_the_bleed_rule_the_band_is_joined():
    """The same frame with bleed_width_px=0: the band continues the box's top without a depth
    step, so it is joined as another colour on the same surface (what the rule prevents)."""
    res, box, band = segment(5, TABLE, bleed_width_px=0)
    assert (res.mask & band).sum() > 0.5 * band.sum()
    assert not bled_notes(res)


def test_a_table_coloured_part_thicker_than_bleed_width_is_joined():
    res, box, band = segment(20, TABLE)  # 20 px > bleed_width_px = 12
    assert (res.mask & box).sum() > 0.98 * box.sum()
    assert (res.mask & band).sum() > 0.9 * band.sum()
    assert not bled_notes(res)
    assert any(n.startswith("joined 1 region(s) of another colour") for n in res.notes)


@pytest.mark.parametrize("band_px", [5, 10])
def test_a_thin_part_not_coloured_like_the_table_is_joined(band_px):
    res, box, band = segment(band_px, YELLOW)  # a yellow rim along the box's edge
    assert (res.mask & box).sum() > 0.98 * box.sum()
    assert (res.mask & band).sum() > 0.95 * band.sum()
    assert not bled_notes(res)


# normals ---------------------------------------------------------------------------------

def _angle_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    cos = np.einsum("...k,...k->...", a, b) / (np.linalg.norm(a, axis=-1) * np.linalg.norm(b, axis=-1))
    return np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))


def _rays():
    vv, uu = np.mgrid[0:H, 0:W]
    return np.stack([(uu - K.cx) / K.fx, (vv - K.cy) / K.fy, np.ones((H, W))], axis=2)


def _sphere_or_cylinder_depth(centre: np.ndarray, radius: float, axis: np.ndarray | None, behind: float):
    """Depth of the front of a sphere (``axis`` None) or of a cylinder along ``axis``, with a
    wall at ``behind`` metres around it; and where the shape is."""
    r = _rays()

    def perp(x):
        return x if axis is None else x - np.einsum("...k,k->...", x, axis)[..., None] * axis

    dr, dc = perp(r), perp(-centre)
    a = np.einsum("...k,...k->...", dr, dr)
    b = 2.0 * np.einsum("...k,...k->...", dr, dc)
    c = np.einsum("...k,...k->...", dc, dc) - radius ** 2
    disc = b * b - 4 * a * c
    with np.errstate(invalid="ignore"):
        t = (-b - np.sqrt(disc)) / (2 * a)
    hit = disc > 0
    depth = np.where(hit, t, behind).astype(np.float32)  # t is the depth: the rays have z = 1
    return depth, hit


def test_normals_of_a_tilted_plane_face_the_camera_along_its_normal():
    n = np.array([0.0, np.sin(np.radians(35.0)), -np.cos(np.radians(35.0))])  # facing the camera
    n2 = np.array([np.sin(np.radians(20.0)), 0.0, -np.cos(np.radians(20.0))])
    for normal in (n, n2):
        d = 0.6 * -normal[2]  # the plane n . p + d = 0 passes 0.6 m in front of the camera
        rng = np.random.default_rng(1)
        depth = (-d / (_rays() @ normal)).astype(np.float32)
        depth += rng.normal(0.0, 0.0005, depth.shape).astype(np.float32)  # 0.5 mm noise
        depth[100:130, 140:180] = np.nan  # a hole in the depth
        normals = surface_normals(depth, K, span_px=4)
        assert np.isnan(normals[100:130, 140:180]).all()
        inner = np.zeros((H, W), bool)
        inner[10:-10, 10:-10] = True
        inner[90:140, 130:190] = False  # a span (4 px) around the hole and the image border
        assert np.isfinite(normals[inner]).all()
        err = _angle_deg(normals[inner], normal)
        assert np.percentile(err, 99) < 3.0 and np.median(err) < 1.5
        assert (np.einsum("...k,...k->...", normals[inner], point_map(depth, K)[inner]) < 0).all()


def test_normals_on_the_image_border_are_nan():
    depth = np.full((H, W), 0.6, np.float32)
    normals = surface_normals(depth, K, span_px=4)
    assert np.isnan(normals[:, :4]).all() and np.isnan(normals[:4]).all()
    assert _angle_deg(normals[20:-20, 20:-20], np.array([0.0, 0.0, -1.0])).max() < 0.1


def _away_from_the_rim(hit: np.ndarray, span_px: int = 4) -> np.ndarray:
    """The shape's pixels whose normal windows (2 span_px either side) lie on the shape only,
    not on the wall behind it or beyond the image border."""
    import cv2

    inner = np.pad(hit, 1).astype(np.uint8)
    return cv2.erode(inner, np.ones((4 * span_px + 3,) * 2, np.uint8))[1:-1, 1:-1] > 0


def test_normals_of_a_sphere_point_radially():
    centre = np.array([0.02, -0.01, 0.6])
    depth, hit = _sphere_or_cylinder_depth(centre, 0.1, None, behind=0.9)
    normals = surface_normals(depth, K, span_px=4)
    pts = point_map(depth, K)
    radial = (pts - centre) / 0.1
    front = _away_from_the_rim(hit) & (-radial[..., 2] > np.cos(np.radians(60.0)))
    assert front.sum() > 3000
    err = _angle_deg(normals[front], radial[front])
    assert np.percentile(err, 99) < 4.0 and np.median(err) < 2.0
    assert np.isnan(surface_normals(np.where(hit, depth, np.nan), K, span_px=4)[~hit]).all()


def test_normals_of_a_cylinder_point_radially_from_its_axis():
    axis = np.array([1.0, 0.0, 0.0])  # lying across the image, 6 cm radius, 0.55 m away
    centre = np.array([0.0, 0.01, 0.55])
    depth, hit = _sphere_or_cylinder_depth(centre, 0.06, axis, behind=0.9)
    normals = surface_normals(depth, K, span_px=4)
    rel = point_map(depth, K) - centre
    radial = rel - rel[..., :1] * axis
    radial /= np.linalg.norm(radial, axis=2, keepdims=True)
    front = _away_from_the_rim(hit) & (-radial[..., 2] > np.cos(np.radians(60.0)))
    assert front.sum() > 5000
    err = _angle_deg(normals[front], radial[front])
    assert np.percentile(err, 99) < 4.0 and np.median(err) < 2.0
    assert np.abs(normals[front][:, 0]).max() < 0.05  # no tilt along the axis
